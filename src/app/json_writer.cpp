#include "json_writer.hpp"

#include <cmath>

#include <fmt/format.h>

namespace polydem::app {

void JsonWriter::before_value() {
  if (after_key_) {
    after_key_ = false;
    return;
  }
  if (!empty_.empty()) {
    if (!empty_.back()) out_ << ',';
    empty_.back() = false;
  }
}

JsonWriter &JsonWriter::begin_object() {
  before_value();
  out_ << '{';
  empty_.push_back(true);
  return *this;
}

JsonWriter &JsonWriter::end_object() {
  out_ << '}';
  empty_.pop_back();
  return *this;
}

JsonWriter &JsonWriter::begin_array() {
  before_value();
  out_ << '[';
  empty_.push_back(true);
  return *this;
}

JsonWriter &JsonWriter::end_array() {
  out_ << ']';
  empty_.pop_back();
  return *this;
}

JsonWriter &JsonWriter::key(std::string_view name) {
  before_value();
  write_string(name);
  out_ << ':';
  after_key_ = true;
  return *this;
}

JsonWriter &JsonWriter::value(double v) {
  before_value();
  if (std::isfinite(v))
    out_ << fmt::format("{:.17g}", v);
  else
    out_ << "null";
  return *this;
}

JsonWriter &JsonWriter::value(long long v) {
  before_value();
  out_ << v;
  return *this;
}

JsonWriter &JsonWriter::value(std::string_view v) {
  before_value();
  write_string(v);
  return *this;
}

JsonWriter &JsonWriter::value(const Vec3 &v) {
  begin_array();
  for (int i = 0; i < 3; ++i) value(v[i]);
  return end_array();
}

JsonWriter &JsonWriter::value(const Mat3 &m) {
  begin_array();
  for (int i = 0; i < 3; ++i) value(Vec3{m(i, 0), m(i, 1), m(i, 2)});
  return end_array();
}

void JsonWriter::write_string(std::string_view s) {
  out_ << '"';
  for (const char c : s) {
    switch (c) {
    case '"':
      out_ << "\\\"";
      break;
    case '\\':
      out_ << "\\\\";
      break;
    case '\n':
      out_ << "\\n";
      break;
    case '\t':
      out_ << "\\t";
      break;
    case '\r':
      out_ << "\\r";
      break;
    default:
      if (static_cast<unsigned char>(c) < 0x20)
        out_ << fmt::format("\\u{:04x}", static_cast<unsigned>(c));
      else
        out_ << c;
    }
  }
  out_ << '"';
}

} // namespace polydem::app
