// describe_file (file_info.hpp): the file opened read-only, its kind told by the root attribute
// `format`, then one describer per kind that adds its fields one at a time, so that a field
// that cannot be read spoils the file but not the fields after it.

#include "polydem/io/file_info.hpp"

#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string_view>

#include <fmt/format.h>

#include "h5_reader.hpp"
#include "polydem/core/error.hpp"
#include "polydem/io/checkpoint_file.hpp"
#include "polydem/io/packing_file.hpp"

namespace polydem::io {

namespace {

using h5::any;
using Pairs = std::vector<std::pair<std::string, std::string>>;

/// The open file: typed reads through h5::Reader (its errors: "file '<path>': <object> <what>"),
/// links and extents through a read-only handle of its own.
class Peek {
public:
  Peek(const std::string &path, h5::Handle file) : path_(path), file_(std::move(file)), r_(path, "file") {}

  const h5::Reader &reader() const { return r_; }
  bool has(const std::string &name) const { return H5Lexists(file_.get(), name.c_str(), H5P_DEFAULT) > 0; }
  bool has_root_attr(const char *name) const { return H5Aexists_by_name(file_.get(), "/", name, H5P_DEFAULT) > 0; }

  /// The first extent of the dataset `name`: its rows.
  hsize_t rows(const std::string &name) const {
    if (!has(name)) r_.fail(fmt::format("dataset {}", name), "is missing");
    const h5::Where w{path_, name};
    h5::Handle d(h5::check_id(H5Dopen2(file_.get(), name.c_str(), H5P_DEFAULT), w, "open dataset"), H5Dclose);
    h5::Handle s(h5::check_id(H5Dget_space(d.get()), w, "get the dataspace of dataset"), H5Sclose);
    const int rank = H5Sget_simple_extent_ndims(s.get());
    if (rank < 1) r_.fail(name, "is not an array");
    std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
    h5::check(H5Sget_simple_extent_dims(s.get(), dims.data(), nullptr), w, "get the extents of");
    return dims[0];
  }
  std::string str(const char *name, const std::string &object = "/") const { return r_.str_attr(object, name); }
  double real(const char *name, const std::string &object = "/") const {
    return r_.num_attr<double>(object, name, 1)[0];
  }
  std::int64_t integer(const char *name, const std::string &object = "/") const {
    return r_.num_attr<std::int64_t>(object, name, 1)[0];
  }
  std::vector<std::string> strings(const std::string &name) const { return r_.strings(name, rows(name)); }

private:
  std::string path_;
  h5::Handle file_;
  h5::Reader r_;
};

/// The fields of one file, each read on its own: one that throws is "unreadable: <why>" and makes
/// the file unusable, with the first such failure as its problem.
class Fields {
public:
  explicit Fields(FileInfo &info) : info_(info) {}

  template <class F> void add(const std::string &key, F value) {
    try {
      info_.fields.emplace_back(key, value());
    } catch (const std::exception &e) {
      unreadable(key, e.what());
    }
  }
  /// Several fields from one read (value() returns them all); `key` names them when it fails.
  template <class F> void add_all(const std::string &key, F values) {
    try {
      for (auto &kv : values()) info_.fields.push_back(std::move(kv));
    } catch (const std::exception &e) {
      unreadable(key, e.what());
    }
  }
  /// A field whose value is a check: "ok" or "FAILED: <why>" (check() throws why).
  template <class F> void check(const std::string &key, const char *ok, F check) {
    try {
      check();
      info_.fields.emplace_back(key, ok);
    } catch (const std::exception &e) {
      info_.fields.emplace_back(key, fmt::format("FAILED: {}", e.what()));
      spoil(e.what());
    }
  }
  void unreadable(const std::string &key, const std::string &why) {
    info_.fields.emplace_back(key, "unreadable: " + why);
    spoil(why);
  }
  void spoil(const std::string &why) {
    if (!info_.usable) return;
    info_.usable = false;
    info_.problem = why;
  }

private:
  FileInfo &info_;
};

std::string num(double x) { return fmt::format("{:.9g}", x); }
std::string with_unit(double x, const char *unit) { return fmt::format("{} {}", num(x), unit); }

/// "n" or "n (a, b, c)", the names cut after a few.
std::string listing(std::size_t n, const std::vector<std::string> &names, const char *prefix = "") {
  constexpr std::size_t shown = 8;
  if (names.empty()) return fmt::format("{}", n);
  std::string s = fmt::format("{} ({}", n, prefix);
  for (std::size_t i = 0; i < names.size() && i < shown; ++i) s += (i > 0 ? ", " : "") + names[i];
  return s + (names.size() > shown ? ", ...)" : ")");
}
std::string listing(const std::vector<std::string> &names) { return listing(names.size(), names); }

std::string rows_text(const Peek &p, const std::string &name) { return fmt::format("{}", p.rows(name)); }

void read_deck(const Peek &p, FileInfo &info, Fields &f) {
  try {
    info.deck = p.str("deck");
  } catch (const std::exception &e) {
    f.unreadable("deck", e.what());
  }
}

void describe_checkpoint(const std::string &path, const Peek &p, FileInfo &info, Fields &f) {
  f.add("step", [&] { return fmt::format("{}", p.integer("step")); });
  f.add("time", [&] { return with_unit(p.real("time"), "s"); });
  f.add("bodies", [&] { return rows_text(p, "/bodies/gid"); });
  f.add("contacts", [&] { return rows_text(p, "/contacts/gid"); });
  f.add("walls", [&] { return rows_text(p, "/walls/point"); });
  f.add("templates", [&] { return listing(p.strings("/templates/name")); });
  f.add("kind", [&] { return p.str("kind"); });
  f.add("version", [&] { return p.str("version"); });
  f.add("ranks", [&] { return fmt::format("{} (wrote it)", p.integer("ranks")); });
  f.add("checksum", [&] { return p.str("checksum"); });
  f.check("checksum status", "ok (verified)", [&] { read_checkpoint(path); });
  f.add_all("state", [&] {
    const auto values = p.reader().dataset<double>("/state/value", {any});
    const auto names = p.reader().strings("/state/name", values.dims[0]);
    Pairs out;
    for (std::size_t s = 0; s < names.size(); ++s) out.emplace_back("state " + names[s], num(values.data[s]));
    if (out.empty()) out.emplace_back("state", "(none)");
    return out;
  });
  read_deck(p, info, f);
}

std::string box_text(const Peek &p) {
  const auto lo = p.reader().num_attr<double>("/box", "lo", 3), hi = p.reader().num_attr<double>("/box", "hi", 3);
  const auto periodic = p.reader().num_attr<std::int64_t>("/box", "periodic", 3);
  std::string axes;
  for (int a = 0; a < 3; ++a)
    if (periodic[static_cast<std::size_t>(a)] != 0) axes += std::string(axes.empty() ? "" : ", ") + "xyz"[a];
  return fmt::format("[{}, {}, {}] to [{}, {}, {}] m, {}", num(lo[0]), num(lo[1]), num(lo[2]), num(hi[0]), num(hi[1]),
                     num(hi[2]), axes.empty() ? std::string("not periodic") : "periodic in " + axes);
}

void describe_packing(const std::string &path, const Peek &p, FileInfo &info, Fields &f) {
  const std::string report = "/report";
  f.add("stones", [&] { return rows_text(p, "/stones/gid"); });
  f.add("templates", [&] { return listing(p.strings("/templates/name")); });
  f.add("material", [&] { return p.str("material"); });
  f.add("box", [&] { return box_text(p); });
  f.add("report count", [&] { return fmt::format("{}", p.integer("count", report)); });
  f.add("mass", [&] { return with_unit(p.real("mass", report), "kg"); });
  f.add("thickness", [&] {
    return fmt::format("{} m (target {} m)", num(p.real("thickness", report)), num(p.real("target_thickness", report)));
  });
  f.add("porosity", [&] { return num(p.real("porosity", report)); });
  f.add("max speed", [&] { return with_unit(p.real("max_speed", report), "m/s"); });
  f.add("ke per particle", [&] { return with_unit(p.real("ke_per_particle", report), "J"); });
  f.add("thresholds", [&] {
    return fmt::format("{} m/s, {} J", num(p.real("speed_threshold", report)), num(p.real("ke_threshold", report)));
  });
  f.add("deposition time", [&] { return with_unit(p.real("time", report), "s"); });
  f.add("sieves", [&] { return rows_text(p, "/report/sieve"); });
  f.check("check", "ok (read_packing accepts it)", [&] { read_packing(path); });
  read_deck(p, info, f);
}

std::vector<std::string> lines_of(const std::string &text) {
  std::vector<std::string> out;
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t end = std::min(text.find('\n', at), text.size());
    out.push_back(text.substr(at, end - at));
    at = end + 1;
  }
  return out;
}

void describe_snapshot(const std::string &, const Peek &p, FileInfo &, Fields &f) {
  f.add("time", [&] { return with_unit(p.real("time"), "s"); });
  f.add("step", [&] { return fmt::format("{}", p.integer("step")); });
  f.add("particles", [&] { return rows_text(p, "/centres/position"); });
  f.add("triangles", [&] { return rows_text(p, "/particles/triangles"); });
  f.add("walls", [&] { return listing(p.rows("/walls/points") / 4, lines_of(p.str("names", "/walls"))); });
}

void describe_series(const std::string &, const Peek &p, FileInfo &info, Fields &f) {
  f.add("rows", [&] { return rows_text(p, "/step"); });
  f.add("time range", [&] {
    const auto t = p.reader().dataset<double>("/time", {any});
    if (t.data.empty()) return std::string("(no rows)");
    return fmt::format("{} to {} s", num(t.data.front()), num(t.data.back()));
  });
  f.add("probes", [&] {
    std::vector<std::string> gids;
    for (std::int64_t g : p.reader().dataset<std::int64_t>("/probes/gid", {any}).data)
      gids.push_back(fmt::format("{}", g));
    return listing(gids.size(), gids, "gids ");
  });
  f.add("sleeper", [&] {
    if (!p.has("/sleeper")) return std::string("no");
    const std::string s = "/sleeper";
    return fmt::format("yes ({} Hz, load {} to {} N from t = {} s, mass {} kg)", num(p.real("frequency", s)),
                       num(p.real("load_min", s)), num(p.real("load_max", s)), num(p.real("cyclic_start", s)),
                       num(p.real("mass", s)));
  });
  f.add("cycles", [&] { return rows_text(p, "/cycles/cycle"); });
  read_deck(p, info, f);
}

void describe_final(const std::string &, const Peek &p, FileInfo &info, Fields &f) {
  f.add("step", [&] { return fmt::format("{}", p.integer("step")); });
  f.add("time", [&] { return with_unit(p.real("time"), "s"); });
  f.add("particles", [&] { return rows_text(p, "/particles/gid"); });
  read_deck(p, info, f);
}

struct Kind {
  const char *format, *name;
  void (*describe)(const std::string &, const Peek &, FileInfo &, Fields &);
};

constexpr std::array<Kind, 5> kinds{{{"polydem-checkpoint-2", "checkpoint", describe_checkpoint},
                                     {"polydem-packing-1", "packing", describe_packing},
                                     {"polydem-snapshot-1", "snapshot", describe_snapshot},
                                     {"polydem-series-1", "series", describe_series},
                                     {"polydem-final-1", "final state", describe_final}}};

/// Whether the HDF5 signature is where HDF5 looks for it: at 0, 512, 1024, 2048, ... bytes.
bool has_hdf5_signature(const std::string &path, std::uintmax_t size) {
  constexpr std::string_view signature("\x89HDF\r\n\x1a\n", 8);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(fmt::format("{}: cannot be read", path));
  std::array<char, 8> head{};
  for (std::uintmax_t at = 0; at + head.size() <= size; at = at == 0 ? 512 : 2 * at) {
    in.seekg(static_cast<std::streamoff>(at));
    if (!in.read(head.data(), head.size())) return false;
    if (std::string_view(head.data(), head.size()) == signature) return true;
  }
  return false;
}

h5::Handle open_read_only(const std::string &path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) throw Error(fmt::format("{}: does not exist", path));
  if (!fs::is_regular_file(path, ec)) throw Error(fmt::format("{}: is not a regular file", path));
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec || !has_hdf5_signature(path, size)) throw Error(fmt::format("{}: is not an HDF5 file", path));
  try {
    const h5::Where w{path, ""};
    h5::Handle fapl(h5::check_id(H5Pcreate(H5P_FILE_ACCESS), w, "create a file-access list for"), H5Pclose);
    h5::check(H5Pset_fapl_sec2(fapl.get()), w, "select the sec2 driver for");
    return h5::Handle(h5::check_id(H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl.get()), w, "open file"), H5Fclose);
  } catch (const Error &e) {
    throw Error(fmt::format("{}: is an HDF5 file that HDF5 cannot open (truncated or damaged?): {}", path, e.what()));
  }
}

std::string format_of(const std::string &path, const Peek &p) {
  if (!p.has_root_attr("format")) throw Error(fmt::format("{}: not a polydem file (format attribute missing)", path));
  try {
    return p.str("format");
  } catch (const Error &) {
    throw Error(fmt::format("{}: not a polydem file (format attribute is not a string)", path));
  }
}

} // namespace

FileInfo describe_file(const std::string &path) {
  h5::Quiet quiet;
  const Peek p(path, open_read_only(path));
  FileInfo info;
  info.format = format_of(path, p);
  for (const Kind &k : kinds) {
    if (info.format != k.format) continue;
    info.kind = k.name;
    Fields f(info);
    k.describe(path, p, info, f);
    return info;
  }
  std::string known;
  for (const Kind &k : kinds) known += std::string(known.empty() ? "" : ", ") + k.format;
  throw Error(
      fmt::format("{}: not a polydem file (format attribute '{}', expected one of {})", path, info.format, known));
}

} // namespace polydem::io
