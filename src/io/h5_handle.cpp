#include "h5_handle.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "polydem/core/error.hpp"

namespace polydem::io::h5 {

namespace {

/// The innermost (most specific) message on HDF5's error stack, or "" when it is empty.
std::string innermost_message() {
  std::string msg;
  auto walk = [](unsigned n, const H5E_error2_t *e, void *out) -> herr_t {
    if (n == 0 && e->desc) *static_cast<std::string *>(out) = e->desc;
    return 0;
  };
  if (H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, walk, &msg) < 0) return "";
  return msg;
}

/// Rows per chunk of an appendable dataset: about 16 KiB per chunk, between 1 and 1024 rows. A
/// flush writes each dirty chunk whole, so chunks stay small.
hsize_t chunk_rows(hsize_t row_bytes) {
  constexpr hsize_t chunk_bytes = 16 * 1024, max_rows = 1024;
  return std::clamp<hsize_t>(chunk_bytes / std::max<hsize_t>(row_bytes, 1), 1, max_rows);
}

hsize_t element_bytes(Kind k) { return k == Kind::Int32 ? 4 : 8; }

} // namespace

void fail(const Where &where, std::string_view action) {
  const std::string detail = innermost_message();
  std::string msg = where.object.empty()
                        ? fmt::format("HDF5: cannot {} '{}'", action, where.file)
                        : fmt::format("HDF5: cannot {} '{}' in '{}'", action, where.object, where.file);
  if (!detail.empty()) msg += ": " + detail;
  throw Error(msg);
}

Quiet::Quiet() {
  if (H5Eget_auto2(H5E_DEFAULT, &func_, &data_) < 0) throw Error("HDF5: cannot read the error-printing handler");
  if (H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr) < 0) throw Error("HDF5: cannot silence the error printing");
  restore_ = true;
}

Quiet::~Quiet() {
  if (restore_) H5Eset_auto2(H5E_DEFAULT, func_, data_); // nothing to do about a failure here
}

Handle &Handle::operator=(Handle &&o) noexcept {
  if (this != &o) {
    reset();
    id_ = o.id_;
    closer_ = o.closer_;
    o.id_ = H5I_INVALID_HID;
  }
  return *this;
}

void Handle::reset() noexcept {
  if (id_ >= 0 && closer_) closer_(id_);
  id_ = H5I_INVALID_HID;
}

void Handle::close(const Where &where) {
  if (id_ < 0) return;
  const hid_t id = id_;
  id_ = H5I_INVALID_HID; // never closed twice, even when the close fails
  check(closer_(id), where, "close");
}

hid_t file_type(Kind k) {
  switch (k) {
  case Kind::Int32:
    return H5T_STD_I32LE;
  case Kind::Int64:
    return H5T_STD_I64LE;
  case Kind::Float64:
    break;
  }
  return H5T_IEEE_F64LE;
}

hid_t mem_type(Kind k) {
  switch (k) {
  case Kind::Int32:
    return H5T_NATIVE_INT32;
  case Kind::Int64:
    return H5T_NATIVE_INT64;
  case Kind::Float64:
    break;
  }
  return H5T_NATIVE_DOUBLE;
}

Handle create_file(const std::string &path) {
  const Where w{path, ""};
  Handle fapl(check_id(H5Pcreate(H5P_FILE_ACCESS), w, "create a file-access list for"), H5Pclose);
  check(H5Pset_fapl_sec2(fapl.get()), w, "select the sec2 driver for");
  return Handle(check_id(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()), w, "create file"), H5Fclose);
}

Handle create_file(const std::string &path, MPI_Comm comm) {
  const Where w{path, ""};
  Handle fapl(check_id(H5Pcreate(H5P_FILE_ACCESS), w, "create a file-access list for"), H5Pclose);
  check(H5Pset_fapl_mpio(fapl.get(), comm, MPI_INFO_NULL), w, "select the MPI-IO driver for");
  return Handle(check_id(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()), w, "create file"), H5Fclose);
}

Handle open_file(const std::string &path) {
  const Where w{path, ""};
  Handle fapl(check_id(H5Pcreate(H5P_FILE_ACCESS), w, "create a file-access list for"), H5Pclose);
  check(H5Pset_fapl_sec2(fapl.get()), w, "select the sec2 driver for");
  return Handle(check_id(H5Fopen(path.c_str(), H5F_ACC_RDWR, fapl.get()), w, "open file"), H5Fclose);
}

void create_group(const Handle &file, const std::string &path, const std::string &name) {
  const Where w{path, name};
  Handle g(check_id(H5Gcreate2(file.get(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), w, "create group"),
           H5Gclose);
  g.close(w);
}

void flush(const Handle &file, const std::string &path) {
  check(H5Fflush(file.get(), H5F_SCOPE_GLOBAL), {path, ""}, "flush");
}

namespace {

void write_scalar_attribute(const Handle &file, const Where &w, const char *name, hid_t ftype, hid_t mtype,
                            const void *value) {
  const std::string action = fmt::format("write attribute '{}' of", name);
  const std::string object = w.object.empty() ? std::string("/") : std::string(w.object);
  Handle space(check_id(H5Screate(H5S_SCALAR), w, action), H5Sclose);
  Handle attr(check_id(H5Acreate_by_name(file.get(), object.c_str(), name, ftype, space.get(), H5P_DEFAULT, H5P_DEFAULT,
                                         H5P_DEFAULT),
                       w, action),
              H5Aclose);
  check(H5Awrite(attr.get(), mtype, value), w, action);
  attr.close(w);
}

} // namespace

void write_attribute(const Handle &file, const Where &w, const char *name, const std::string &value) {
  const std::string action = fmt::format("write attribute '{}' of", name);
  Handle type(check_id(H5Tcopy(H5T_C_S1), w, action), H5Tclose);
  check(H5Tset_size(type.get(), H5T_VARIABLE), w, action);
  check(H5Tset_cset(type.get(), H5T_CSET_UTF8), w, action);
  const char *text = value.c_str();
  write_scalar_attribute(file, w, name, type.get(), type.get(), &text);
  type.close(w);
}

void write_attribute(const Handle &file, const Where &w, const char *name, double value) {
  write_scalar_attribute(file, w, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value);
}

void write_attribute(const Handle &file, const Where &w, const char *name, std::int64_t value) {
  write_scalar_attribute(file, w, name, H5T_STD_I64LE, H5T_NATIVE_INT64, &value);
}

void write_array(const Handle &file, const std::string &path, const std::string &name, Kind kind,
                 const std::vector<hsize_t> &dims, const void *data, const char *units) {
  const Where w{path, name};
  Handle space(check_id(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), w,
                        "create the dataspace of dataset"),
               H5Sclose);
  Handle dset(check_id(H5Dcreate2(file.get(), name.c_str(), file_type(kind), space.get(), H5P_DEFAULT, H5P_DEFAULT,
                                  H5P_DEFAULT),
                       w, "create dataset"),
              H5Dclose);
  hsize_t count = 1;
  for (hsize_t d : dims) count *= d;
  if (count > 0) check(H5Dwrite(dset.get(), mem_type(kind), H5S_ALL, H5S_ALL, H5P_DEFAULT, data), w, "write dataset");
  write_attribute(file, w, "units", std::string(units));
  dset.close(w);
  space.close(w);
}

namespace {

/// The file selection of `rows` (ascending) of a rank-1 or rank-2 dataspace, element by element
/// in row-major order (the order of the rows' data in memory).
void select_rows(hid_t fspace, const Where &w, const std::vector<hsize_t> &dims, const std::vector<hsize_t> &rows) {
  if (rows.empty()) {
    check(H5Sselect_none(fspace), w, "select no rows of dataset");
    return;
  }
  const hsize_t cols = dims.size() == 2 ? dims[1] : 1;
  std::vector<hsize_t> coord;
  coord.reserve(rows.size() * cols * dims.size());
  for (hsize_t r : rows) {
    if (dims.size() == 1)
      coord.push_back(r);
    else
      for (hsize_t c = 0; c < cols; ++c) coord.insert(coord.end(), {r, c});
  }
  check(H5Sselect_elements(fspace, H5S_SELECT_SET, rows.size() * cols, coord.data()), w, "select the rows of dataset");
}

} // namespace

void write_rows(const Handle &file, const std::string &path, const std::string &name, Kind kind,
                const std::vector<hsize_t> &dims, const std::vector<hsize_t> &rows, const void *data,
                const char *units) {
  const Where w{path, name};
  POLYDEM_VERIFY(dims.size() == 1 || dims.size() == 2,
                 fmt::format("io: dataset '{}' in '{}' must have rank 1 or 2", name, path));
  Handle fspace(check_id(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), w,
                         "create the dataspace of dataset"),
                H5Sclose);
  Handle dset(check_id(H5Dcreate2(file.get(), name.c_str(), file_type(kind), fspace.get(), H5P_DEFAULT, H5P_DEFAULT,
                                  H5P_DEFAULT),
                       w, "create dataset"),
              H5Dclose);
  if (dims[0] > 0) { // the same on every rank: all write, or none
    const hsize_t cols = dims.size() == 2 ? dims[1] : 1;
    const hsize_t mdims = std::max<hsize_t>(rows.size() * cols, 1);
    Handle mspace(check_id(H5Screate_simple(1, &mdims, nullptr), w, "create the memory dataspace of dataset"),
                  H5Sclose);
    if (rows.empty()) check(H5Sselect_none(mspace.get()), w, "select no rows of dataset");
    select_rows(fspace.get(), w, dims, rows);
    Handle dxpl(check_id(H5Pcreate(H5P_DATASET_XFER), w, "create a transfer list for dataset"), H5Pclose);
    check(H5Pset_dxpl_mpio(dxpl.get(), H5FD_MPIO_COLLECTIVE), w, "select collective transfer for dataset");
    const double none = 0; // HDF5 wants a buffer even when nothing is selected
    check(H5Dwrite(dset.get(), mem_type(kind), mspace.get(), fspace.get(), dxpl.get(), rows.empty() ? &none : data), w,
          "write dataset");
    dxpl.close(w);
    mspace.close(w);
  }
  write_attribute(file, w, "units", std::string(units));
  dset.close(w);
  fspace.close(w);
}

Appendable::Appendable(const Handle &file, const std::string &path, std::string name, Kind kind,
                       std::vector<hsize_t> row_dims, const char *units)
    : path_(path), name_(std::move(name)), kind_(kind), row_dims_(std::move(row_dims)) {
  const Where w{path_, name_};
  std::vector<hsize_t> dims{0}, maxdims{H5S_UNLIMITED}, chunk{0};
  hsize_t row_bytes = element_bytes(kind_);
  for (hsize_t d : row_dims_) {
    POLYDEM_VERIFY(d > 0, fmt::format("io: appendable dataset '{}' in '{}' needs non-empty rows", name_, path_));
    dims.push_back(d);
    maxdims.push_back(d);
    chunk.push_back(d);
    row_bytes *= d;
  }
  chunk[0] = chunk_rows(row_bytes);
  const int rank = static_cast<int>(dims.size());
  Handle space(check_id(H5Screate_simple(rank, dims.data(), maxdims.data()), w, "create the dataspace of dataset"),
               H5Sclose);
  Handle dcpl(check_id(H5Pcreate(H5P_DATASET_CREATE), w, "create the creation list of dataset"), H5Pclose);
  check(H5Pset_chunk(dcpl.get(), rank, chunk.data()), w, "set the chunks of dataset");
  dset_ = Handle(check_id(H5Dcreate2(file.get(), name_.c_str(), file_type(kind_), space.get(), H5P_DEFAULT, dcpl.get(),
                                     H5P_DEFAULT),
                          w, "create dataset"),
                 H5Dclose);
  write_attribute(file, w, "units", std::string(units));
}

Appendable Appendable::open(const Handle &file, const std::string &path, std::string name, Kind kind,
                            std::vector<hsize_t> row_dims, hsize_t rows) {
  Appendable a;
  a.path_ = path;
  a.name_ = std::move(name);
  a.kind_ = kind;
  a.row_dims_ = std::move(row_dims);
  const Where w{a.path_, a.name_};
  a.dset_ = Handle(check_id(H5Dopen2(file.get(), a.name_.c_str(), H5P_DEFAULT), w, "open dataset"), H5Dclose);
  Handle space(check_id(H5Dget_space(a.dset_.get()), w, "get the dataspace of dataset"), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  std::vector<hsize_t> dims(static_cast<std::size_t>(std::max(rank, 0)));
  if (rank > 0) check(H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr), w, "get the extents of");
  std::vector<hsize_t> expected{rows};
  expected.insert(expected.end(), a.row_dims_.begin(), a.row_dims_.end());
  const bool ok = dims.size() == expected.size() && dims[0] >= rows &&
                  std::equal(dims.begin() + 1, dims.end(), expected.begin() + 1);
  POLYDEM_VERIFY(
      ok, fmt::format("io: dataset '{}' in '{}' does not hold {} rows of the expected shape", a.name_, a.path_, rows));
  check(H5Dset_extent(a.dset_.get(), expected.data()), w, "cut dataset");
  return a;
}

void Appendable::write_row(hsize_t row, const void *data) {
  const Where w{path_, name_};
  std::vector<hsize_t> dims{row + 1}, start{row}, count{1};
  for (hsize_t d : row_dims_) {
    dims.push_back(d);
    start.push_back(0);
    count.push_back(d);
  }
  const int rank = static_cast<int>(dims.size());
  check(H5Dset_extent(dset_.get(), dims.data()), w, "extend dataset");
  Handle fspace(check_id(H5Dget_space(dset_.get()), w, "get the dataspace of dataset"), H5Sclose);
  check(H5Sselect_hyperslab(fspace.get(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr), w,
        "select a row of dataset");
  Handle mspace(check_id(H5Screate_simple(rank, count.data(), nullptr), w, "create a row dataspace for dataset"),
                H5Sclose);
  check(H5Dwrite(dset_.get(), mem_type(kind_), mspace.get(), fspace.get(), H5P_DEFAULT, data), w, "write a row of");
}

void Appendable::flush() { check(H5Dflush(dset_.get()), {path_, name_}, "flush dataset"); }

/// A 1-D dataset of variable-length UTF-8 strings, with a `units` attribute.
void write_strings(const Handle &file, const std::string &path, const std::string &name,
                   const std::vector<std::string> &values, const char *units) {
  const Where w{path, name};
  Handle type(check_id(H5Tcopy(H5T_C_S1), w, "create the string type of dataset"), H5Tclose);
  check(H5Tset_size(type.get(), H5T_VARIABLE), w, "create the string type of dataset");
  check(H5Tset_cset(type.get(), H5T_CSET_UTF8), w, "create the string type of dataset");
  const hsize_t n = values.size();
  Handle space(check_id(H5Screate_simple(1, &n, nullptr), w, "create the dataspace of dataset"), H5Sclose);
  Handle dset(
      check_id(H5Dcreate2(file.get(), name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), w,
               "create dataset"),
      H5Dclose);
  std::vector<const char *> text;
  text.reserve(values.size());
  for (const std::string &s : values) text.push_back(s.c_str());
  if (n > 0) check(H5Dwrite(dset.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, text.data()), w, "write dataset");
  write_attribute(file, w, "units", std::string(units));
  dset.close(w);
}

} // namespace polydem::io::h5
