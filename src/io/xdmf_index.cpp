#include "xdmf_index.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include <fmt/format.h>

#include "h5_handle.hpp"
#include "polydem/core/error.hpp"

namespace polydem::io::xdmf {

namespace {

/// One dataset as the index declares it: XDMF NumberType and Precision (bytes), columns (0: a
/// vector of one value per row).
struct Item {
  const char *name;
  const char *number_type;
  int precision;
  int cols;
};

/// One grid of a snapshot: its HDF5 group, topology, connectivity and geometry datasets and its
/// fields. Must match what snapshot_writer.cpp writes (tools/post/check_xdmf.py checks it).
struct GridSpec {
  const char *name;
  const char *topology;
  int nodes_per_cell;
  Item connectivity, geometry;
  const char *center;
  std::vector<Item> fields;
};

const std::array<GridSpec, n_grids> &grid_specs() {
  static const std::array<GridSpec, n_grids> specs{{
      {"particles",
       "Triangle",
       3,
       {"triangles", "Int", 8, 3},
       {"points", "Float", 8, 3},
       "Cell",
       {{"gid", "Int", 8, 0},
        {"shape_id", "Int", 4, 0},
        {"velocity", "Float", 8, 3},
        {"contacts", "Int", 4, 0},
        {"radius", "Float", 8, 0}}},
      {"centres",
       "Polyvertex",
       1,
       {"vertices", "Int", 8, 0},
       {"position", "Float", 8, 3},
       "Node",
       {{"velocity", "Float", 8, 3},
        {"angular_velocity", "Float", 8, 3},
        {"gid", "Int", 8, 0},
        {"shape_id", "Int", 4, 0},
        {"contacts", "Int", 4, 0},
        {"radius", "Float", 8, 0}}},
      {"walls", "Triangle", 3, {"triangles", "Int", 8, 3}, {"points", "Float", 8, 3}, "Cell", {{"wall", "Int", 4, 0}}},
  }};
  return specs;
}

std::string data_item(const Item &item, std::uint64_t rows, const std::string &file, const char *group,
                      const char *indent) {
  const std::string dims = item.cols == 0 ? fmt::format("{}", rows) : fmt::format("{} {}", rows, item.cols);
  return fmt::format("{}<DataItem Dimensions=\"{}\" NumberType=\"{}\" Precision=\"{}\" "
                     "Format=\"HDF\">snapshots/{}:/{}/{}</DataItem>\n",
                     indent, dims, item.number_type, item.precision, file, group, item.name);
}

std::string grid_text(const GridSpec &g, const Extent &e, const std::string &file, const std::string &time) {
  std::string s = fmt::format("        <Grid Name=\"{}\" GridType=\"Uniform\">\n", g.name);
  s += fmt::format("          <Time Value=\"{}\"/>\n", time);
  s += fmt::format("          <Topology TopologyType=\"{}\" NumberOfElements=\"{}\" NodesPerElement=\"{}\">\n",
                   g.topology, e.cells, g.nodes_per_cell);
  s += data_item(g.connectivity, e.cells, file, g.name, "            ");
  s += "          </Topology>\n          <Geometry GeometryType=\"XYZ\">\n";
  s += data_item(g.geometry, e.points, file, g.name, "            ");
  s += "          </Geometry>\n";
  const std::uint64_t rows = std::string_view(g.center) == "Cell" ? e.cells : e.points;
  for (const Item &f : g.fields) {
    s += fmt::format("          <Attribute Name=\"{}\" AttributeType=\"{}\" Center=\"{}\">\n", f.name,
                     f.cols == 0 ? "Scalar" : "Vector", g.center);
    s += data_item(f, rows, file, g.name, "            ");
    s += "          </Attribute>\n";
  }
  return s + "        </Grid>\n";
}

} // namespace

std::string file_name(int index) { return fmt::format("snap_{:06d}.h5", index); }

std::string index_text(const std::vector<Entry> &entries) {
  std::string s = "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
                  "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
                  "<Xdmf Version=\"3.0\" xmlns:xi=\"http://www.w3.org/2001/XInclude\">\n"
                  "  <Domain>\n"
                  "    <Grid Name=\"snapshots\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const Entry &e : entries) {
    const std::string file = file_name(e.index), time = fmt::format("{:.17g}", e.time);
    s += fmt::format("      <Grid Name=\"snap_{:06d}\" GridType=\"Collection\" CollectionType=\"Spatial\">\n", e.index);
    s += fmt::format("        <Time Value=\"{}\"/>\n", time);
    s += fmt::format("        <Information Name=\"step\" Value=\"{}\"/>\n", e.step);
    for (int g = 0; g < n_grids; ++g) {
      const Extent &x = e.grid[static_cast<std::size_t>(g)];
      if (x.cells > 0) s += grid_text(grid_specs()[static_cast<std::size_t>(g)], x, file, time); // empty: left out
    }
    s += "      </Grid>\n";
  }
  return s + "    </Grid>\n  </Domain>\n</Xdmf>\n";
}

void write_index(const std::string &path, const std::vector<Entry> &entries) {
  const std::string text = index_text(entries), tmp = path + ".tmp";
  std::FILE *f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw Error(fmt::format("snapshots: cannot create '{}': {}", tmp, std::strerror(errno)));
  errno = 0;
  const bool wrote = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  const int err = errno;
  const bool closed = std::fclose(f) == 0;
  std::error_code ec;
  if (!wrote || !closed) {
    std::filesystem::remove(tmp, ec);
    throw Error(fmt::format("snapshots: cannot write '{}': {}", tmp, err ? std::strerror(err) : "write failed"));
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw Error(fmt::format("snapshots: cannot rename '{}' to '{}': {}", tmp, path, ec.message()));
  }
}

namespace {

void read_attribute(const h5::Handle &file, const std::string &path, const char *name, hid_t mem, void *out) {
  const h5::Where w{path, "/"};
  const std::string action = fmt::format("read attribute '{}' of", name);
  h5::Handle a(h5::check_id(H5Aopen_by_name(file.get(), "/", name, H5P_DEFAULT, H5P_DEFAULT), w, action), H5Aclose);
  h5::check(H5Aread(a.get(), mem, out), w, action);
  a.close(w);
}

/// The extent of the first dimension of dataset `name`.
std::uint64_t rows_of(const h5::Handle &file, const std::string &path, const std::string &name) {
  const h5::Where w{path, name};
  h5::Handle d(h5::check_id(H5Dopen2(file.get(), name.c_str(), H5P_DEFAULT), w, "open dataset"), H5Dclose);
  h5::Handle s(h5::check_id(H5Dget_space(d.get()), w, "get the dataspace of dataset"), H5Sclose);
  const int rank = h5::check(H5Sget_simple_extent_ndims(s.get()), w, "get the rank of dataset");
  if (rank < 1 || rank > 2) throw Error(fmt::format("snapshots: dataset '{}' in '{}' has rank {}", name, path, rank));
  hsize_t dims[2] = {0, 0};
  h5::check(H5Sget_simple_extent_dims(s.get(), dims, nullptr), w, "get the extent of dataset");
  return dims[0];
}

} // namespace

Entry read_entry(const std::string &path, int index) {
  h5::Quiet quiet;
  const h5::Where w{path, ""};
  if (!std::filesystem::is_regular_file(path))
    throw Error(fmt::format("snapshots: cannot restart the index: '{}' does not exist", path));
  h5::Handle fapl(h5::check_id(H5Pcreate(H5P_FILE_ACCESS), w, "create a file-access list for"), H5Pclose);
  h5::check(H5Pset_fapl_sec2(fapl.get()), w, "select the sec2 driver for");
  h5::Handle file(h5::check_id(H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl.get()), w, "open file"), H5Fclose);
  Entry e;
  e.index = index;
  read_attribute(file, path, "time", H5T_NATIVE_DOUBLE, &e.time);
  read_attribute(file, path, "step", H5T_NATIVE_INT64, &e.step);
  for (int g = 0; g < n_grids; ++g) {
    const GridSpec &spec = grid_specs()[static_cast<std::size_t>(g)];
    const std::string group = std::string("/") + spec.name + "/";
    Extent &x = e.grid[static_cast<std::size_t>(g)];
    x.points = rows_of(file, path, group + spec.geometry.name);
    x.cells = rows_of(file, path, group + spec.connectivity.name);
  }
  file.close(w);
  return e;
}

} // namespace polydem::io::xdmf
