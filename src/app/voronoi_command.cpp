#include "voronoi_command.hpp"

#include <cmath>
#include <iostream>
#include <memory>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "json_writer.hpp"
#include "polydem/core/error.hpp"
#include "polydem/geometry/voronoi.hpp"

namespace polydem::app {
namespace {

/// One table row: a shape's counts, volume (per unit equivalent diameter³) and Zingg statistics.
/// Counts are Real so that the row of means has the same type.
struct VoronoiRow {
  Real vertices = 0, edges = 0, faces = 0;
  Real volume = 0;
  Real length_l = 0, length_i = 0, length_s = 0;
  Real elongation = 0, flatness = 0;
};

VoronoiRow make_row(const geometry::ShapeTemplate &t) {
  const geometry::ShapeStats s = geometry::shape_stats(t);
  return {Real(s.vertices), Real(s.edges), Real(s.faces), t.mass.volume, s.length_l,
          s.length_i,       s.length_s,    s.elongation,  s.flatness};
}

constexpr Real VoronoiRow::*row_fields[] = {&VoronoiRow::vertices, &VoronoiRow::edges,      &VoronoiRow::faces,
                                            &VoronoiRow::volume,   &VoronoiRow::length_l,   &VoronoiRow::length_i,
                                            &VoronoiRow::length_s, &VoronoiRow::elongation, &VoronoiRow::flatness};

VoronoiRow mean_row(const std::vector<VoronoiRow> &rows) {
  VoronoiRow m;
  if (rows.empty()) return m;
  for (const auto field : row_fields) {
    for (const VoronoiRow &r : rows) m.*field += r.*field;
    m.*field /= Real(rows.size());
  }
  return m;
}

void print_table(const std::vector<VoronoiRow> &rows, const geometry::VoronoiOptions &opt, std::ostream &out) {
  out << fmt::format("{} Voronoi shapes, seed {}, dilation radius {:g} x equivalent diameter (lengths in units of "
                     "the equivalent diameter)\n",
                     rows.size(), opt.seed, opt.radius_fraction);
  out << fmt::format("{:>4} {:>8} {:>6} {:>6} {:>9} {:>8} {:>8} {:>8} {:>10} {:>9}\n", "k", "vertices", "edges",
                     "faces", "volume", "L", "I", "S", "elongation", "flatness");
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const VoronoiRow &r = rows[k];
    out << fmt::format("{:>4} {:>8} {:>6} {:>6} {:>9.5f} {:>8.4f} {:>8.4f} {:>8.4f} {:>10.4f} {:>9.4f}\n", k,
                       r.vertices, r.edges, r.faces, r.volume, r.length_l, r.length_i, r.length_s, r.elongation,
                       r.flatness);
  }
  const VoronoiRow m = mean_row(rows);
  out << fmt::format("{:>4} {:>8.2f} {:>6.2f} {:>6.2f} {:>9.5f} {:>8.4f} {:>8.4f} {:>8.4f} {:>10.4f} {:>9.4f}\n",
                     "mean", m.vertices, m.edges, m.faces, m.volume, m.length_l, m.length_i, m.length_s, m.elongation,
                     m.flatness);
}

void write_row_fields(JsonWriter &w, const VoronoiRow &r) {
  w.field("vertices", r.vertices).field("edges", r.edges).field("faces", r.faces).field("volume", r.volume);
  w.field("L", r.length_l).field("I", r.length_i).field("S", r.length_s);
  w.field("elongation", r.elongation).field("flatness", r.flatness);
}

void print_json(const std::vector<VoronoiRow> &rows, std::ostream &out) {
  JsonWriter w(out);
  w.begin_object().key("shapes").begin_array();
  for (std::size_t k = 0; k < rows.size(); ++k) {
    w.begin_object().field("k", static_cast<long long>(k));
    write_row_fields(w, rows[k]);
    w.end_object();
  }
  w.end_array().key("mean").begin_object();
  write_row_fields(w, mean_row(rows));
  w.end_object().end_object();
  out << '\n';
}

void run_voronoi(const geometry::VoronoiOptions &opt, bool json) {
  if (opt.count < 1) throw Error(fmt::format("--count must be >= 1, got {}", opt.count));
  if (!std::isfinite(opt.radius_fraction) || opt.radius_fraction < 0)
    throw Error(fmt::format("--radius-fraction must be a finite number >= 0, got {}", opt.radius_fraction));
  std::vector<VoronoiRow> rows;
  for (const geometry::ShapeTemplate &t : geometry::voronoi_shapes(opt)) rows.push_back(make_row(t));
  if (json)
    print_json(rows, std::cout);
  else
    print_table(rows, opt, std::cout);
}

/// CLI11 parses "-1" into an unsigned seed by wrapping around; refuse it instead.
std::string reject_negative(const std::string &value) {
  return !value.empty() && value.front() == '-' ? "must be a non-negative integer, got " + value : std::string();
}

} // namespace

void add_voronoi_command(CLI::App &app) {
  auto opt = std::make_shared<geometry::VoronoiOptions>();
  auto json = std::make_shared<bool>(false);
  CLI::App *cmd =
      app.add_subcommand("voronoi", "Random Voronoi shapes (unit equivalent diameter) and their statistics");
  cmd->add_option("--count", opt->count, "Number of shapes (>= 1)")->capture_default_str();
  cmd->add_option("--seed", opt->seed, "Random seed")->check(reject_negative)->capture_default_str();
  cmd->add_option("--radius-fraction", opt->radius_fraction,
                  "Dilation radius as a fraction of the equivalent diameter (>= 0)")
      ->capture_default_str();
  cmd->add_flag("--json", *json, "Print one JSON object instead of the table");
  cmd->callback([opt, json] { run_voronoi(*opt, *json); });
}

} // namespace polydem::app
