#include "toml_writer.hpp"

#include <algorithm>
#include <sstream>
#include <vector>

#include <fmt/format.h>

namespace polydem::io::detail {

namespace {

std::string key_text(std::string_view k) {
  const bool bare =
      !k.empty() &&
      k.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_-") == std::string_view::npos;
  if (bare) return std::string(k);
  std::string s = "\"";
  for (const char c : k) {
    if (c == '"' || c == '\\') s += '\\';
    s += c;
  }
  return s + '"';
}

std::string string_text(std::string_view v) {
  std::string s = "\"";
  for (const char c : v) {
    if (c == '"' || c == '\\')
      s += fmt::format("\\{}", c);
    else if (static_cast<unsigned char>(c) < 0x20)
      s += fmt::format("\\u{:04x}", static_cast<int>(c));
    else
      s += c;
  }
  return s + '"';
}

/// Shortest round-trip form, always recognisable as a TOML float.
std::string float_text(double d) {
  std::string s = fmt::format("{}", d);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0"; // "n": inf and nan
  return s;
}

std::string value_text(const toml::node &n) {
  if (const auto *v = n.as_string()) return string_text(v->get());
  if (const auto *v = n.as_integer()) return fmt::format("{}", v->get());
  if (const auto *v = n.as_floating_point()) return float_text(v->get());
  if (const auto *v = n.as_boolean()) return v->get() ? "true" : "false";
  if (const auto *a = n.as_array()) {
    std::string s = "[";
    for (size_t k = 0; k < a->size(); ++k) s += (k ? ", " : "") + value_text(*a->get(k));
    return s + "]";
  }
  if (const auto *t = n.as_table()) {
    std::string s = "{";
    bool first = true;
    for (const auto &[k, v] : *t) {
      s += fmt::format("{}{} = {}", first ? " " : ", ", key_text(k.str()), value_text(v));
      first = false;
    }
    return s + " }";
  }
  std::ostringstream os; // dates and times: toml++'s own form
  n.visit([&](const auto &x) { os << x; });
  return os.str();
}

bool is_table_array(const toml::node &n) { return n.is_array_of_tables() && !n.as_array()->empty(); }

void write_table(std::string &out, const toml::table &t, const std::string &path) {
  for (const auto &[k, v] : t)
    if (!v.is_table() && !is_table_array(v)) out += fmt::format("{} = {}\n", key_text(k.str()), value_text(v));
  // Sub-tables in the order the deck gave them (toml++ sorts keys by name): the order of
  // [materials.*], [shapes.*], [walls.*] sets their ids, so text read back sets the same ones.
  std::vector<std::pair<const toml::key *, const toml::node *>> subs;
  for (const auto &[k, v] : t)
    if (v.is_table() || is_table_array(v)) subs.emplace_back(&k, &v);
  std::stable_sort(subs.begin(), subs.end(), [](const auto &a, const auto &b) {
    const toml::source_position &x = a.first->source().begin, &y = b.first->source().begin;
    return x.line != y.line ? x.line < y.line : x.column < y.column;
  });
  for (const auto &[k, v] : subs) {
    const std::string sub = path.empty() ? key_text(k->str()) : path + "." + key_text(k->str());
    if (const auto *child = v->as_table()) {
      out += fmt::format("\n[{}]\n", sub);
      write_table(out, *child, sub);
    } else {
      for (const toml::node &e : *v->as_array()) {
        out += fmt::format("\n[[{}]]\n", sub);
        write_table(out, *e.as_table(), sub);
      }
    }
  }
}

} // namespace

std::string to_toml(const toml::table &root) {
  std::string out;
  write_table(out, root, "");
  if (!out.empty() && out.front() == '\n') out.erase(0, 1);
  return out;
}

} // namespace polydem::io::detail
