#pragma once
// JsonWriter: a minimal streaming JSON writer for the `--json` outputs of the command line.
// Compact output; numbers with full precision ("{:.17g}", so doubles round-trip); strings
// escaped; non-finite numbers written as null (JSON has no NaN or infinity). The caller keeps
// begin_* / end_* balanced; key() is required before each value inside an object.

#include <ostream>
#include <string_view>
#include <vector>

#include "polydem/core/mat3.hpp"

namespace polydem::app {

class JsonWriter {
public:
  explicit JsonWriter(std::ostream &out) : out_(out) {}

  JsonWriter &begin_object();
  JsonWriter &end_object();
  JsonWriter &begin_array();
  JsonWriter &end_array();
  JsonWriter &key(std::string_view name);

  JsonWriter &value(double v);
  JsonWriter &value(long long v);
  JsonWriter &value(int v) { return value(static_cast<long long>(v)); }
  JsonWriter &value(std::string_view v);
  JsonWriter &value(const char *v) { return value(std::string_view(v)); }
  JsonWriter &value(const Vec3 &v); ///< [x, y, z]
  JsonWriter &value(const Mat3 &m); ///< [[row 0], [row 1], [row 2]]

  /// key(name) then value(v).
  template <class T> JsonWriter &field(std::string_view name, const T &v) {
    key(name);
    return value(v);
  }

private:
  void before_value(); ///< writes the comma between elements of the enclosing container
  void write_string(std::string_view s);

  std::ostream &out_;
  std::vector<bool> empty_; ///< per open container: nothing written into it yet
  bool after_key_ = false;
};

} // namespace polydem::app
