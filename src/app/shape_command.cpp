#include "shape_command.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <string_view>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "json_writer.hpp"
#include "polydem/core/error.hpp"
#include "polydem/geometry/hull.hpp"
#include "polydem/geometry/shape_template.hpp"

namespace polydem::app {
namespace {

struct ShapeArgs {
  std::string vertices;
  Real radius = std::numeric_limits<Real>::quiet_NaN();
  Real density = 2600;
  bool json = false;
};

/// Everything `polydem shape` reports, in SI units, input frame.
struct ShapeReport {
  std::string file;
  geometry::CoreKind kind = geometry::CoreKind::Point;
  int vertices = 0, edges = 0, faces = 0;
  Real radius = 0, density = 0;
  Real volume = 0, surface_area = 0, mass = 0;
  Vec3 centroid{0, 0, 0};
  Vec3 principal_moments{0, 0, 0}; ///< kg m², ascending
  Mat3 inertia = Mat3::zero();     ///< kg m², about the centroid
};

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_blank(s.back())) s.remove_suffix(1);
  return s;
}

/// Parses one whole token as a finite number (a leading '+' allowed).
bool parse_number(std::string_view token, Real &out) {
  if (token.size() > 1 && token.front() == '+' && token[1] != '-') token.remove_prefix(1);
  const char *end = token.data() + token.size();
  const auto [ptr, ec] = std::from_chars(token.data(), end, out);
  return ec == std::errc() && ptr == end && std::isfinite(out);
}

/// Parses "x y z" (whitespace separated, nothing else) into p.
bool parse_vertex_line(std::string_view line, Vec3 &p) {
  Real xyz[3] = {0, 0, 0};
  int count = 0;
  while (true) {
    line = trim(line);
    if (line.empty()) break;
    std::size_t n = 0;
    while (n < line.size() && !is_blank(line[n])) ++n;
    if (count == 3 || !parse_number(line.substr(0, n), xyz[count])) return false;
    ++count;
    line.remove_prefix(n);
  }
  if (count != 3) return false;
  p = {xyz[0], xyz[1], xyz[2]};
  return true;
}

std::string quoted_excerpt(std::string_view line) {
  constexpr std::size_t max_shown = 80;
  if (line.size() <= max_shown) return std::string(line);
  return std::string(line.substr(0, max_shown)) + "...";
}

ShapeReport compute_report(const ShapeArgs &args) {
  const std::vector<Vec3> points = read_vertex_file(args.vertices);
  const std::string name = std::filesystem::path(args.vertices).stem().string();
  const geometry::ShapeTemplate t = geometry::make_template(name, geometry::convex_hull(points), args.radius);
  const geometry::MassProperties mp = geometry::input_frame_mass_properties(t);
  ShapeReport r;
  r.file = args.vertices;
  r.kind = t.core.kind;
  r.vertices = t.core.num_vertices();
  r.edges = t.core.num_edges();
  r.faces = t.core.num_faces();
  r.radius = args.radius;
  r.density = args.density;
  r.volume = mp.volume;
  r.surface_area = mp.surface_area;
  r.mass = args.density * mp.volume;
  r.centroid = mp.centroid;
  r.principal_moments = args.density * t.principal_moments;
  r.inertia = args.density * mp.inertia;
  return r;
}

/// The kind, with the particle it makes for the degenerate cores.
std::string kind_description(geometry::CoreKind kind) {
  const std::string name = geometry::to_string(kind);
  switch (kind) {
  case geometry::CoreKind::Point:
    return name + " (sphere)";
  case geometry::CoreKind::Segment:
    return name + " (capsule)";
  case geometry::CoreKind::Polygon:
    return name + " (rounded plate)";
  case geometry::CoreKind::Polyhedron:
    break;
  }
  return name;
}

void print_human(const ShapeReport &r, std::ostream &out) {
  const auto line = [&out](std::string_view label, const std::string &text) {
    out << fmt::format("{:<19}{}\n", label, text);
  };
  const auto vec = [](const Vec3 &v) { return fmt::format("{:>16.10g} {:>16.10g} {:>16.10g}", v.x, v.y, v.z); };
  line("vertex file", r.file);
  line("kind", kind_description(r.kind));
  line("core", fmt::format("{} vertices, {} edges, {} faces", r.vertices, r.edges, r.faces));
  line("dilation radius", fmt::format("{:.10g} m", r.radius));
  line("density", fmt::format("{:.10g} kg/m³", r.density));
  line("volume", fmt::format("{:.10g} m³", r.volume));
  line("surface area", fmt::format("{:.10g} m²", r.surface_area));
  line("mass", fmt::format("{:.10g} kg", r.mass));
  line("centroid", vec(r.centroid) + "  m (input frame)");
  line("principal moments", vec(r.principal_moments) + "  kg·m² (ascending)");
  for (int i = 0; i < 3; ++i) {
    const Vec3 row{r.inertia(i, 0), r.inertia(i, 1), r.inertia(i, 2)};
    line(i == 0 ? "inertia tensor" : "", vec(row) + (i == 0 ? "  kg·m² (about the centroid, input frame)" : ""));
  }
}

void print_json(const ShapeReport &r, std::ostream &out) {
  JsonWriter w(out);
  w.begin_object();
  w.field("volume", r.volume).field("surface_area", r.surface_area).field("mass", r.mass);
  w.field("centroid", r.centroid).field("principal_moments", r.principal_moments).field("inertia", r.inertia);
  w.field("vertices", r.vertices).field("edges", r.edges).field("faces", r.faces);
  w.field("kind", geometry::to_string(r.kind));
  w.field("radius", r.radius).field("density", r.density);
  w.end_object();
  out << '\n';
}

void run_shape(const ShapeArgs &args) {
  if (!std::isfinite(args.radius) || args.radius < 0)
    throw Error(fmt::format("--radius must be a finite number >= 0 (m), got {}", args.radius));
  if (!std::isfinite(args.density) || args.density <= 0)
    throw Error(fmt::format("--density must be a finite number > 0 (kg/m³), got {}", args.density));
  const ShapeReport report = compute_report(args);
  if (args.json)
    print_json(report, std::cout);
  else
    print_human(report, std::cout);
}

} // namespace

std::vector<Vec3> read_vertex_file(const std::string &path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw Error(fmt::format("vertex file '{}' is a directory, not a file", path));
  std::ifstream in(path);
  if (!in) throw Error(fmt::format("cannot open vertex file '{}': {}", path, std::strerror(errno)));
  std::vector<Vec3> points;
  std::string raw;
  for (int line_no = 1; std::getline(in, raw); ++line_no) {
    const std::string_view line = trim(raw);
    if (line.empty() || line.front() == '#') continue;
    Vec3 p{};
    if (!parse_vertex_line(line, p))
      throw Error(fmt::format("{}:{}: expected three numbers 'x y z', got '{}'", path, line_no, quoted_excerpt(line)));
    points.push_back(p);
  }
  if (in.bad()) throw Error(fmt::format("error reading vertex file '{}'", path));
  if (points.empty())
    throw Error(fmt::format("{}: no vertices (expected one 'x y z' per line; '#' starts a comment line)", path));
  return points;
}

void add_shape_command(CLI::App &app) {
  auto args = std::make_shared<ShapeArgs>();
  CLI::App *cmd = app.add_subcommand(
      "shape",
      "Mass properties of a sphero-polyhedron: convex hull of the points in a vertex file, dilated by a radius");
  cmd->add_option("--vertices", args->vertices, "Vertex file: one 'x y z' per line (m); '#' starts a comment line")
      ->required();
  cmd->add_option("--radius", args->radius, "Dilation radius r >= 0 (m)")->required();
  cmd->add_option("--density", args->density, "Uniform density > 0 (kg/m³)")->capture_default_str();
  cmd->add_flag("--json", args->json, "Print one JSON object instead of the table");
  cmd->callback([args] { run_shape(*args); });
}

} // namespace polydem::app
