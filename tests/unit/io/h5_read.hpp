#pragma once
// Test-only: reads HDF5 files back with the C API, independently of the writers' helpers.
// Every failure throws std::runtime_error naming the file and the object.

#include <hdf5.h>

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace polydem::test {

class H5Read {
public:
  explicit H5Read(const std::string &path) : path_(path) {
    id_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (id_ < 0) throw std::runtime_error("cannot open " + path);
  }
  ~H5Read() { H5Fclose(id_); }
  H5Read(const H5Read &) = delete;
  H5Read &operator=(const H5Read &) = delete;

  template <class T> struct Array {
    std::vector<hsize_t> dims, maxdims;
    std::vector<T> data;
  };

  bool exists(const std::string &name) const { return H5Lexists(id_, name.c_str(), H5P_DEFAULT) > 0; }

  Array<double> f64(const std::string &name) const { return read<double>(name, H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE); }
  Array<std::int64_t> i64(const std::string &name) const {
    return read<std::int64_t>(name, H5T_NATIVE_INT64, H5T_STD_I64LE);
  }
  Array<std::int32_t> i32(const std::string &name) const {
    return read<std::int32_t>(name, H5T_NATIVE_INT32, H5T_STD_I32LE);
  }

  /// A variable-length string attribute of `object` ("/" for the root).
  std::string str_attr(const std::string &object, const std::string &name) const {
    const hid_t a = open_attr(object, name);
    const hid_t t = H5Aget_type(a);
    const bool ok = t >= 0 && H5Tget_class(t) == H5T_STRING && H5Tis_variable_str(t) > 0;
    char *s = nullptr;
    const herr_t rc = ok ? H5Aread(a, t, &s) : -1;
    std::string out = s ? s : "";
    if (s) H5free_memory(s);
    if (t >= 0) H5Tclose(t);
    H5Aclose(a);
    if (rc < 0) throw std::runtime_error(where(object + "@" + name) + ": not a variable-length string");
    return out;
  }
  double f64_attr(const std::string &object, const std::string &name) const {
    double v = 0;
    scalar_attr(object, name, H5T_NATIVE_DOUBLE, &v);
    return v;
  }
  std::int64_t i64_attr(const std::string &object, const std::string &name) const {
    std::int64_t v = 0;
    scalar_attr(object, name, H5T_NATIVE_INT64, &v);
    return v;
  }
  /// Chunk dimensions of a dataset, empty when it is not chunked.
  std::vector<hsize_t> chunk(const std::string &name) const {
    const hid_t d = open_dataset(name);
    const hid_t p = H5Dget_create_plist(d);
    std::vector<hsize_t> c(8);
    const int rank = H5Pget_layout(p) == H5D_CHUNKED ? H5Pget_chunk(p, 8, c.data()) : 0;
    H5Pclose(p);
    H5Dclose(d);
    c.resize(static_cast<std::size_t>(std::max(rank, 0)));
    return c;
  }

private:
  std::string where(const std::string &name) const { return path_ + ":" + name; }
  hid_t open_dataset(const std::string &name) const {
    const hid_t d = H5Dopen2(id_, name.c_str(), H5P_DEFAULT);
    if (d < 0) throw std::runtime_error(where(name) + ": no such dataset");
    return d;
  }
  hid_t open_attr(const std::string &object, const std::string &name) const {
    const hid_t a = H5Aopen_by_name(id_, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
    if (a < 0) throw std::runtime_error(where(object + "@" + name) + ": no such attribute");
    return a;
  }
  void scalar_attr(const std::string &object, const std::string &name, hid_t mem, void *out) const {
    const hid_t a = open_attr(object, name);
    const herr_t rc = H5Aread(a, mem, out);
    H5Aclose(a);
    if (rc < 0) throw std::runtime_error(where(object + "@" + name) + ": cannot read");
  }
  /// Reads a whole dataset, checking that its file type is exactly `expected`.
  template <class T> Array<T> read(const std::string &name, hid_t mem, hid_t expected) const {
    const hid_t d = open_dataset(name);
    const hid_t t = H5Dget_type(d);
    const hid_t s = H5Dget_space(d);
    Array<T> a;
    const int rank = H5Sget_simple_extent_ndims(s);
    bool ok = t >= 0 && s >= 0 && rank >= 0 && H5Tequal(t, expected) > 0;
    if (ok) {
      a.dims.resize(static_cast<std::size_t>(rank));
      a.maxdims.resize(static_cast<std::size_t>(rank));
      ok = H5Sget_simple_extent_dims(s, a.dims.data(), a.maxdims.data()) >= 0;
    }
    if (ok) {
      hsize_t n = 1;
      for (hsize_t x : a.dims) n *= x;
      a.data.resize(n);
      ok = n == 0 || H5Dread(d, mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, a.data.data()) >= 0;
    }
    if (s >= 0) H5Sclose(s);
    if (t >= 0) H5Tclose(t);
    H5Dclose(d);
    if (!ok) throw std::runtime_error(where(name) + ": wrong type or unreadable");
    return a;
  }

  std::string path_;
  hid_t id_ = H5I_INVALID_HID;
};

} // namespace polydem::test
