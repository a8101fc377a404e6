#include "polydem/io/deck.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>

#include <fmt/format.h>

#include "polydem/core/error.hpp"
#include "toml_writer.hpp"

namespace polydem::io {

bool Range::contains(Real v) const {
  return std::isfinite(v) && (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
}

std::string Range::describe() const {
  std::string s;
  if (hi >= 1e308)
    s = fmt::format("a number {} {:g}", lo_open ? ">" : ">=", lo);
  else
    s = fmt::format("a number in {}{:g}, {:g}{}", lo_open ? "(" : "[", lo, hi, hi_open ? ")" : "]");
  return unit.empty() ? s : fmt::format("{} ({})", s, unit);
}

Range positive(std::string_view unit) { return {0, 1e308, true, false, unit}; }
Range non_negative(std::string_view unit) { return {0, 1e308, false, false, unit}; }

namespace {

/// "file:line:col"; a value that came from `--set key=value` is located by that override.
std::string location(const std::string &file, const toml::source_region &r) {
  if (r.path && r.path->rfind("--set ", 0) == 0) return *r.path;
  if (r.begin.line == 0) return file + " (a table only a --set names)"; // made by Deck's overrides
  return fmt::format("{}:{}:{}", file, r.begin.line, r.begin.column);
}

std::string type_name(const toml::node &n) {
  std::ostringstream os;
  os << n.type();
  return os.str();
}

std::string dotted(const std::string &path, std::string_view key) {
  return path.empty() ? std::string(key) : fmt::format("{}.{}", path, key);
}

/// A TOML integer or float as a Real; nothing for other types.
std::optional<Real> number(const toml::node &n) {
  if (n.is_floating_point()) return n.as_floating_point()->get();
  if (n.is_integer()) return static_cast<Real>(n.as_integer()->get());
  return std::nullopt;
}

} // namespace

DeckTable::DeckTable(const toml::table &table, std::string path, std::shared_ptr<const std::string> file)
    : table_(&table), path_(std::move(path)), file_(std::move(file)) {}

std::string DeckTable::where(std::string_view key) const {
  const toml::node *n = table_->get(key);
  return fmt::format("{}: {}", location(*file_, n ? n->source() : table_->source()), dotted(path_, key));
}

std::string DeckTable::here() const { return fmt::format("{}: {}", location(*file_, table_->source()), path_); }

const toml::node *DeckTable::get(std::string_view key) {
  known_.emplace(key);
  const toml::node *n = table_->get(key);
  if (n) read_.emplace(key);
  return n;
}

bool DeckTable::has(std::string_view key) const {
  known_.emplace(key);
  return table_->get(key) != nullptr;
}

Real DeckTable::real(std::string_view key, const Range &range) {
  const toml::node *n = get(key);
  POLYDEM_VERIFY(n, fmt::format("{}: missing key, expected {}", where(key), range.describe()));
  const std::optional<Real> v = number(*n);
  POLYDEM_VERIFY(v, fmt::format("{}: expected {}, got a {}", where(key), range.describe(), type_name(*n)));
  POLYDEM_VERIFY(range.contains(*v), fmt::format("{}: expected {}, got {:g}", where(key), range.describe(), *v));
  return *v;
}

Real DeckTable::real_or(std::string_view key, Real fallback, const Range &range) {
  return has(key) ? real(key, range) : fallback;
}

std::optional<Real> DeckTable::real_opt(std::string_view key, const Range &range) {
  if (!has(key)) return std::nullopt;
  return real(key, range);
}

std::int64_t DeckTable::integer(std::string_view key, std::int64_t lo, std::int64_t hi) {
  const toml::node *n = get(key);
  const std::string expected = fmt::format("an integer in [{}, {}]", lo, hi);
  POLYDEM_VERIFY(n, fmt::format("{}: missing key, expected {}", where(key), expected));
  POLYDEM_VERIFY(n->is_integer(), fmt::format("{}: expected {}, got a {}", where(key), expected, type_name(*n)));
  const std::int64_t v = n->as_integer()->get();
  POLYDEM_VERIFY(v >= lo && v <= hi, fmt::format("{}: expected {}, got {}", where(key), expected, v));
  return v;
}

std::int64_t DeckTable::integer_or(std::string_view key, std::int64_t fallback, std::int64_t lo, std::int64_t hi) {
  return has(key) ? integer(key, lo, hi) : fallback;
}

std::optional<std::int64_t> DeckTable::integer_opt(std::string_view key, std::int64_t lo, std::int64_t hi) {
  if (!has(key)) return std::nullopt;
  return integer(key, lo, hi);
}

std::string DeckTable::string(std::string_view key, const std::vector<std::string> &allowed) {
  const toml::node *n = get(key);
  const std::string expected =
      allowed.empty() ? std::string("a string") : fmt::format("one of \"{}\"", fmt::join(allowed, "\", \""));
  POLYDEM_VERIFY(n, fmt::format("{}: missing key, expected {}", where(key), expected));
  POLYDEM_VERIFY(n->is_string(), fmt::format("{}: expected {}, got a {}", where(key), expected, type_name(*n)));
  std::string v = n->as_string()->get();
  POLYDEM_VERIFY(allowed.empty() || std::find(allowed.begin(), allowed.end(), v) != allowed.end(),
                 fmt::format("{}: expected {}, got \"{}\"", where(key), expected, v));
  return v;
}

std::string DeckTable::string_or(std::string_view key, std::string fallback, const std::vector<std::string> &allowed) {
  return has(key) ? string(key, allowed) : fallback;
}

bool DeckTable::boolean_or(std::string_view key, bool fallback) {
  const toml::node *n = get(key);
  if (!n) return fallback;
  POLYDEM_VERIFY(n->is_boolean(), fmt::format("{}: expected true or false, got a {}", where(key), type_name(*n)));
  return n->as_boolean()->get();
}

Vec3 DeckTable::vec3(std::string_view key) {
  const std::vector<Real> c = reals(key, 3);
  return {c[0], c[1], c[2]};
}

Vec3 DeckTable::vec3_or(std::string_view key, Vec3 fallback) { return has(key) ? vec3(key) : fallback; }

std::vector<Real> DeckTable::reals(std::string_view key, std::size_t n) { return reals_impl(key, n, n); }

std::vector<Real> DeckTable::real_array(std::string_view key, std::size_t min_count) {
  return reals_impl(key, min_count, SIZE_MAX);
}

std::vector<Real> DeckTable::reals_impl(std::string_view key, std::size_t lo, std::size_t hi) {
  const toml::node *node = get(key);
  const std::string expected =
      lo == hi ? fmt::format("an array of {} numbers", lo) : fmt::format("an array of at least {} numbers", lo);
  POLYDEM_VERIFY(node, fmt::format("{}: missing key, expected {}", where(key), expected));
  const toml::array *a = node->as_array();
  POLYDEM_VERIFY(a && a->size() >= lo && a->size() <= hi, fmt::format("{}: expected {}", where(key), expected));
  std::vector<Real> c;
  for (const toml::node &e : *a) {
    const std::optional<Real> v = number(e);
    POLYDEM_VERIFY(v, fmt::format("{}: expected {}", where(key), expected));
    POLYDEM_VERIFY(std::isfinite(*v), fmt::format("{}: expected finite numbers", where(key)));
    c.push_back(*v);
  }
  return c;
}

std::vector<std::string> DeckTable::strings(std::string_view key, std::size_t n) {
  const toml::node *node = get(key);
  const std::string expected = fmt::format("an array of {} strings", n);
  POLYDEM_VERIFY(node, fmt::format("{}: missing key, expected {}", where(key), expected));
  const toml::array *a = node->as_array();
  POLYDEM_VERIFY(a && a->size() == n, fmt::format("{}: expected {}", where(key), expected));
  std::vector<std::string> s;
  for (const toml::node &e : *a) {
    POLYDEM_VERIFY(e.is_string(), fmt::format("{}: expected {}", where(key), expected));
    s.push_back(e.as_string()->get());
  }
  return s;
}

std::vector<Vec3> DeckTable::vec3_array(std::string_view key, std::size_t min_count) {
  const toml::node *node = get(key);
  const std::string expected = fmt::format("an array of at least {} [x, y, z] arrays of numbers", min_count);
  POLYDEM_VERIFY(node, fmt::format("{}: missing key, expected {}", where(key), expected));
  const toml::array *a = node->as_array();
  POLYDEM_VERIFY(a && a->size() >= min_count, fmt::format("{}: expected {}", where(key), expected));
  std::vector<Vec3> points;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::array *p = a->get(i)->as_array();
    const std::string bad = fmt::format("{}: entry {}: expected an array of 3 finite numbers", where(key), i);
    POLYDEM_VERIFY(p && p->size() == 3, bad);
    Real c[3];
    for (std::size_t k = 0; k < 3; ++k) {
      const std::optional<Real> v = number(*p->get(k));
      POLYDEM_VERIFY(v && std::isfinite(*v), bad);
      c[k] = *v;
    }
    points.push_back({c[0], c[1], c[2]});
  }
  return points;
}

std::vector<std::int64_t> DeckTable::integers_or_empty(std::string_view key, std::int64_t lo, std::int64_t hi) {
  const toml::node *node = get(key);
  if (!node) return {};
  const std::string expected = fmt::format("an array of integers in [{}, {}]", lo, hi);
  const toml::array *a = node->as_array();
  POLYDEM_VERIFY(a, fmt::format("{}: expected {}, got a {}", where(key), expected, type_name(*node)));
  std::vector<std::int64_t> v;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::node &e = *a->get(i);
    POLYDEM_VERIFY(e.is_integer(), fmt::format("{}: entry {}: expected {}", where(key), i, expected));
    const std::int64_t x = e.as_integer()->get();
    POLYDEM_VERIFY(x >= lo && x <= hi, fmt::format("{}: entry {}: expected {}, got {}", where(key), i, expected, x));
    v.push_back(x);
  }
  return v;
}

std::array<bool, 3> DeckTable::booleans3_or(std::string_view key, std::array<bool, 3> fallback) {
  const toml::node *node = get(key);
  if (!node) return fallback;
  const toml::array *a = node->as_array();
  const std::string bad = fmt::format("{}: expected an array of 3 booleans (true or false)", where(key));
  POLYDEM_VERIFY(a && a->size() == 3, bad);
  std::array<bool, 3> b{};
  for (std::size_t i = 0; i < 3; ++i) {
    POLYDEM_VERIFY(a->get(i)->is_boolean(), bad);
    b[i] = a->get(i)->as_boolean()->get();
  }
  return b;
}

DeckTable DeckTable::table(std::string_view key) {
  const toml::node *n = get(key);
  POLYDEM_VERIFY(n, fmt::format("{}: missing table [{}]", where(key), dotted(path_, key)));
  POLYDEM_VERIFY(n->is_table(),
                 fmt::format("{}: expected a table [{}], got a {}", where(key), dotted(path_, key), type_name(*n)));
  return DeckTable(*n->as_table(), dotted(path_, key), file_);
}

std::vector<DeckTable> DeckTable::table_array(std::string_view key) {
  const toml::node *n = get(key);
  if (!n) return {};
  const toml::array *a = n->as_array();
  POLYDEM_VERIFY(
      a && (a->empty() || a->is_array_of_tables()),
      fmt::format("{}: expected an array of tables [[{}]], got a {}", where(key), dotted(path_, key), type_name(*n)));
  std::vector<DeckTable> tables;
  for (std::size_t i = 0; i < a->size(); ++i)
    tables.emplace_back(*a->get(i)->as_table(), fmt::format("{}[{}]", dotted(path_, key), i), file_);
  return tables;
}

std::vector<std::string> DeckTable::table_keys() {
  std::vector<std::pair<toml::source_position, std::string>> keys; // toml++ sorts keys by name
  for (const auto &[k, v] : *table_)
    if (v.is_table()) keys.emplace_back(k.source().begin, k.str());
  std::stable_sort(keys.begin(), keys.end(), [](const auto &a, const auto &b) {
    return a.first.line != b.first.line ? a.first.line < b.first.line : a.first.column < b.first.column;
  });
  std::vector<std::string> names;
  for (auto &k : keys) names.push_back(std::move(k.second));
  return names;
}

namespace {

[[noreturn]] void unknown_key(const std::string &file, const std::string &path, const toml::key &k,
                              const std::vector<std::string> &valid) {
  throw Error(fmt::format("{}: {}: unknown key; valid keys here: {}", location(file, k.source()), dotted(path, k.str()),
                          valid.empty() ? "(none)" : fmt::format("{}", fmt::join(valid, ", "))));
}

} // namespace

void DeckTable::finish() const {
  const std::vector<std::string> valid(known_.begin(), known_.end());
  for (const auto &[k, v] : *table_)
    if (!read_.count(k.str())) unknown_key(*file_, path_, k, valid);
}

void DeckTable::allow_only(const std::vector<std::string> &valid) const {
  for (const auto &[k, v] : *table_)
    if (std::find(valid.begin(), valid.end(), k.str()) == valid.end()) unknown_key(*file_, path_, k, valid);
}

Deck::Deck(const std::string &file, const std::vector<std::string> &overrides)
    : file_(std::make_shared<const std::string>(file)) {
  try {
    tree_ = std::make_unique<toml::table>(toml::parse_file(file));
  } catch (const toml::parse_error &e) {
    throw Error(fmt::format("{}: {}", location(file, e.source()), e.description()));
  }
  for (const std::string &o : overrides) {
    const auto eq = o.find('=');
    POLYDEM_VERIFY(eq != std::string::npos && eq > 0, fmt::format("--set {}: expected key=value", o));
    const std::string key = o.substr(0, eq);
    toml::table parsed;
    try {
      parsed = toml::parse("v = " + o.substr(eq + 1), "--set " + o);
    } catch (const toml::parse_error &e) {
      throw Error(fmt::format("--set {}: the value is not valid TOML ({})", o, e.description()));
    }
    // A key or table the deck leaves out (to its default) is added; it carries the --set as its
    // source, so a misspelt one is reported by the table's unknown-key check naming the --set.
    const toml::source_region from = parsed.get("v")->source();
    toml::table *parent = tree_.get();
    std::string_view rest = key;
    for (auto dot = rest.find('.'); dot != std::string_view::npos; dot = rest.find('.')) {
      const std::string_view name = rest.substr(0, dot);
      if (!parent->contains(name)) parent->insert(toml::key(name, from), toml::table{});
      toml::node *child = parent->get(name);
      POLYDEM_VERIFY(child->is_table(), fmt::format("--set {}: '{}' in {} is not a table", o, name, file));
      parent = child->as_table();
      rest.remove_prefix(dot + 1);
    }
    POLYDEM_VERIFY(!rest.empty(), fmt::format("--set {}: expected a key after the last dot", o));
    POLYDEM_VERIFY(!parent->contains(rest) || !parent->get(rest)->is_table(),
                   fmt::format("--set {}: '{}' is a table in {}; set one of its keys", o, key, file));
    parent->erase(rest);
    parent->insert(toml::key(rest, from), std::move(*parsed.get("v")));
  }
}

Deck::Deck(const DeckText &t) : file_(std::make_shared<const std::string>(t.name)) {
  try {
    tree_ = std::make_unique<toml::table>(toml::parse(t.text, t.name));
  } catch (const toml::parse_error &e) {
    throw Error(fmt::format("{}: {}", location(t.name, e.source()), e.description()));
  }
}

Deck::~Deck() = default;

DeckTable Deck::root() { return DeckTable(*tree_, "", file_); }

std::string Deck::resolved() const { return detail::to_toml(*tree_); }

} // namespace polydem::io
