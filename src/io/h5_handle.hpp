#pragma once
// Internal to src/io (never installed, never included outside src/io): RAII over HDF5 ids and
// checked HDF5 calls, shared by the writers.
//
// - Handle owns one hid_t and closes it with its matching H5*close (H5Fclose, H5Dclose, ...).
//   The destructor cannot throw, so it ignores a failed close; call close() where a failure
//   matters (files: H5Fclose writes the last metadata).
// - check()/check_id() turn a negative return into polydem::Error naming the file, the object in
//   it ("/probes/position", or the file itself), the action and HDF5's innermost message.
// - Quiet silences HDF5's own printing of its error stack while alive, so each failure is
//   reported once, in the exception. Every public io entry point that calls HDF5 holds one.
// - The helpers create files, groups, attributes and datasets with every code checked. File
//   types are explicit little-endian (I32LE, I64LE, IEEE F64LE); strings are variable-length UTF-8.
// - create_file(path, comm) and write_rows() are collective (parallel HDF5, MPI-IO driver): every
//   rank of the communicator calls them with the same arguments but its own rows.

#include <hdf5.h>
#ifndef H5_HAVE_PARALLEL
#error "polydem needs a parallel HDF5 (its hdf5.h brings mpi.h and the MPI-IO driver)"
#endif

#include <string>
#include <string_view>
#include <vector>

namespace polydem::io::h5 {

/// Where a call acts, for error messages: the file's path and the object's path inside it.
struct Where {
  std::string_view file;
  std::string_view object; ///< "" for the file itself
};

/// Throws polydem::Error: "HDF5: cannot <action> '<object>' in '<file>': <HDF5's message>".
[[noreturn]] void fail(const Where &where, std::string_view action);
inline herr_t check(herr_t rc, const Where &where, std::string_view action) {
  if (rc < 0) fail(where, action);
  return rc;
}
inline hid_t check_id(hid_t id, const Where &where, std::string_view action) {
  if (id < 0) fail(where, action);
  return id;
}

/// Silences HDF5's automatic error printing for its lifetime (restores the previous handler).
class Quiet {
public:
  Quiet();
  ~Quiet();
  Quiet(const Quiet &) = delete;
  Quiet &operator=(const Quiet &) = delete;

private:
  H5E_auto2_t func_ = nullptr;
  void *data_ = nullptr;
  bool restore_ = false;
};

/// Owns one HDF5 id.
class Handle {
public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  Handle(Handle &&o) noexcept : id_(o.id_), closer_(o.closer_) { o.id_ = H5I_INVALID_HID; }
  Handle &operator=(Handle &&o) noexcept;
  Handle(const Handle &) = delete;
  Handle &operator=(const Handle &) = delete;
  ~Handle() { reset(); }

  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  /// Closes now, throwing on failure; a no-op when already closed.
  void close(const Where &where);

private:
  void reset() noexcept;
  hid_t id_ = H5I_INVALID_HID;
  Closer closer_ = nullptr;
};

enum class Kind { Int32, Int64, Float64 };
hid_t file_type(Kind k); ///< the on-disk type (little-endian)
hid_t mem_type(Kind k);  ///< the matching native type

/// Creates (truncates) `path` with the default (sec2) driver.
Handle create_file(const std::string &path);
/// Collective over `comm`: creates (truncates) `path` with the MPI-IO driver (parallel HDF5).
Handle create_file(const std::string &path, MPI_Comm comm);
/// Opens the existing file `path` for reading and writing with the default (sec2) driver.
Handle open_file(const std::string &path);
/// Creates the group `name` (absolute path in the file) and closes it.
void create_group(const Handle &file, const std::string &path, const std::string &name);
/// H5Fflush of the whole file (to the operating system; no fsync).
void flush(const Handle &file, const std::string &path);

/// Scalar attributes on the object `object` (absolute path, "/" for the root).
void write_attribute(const Handle &file, const Where &where, const char *name, const std::string &value);
void write_attribute(const Handle &file, const Where &where, const char *name, double value);
void write_attribute(const Handle &file, const Where &where, const char *name, std::int64_t value);

/// A 1-D dataset of variable-length UTF-8 strings, with a `units` attribute.
void write_strings(const Handle &file, const std::string &path, const std::string &name,
                   const std::vector<std::string> &values, const char *units);

/// A fixed-size contiguous dataset `name` (absolute path) of shape `dims` (a 0 extent is
/// allowed), written at once from `data` (native, row-major) and given a `units` attribute.
void write_array(const Handle &file, const std::string &path, const std::string &name, Kind kind,
                 const std::vector<hsize_t> &dims, const void *data, const char *units);

/// Collective: a fixed-size contiguous dataset `name` of shape `dims` (rank 1 or 2; the same on
/// every rank), of which this rank writes the rows `rows` (global row indices, ascending, no two
/// ranks alike) from `data` (rows.size() rows, native, row-major) with a collective transfer. A
/// rank with no rows selects none and still takes part. Gives the dataset a `units` attribute.
void write_rows(const Handle &file, const std::string &path, const std::string &name, Kind kind,
                const std::vector<hsize_t> &dims, const std::vector<hsize_t> &rows, const void *data,
                const char *units);

/// A chunked dataset of shape (n, row_dims...) with an unlimited first dimension, grown one row
/// at a time, with a `units` attribute.
class Appendable {
public:
  Appendable() = default;
  Appendable(const Handle &file, const std::string &path, std::string name, Kind kind, std::vector<hsize_t> row_dims,
             const char *units);
  /// Opens the existing dataset `name` (created as above with these row dims) and cuts it to its
  /// first `rows` rows; throws naming it when it has fewer or other row dims.
  static Appendable open(const Handle &file, const std::string &path, std::string name, Kind kind,
                         std::vector<hsize_t> row_dims, hsize_t rows);
  /// Extends the dataset to `row + 1` rows and writes row `row` from `data` (native, row-major).
  void write_row(hsize_t row, const void *data);
  void close() { dset_.close({path_, name_}); }
  /// H5Dflush: the dataset's raw data and its object header (the extent) to the file.
  void flush();

private:
  Handle dset_;
  std::string path_, name_;
  Kind kind_ = Kind::Float64;
  std::vector<hsize_t> row_dims_;
};

} // namespace polydem::io::h5
