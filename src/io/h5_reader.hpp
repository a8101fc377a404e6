#pragma once
// Internal to src/io: Reader, a read-only HDF5 file whose every object is checked for presence,
// class and shape as it is read; failures throw polydem::Error "<label> '<path>': <object> <what>"
// (label: "packing", "checkpoint", ...). Used by the packing and checkpoint readers.

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <fmt/format.h>

#include "h5_handle.hpp"
#include "polydem/core/error.hpp"

namespace polydem::io::h5 {

constexpr hsize_t any = std::numeric_limits<hsize_t>::max(); ///< an extent read, not checked

template <class T> struct Array {
  std::vector<hsize_t> dims;
  std::vector<T> data;
};

class Reader {
public:
  Reader(const std::string &path, std::string label) : path_(path), label_(std::move(label)) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) fail("", "does not exist");
    const h5::Where w{path_, ""};
    h5::Handle fapl(h5::check_id(H5Pcreate(H5P_FILE_ACCESS), w, "create a file-access list for"), H5Pclose);
    h5::check(H5Pset_fapl_sec2(fapl.get()), w, "select the sec2 driver for");
#if H5_VERSION_GE(1, 12, 0)
    const htri_t is_hdf5 = H5Fis_accessible(path.c_str(), fapl.get());
#else
    const htri_t is_hdf5 = H5Fis_hdf5(path.c_str());
#endif
    if (is_hdf5 == 0) fail("", "is not an HDF5 file");
    file_ = h5::Handle(h5::check_id(H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl.get()), w, "open file"), H5Fclose);
  }

  [[noreturn]] void fail(std::string_view object, std::string_view what) const {
    if (object.empty()) throw Error(fmt::format("{} '{}': {}", label_, path_, what));
    throw Error(fmt::format("{} '{}': {} {}", label_, path_, object, what));
  }

  void require_group(const std::string &name) const {
    if (H5Lexists(file_.get(), name.c_str(), H5P_DEFAULT) <= 0) fail(fmt::format("group {}", name), "is missing");
    h5::Handle o(h5::check_id(H5Oopen(file_.get(), name.c_str(), H5P_DEFAULT), {path_, name}, "open"), H5Oclose);
    if (H5Iget_type(o.get()) != H5I_GROUP) fail(name, "is not a group");
  }

  std::string str_attr(const std::string &object, const char *name) const {
    const std::string what = attr_name(object, name);
    h5::Handle a = open_attr(object, name, H5S_SCALAR, 1);
    h5::Handle t(h5::check_id(H5Aget_type(a.get()), {path_, object}, "get the type of " + what), H5Tclose);
    if (H5Tget_class(t.get()) != H5T_STRING || H5Tis_variable_str(t.get()) <= 0)
      fail(what, "is not a variable-length string");
    char *s = nullptr;
    h5::check(H5Aread(a.get(), t.get(), &s), {path_, object}, "read " + what);
    std::string out = s ? s : "";
    if (s) H5free_memory(s);
    return out;
  }

  /// A numeric attribute of `n` values (n = 1: a scalar), of the class of T (float64 or int64 in
  /// memory).
  template <class T> std::vector<T> num_attr(const std::string &object, const char *name, hsize_t n) const {
    const std::string what = attr_name(object, name);
    const bool is_float = std::is_floating_point_v<T>;
    h5::Handle a = open_attr(object, name, n == 1 ? H5S_SCALAR : H5S_SIMPLE, n);
    h5::Handle t(h5::check_id(H5Aget_type(a.get()), {path_, object}, "get the type of " + what), H5Tclose);
    if (H5Tget_class(t.get()) != (is_float ? H5T_FLOAT : H5T_INTEGER))
      fail(what, is_float ? "is not a floating-point number" : "is not an integer");
    std::vector<T> out(n);
    h5::check(H5Aread(a.get(), is_float ? H5T_NATIVE_DOUBLE : H5T_NATIVE_INT64, out.data()), {path_, object},
              "read " + what);
    return out;
  }

  /// A numeric dataset: present, of the class of T (float64 or int64 in memory), of rank
  /// dims.size() and of the extents in `dims` where they are not `any`.
  template <class T> Array<T> dataset(const std::string &name, const std::vector<hsize_t> &dims) const {
    const bool is_float = std::is_floating_point_v<T>;
    h5::Handle d = open_dataset(name);
    check_class(d, name, is_float ? H5T_FLOAT : H5T_INTEGER, is_float ? "a floating-point" : "an integer");
    Array<T> a;
    a.dims = extents(d, name, dims);
    hsize_t n = 1;
    for (hsize_t x : a.dims) n *= x;
    a.data.resize(n);
    if (n > 0)
      h5::check(H5Dread(d.get(), is_float ? H5T_NATIVE_DOUBLE : H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                        a.data.data()),
                {path_, name}, "read dataset");
    return a;
  }

  /// A 1-D dataset of `n` variable-length strings.
  std::vector<std::string> strings(const std::string &name, hsize_t n) const {
    h5::Handle d = open_dataset(name);
    const h5::Where w{path_, name};
    h5::Handle ft(h5::check_id(H5Dget_type(d.get()), w, "get the type of dataset"), H5Tclose);
    if (H5Tget_class(ft.get()) != H5T_STRING || H5Tis_variable_str(ft.get()) <= 0)
      fail(name, "is not a dataset of variable-length strings");
    extents(d, name, {n});
    std::vector<std::string> out;
    if (n == 0) return out;
    h5::Handle mt(h5::check_id(H5Tcopy(H5T_C_S1), w, "create a string type for"), H5Tclose);
    h5::check(H5Tset_size(mt.get(), H5T_VARIABLE), w, "create a string type for");
    h5::check(H5Tset_cset(mt.get(), H5Tget_cset(ft.get())), w, "create a string type for");
    std::vector<char *> text(n, nullptr);
    h5::check(H5Dread(d.get(), mt.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, text.data()), w, "read dataset");
    for (const char *s : text) out.emplace_back(s ? s : "");
    h5::Handle space(h5::check_id(H5Dget_space(d.get()), w, "get the dataspace of dataset"), H5Sclose);
#if H5_VERSION_GE(1, 12, 0)
    h5::check(H5Treclaim(mt.get(), space.get(), H5P_DEFAULT, text.data()), w, "free the strings of dataset");
#else
    h5::check(H5Dvlen_reclaim(mt.get(), space.get(), H5P_DEFAULT, text.data()), w, "free the strings of dataset");
#endif
    return out;
  }

private:
  static std::string attr_name(const std::string &object, const char *name) {
    return fmt::format("attribute '{}' of {}", name, object);
  }

  h5::Handle open_attr(const std::string &object, const char *name, H5S_class_t cls, hsize_t n) const {
    const std::string what = attr_name(object, name);
    const h5::Where w{path_, object};
    if (H5Aexists_by_name(file_.get(), object.c_str(), name, H5P_DEFAULT) <= 0) fail(what, "is missing");
    h5::Handle a(
        h5::check_id(H5Aopen_by_name(file_.get(), object.c_str(), name, H5P_DEFAULT, H5P_DEFAULT), w, "open " + what),
        H5Aclose);
    h5::Handle s(h5::check_id(H5Aget_space(a.get()), w, "get the dataspace of " + what), H5Sclose);
    const bool ok = H5Sget_simple_extent_type(s.get()) == cls && H5Sget_simple_extent_npoints(s.get()) == hssize_t(n) &&
                    H5Sget_simple_extent_ndims(s.get()) == (cls == H5S_SCALAR ? 0 : 1);
    if (!ok) fail(what, n == 1 ? "is not a scalar" : fmt::format("does not hold {} values", n));
    return a;
  }

  h5::Handle open_dataset(const std::string &name) const {
    if (H5Lexists(file_.get(), name.c_str(), H5P_DEFAULT) <= 0) fail(fmt::format("dataset {}", name), "is missing");
    return h5::Handle(h5::check_id(H5Dopen2(file_.get(), name.c_str(), H5P_DEFAULT), {path_, name}, "open dataset"),
                      H5Dclose);
  }

  void check_class(const h5::Handle &d, const std::string &name, H5T_class_t cls, const char *what) const {
    h5::Handle t(h5::check_id(H5Dget_type(d.get()), {path_, name}, "get the type of dataset"), H5Tclose);
    if (H5Tget_class(t.get()) != cls) fail(name, fmt::format("is not {} dataset", what));
  }

  /// The dataset's extents, checked against `expected` (`any` matches every extent).
  std::vector<hsize_t> extents(const h5::Handle &d, const std::string &name,
                               const std::vector<hsize_t> &expected) const {
    const h5::Where w{path_, name};
    h5::Handle s(h5::check_id(H5Dget_space(d.get()), w, "get the dataspace of dataset"), H5Sclose);
    const int rank = H5Sget_simple_extent_ndims(s.get());
    std::vector<hsize_t> dims(static_cast<std::size_t>(std::max(rank, 0)));
    if (rank >= 0) h5::check(H5Sget_simple_extent_dims(s.get(), dims.data(), nullptr), w, "get the extents of");
    bool ok = rank == static_cast<int>(expected.size());
    for (std::size_t i = 0; ok && i < dims.size(); ++i) ok = expected[i] == any || expected[i] == dims[i];
    if (!ok) fail(name, fmt::format("has shape {}, expected {}", shape_text(dims), shape_text(expected)));
    return dims;
  }

  static std::string shape_text(const std::vector<hsize_t> &dims) {
    std::string s = "(";
    for (std::size_t i = 0; i < dims.size(); ++i) {
      if (i > 0) s.append(", ");
      if (dims[i] == any)
        s.append("*");
      else
        s.append(fmt::format("{}", dims[i]));
    }
    s.append(dims.size() == 1 ? ",)" : ")");
    return s;
  }

  std::string path_, label_;
  h5::Handle file_;
};

} // namespace polydem::io::h5
