#include "polydem/io/deck.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "polydem/core/error.hpp"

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

std::string location(const std::string &file, const toml::source_region &r) {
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

} // namespace

DeckTable::DeckTable(const toml::table &table, std::string path, std::shared_ptr<const std::string> file)
    : table_(table), path_(std::move(path)), file_(std::move(file)) {}

std::string DeckTable::where(std::string_view key) const {
  const toml::node *n = table_.get(key);
  return fmt::format("{}: {}", location(*file_, n ? n->source() : table_.source()), dotted(path_, key));
}

bool DeckTable::has(std::string_view key) const { return table_.get(key) != nullptr; }

Real DeckTable::real(std::string_view key, const Range &range) {
  const toml::node *n = table_.get(key);
  POLYDEM_VERIFY(n, fmt::format("{}: missing key, expected {}", where(key), range.describe()));
  read_.emplace(key);
  std::optional<double> v;
  if (n->is_floating_point()) v = n->as_floating_point()->get();
  if (n->is_integer()) v = static_cast<double>(n->as_integer()->get());
  POLYDEM_VERIFY(v, fmt::format("{}: expected {}, got a {}", where(key), range.describe(), type_name(*n)));
  POLYDEM_VERIFY(range.contains(*v), fmt::format("{}: expected {}, got {:g}", where(key), range.describe(), *v));
  return *v;
}

Real DeckTable::real_or(std::string_view key, Real fallback, const Range &range) {
  return has(key) ? real(key, range) : fallback;
}

std::int64_t DeckTable::integer(std::string_view key, std::int64_t lo, std::int64_t hi) {
  const toml::node *n = table_.get(key);
  const std::string expected = fmt::format("an integer in [{}, {}]", lo, hi);
  POLYDEM_VERIFY(n, fmt::format("{}: missing key, expected {}", where(key), expected));
  read_.emplace(key);
  POLYDEM_VERIFY(n->is_integer(), fmt::format("{}: expected {}", where(key), expected));
  const std::int64_t v = n->as_integer()->get();
  POLYDEM_VERIFY(v >= lo && v <= hi, fmt::format("{}: expected {}, got {}", where(key), expected, v));
  return v;
}

std::string DeckTable::string(std::string_view key, const std::vector<std::string> &allowed) {
  const toml::node *n = table_.get(key);
  const std::string expected =
      allowed.empty() ? std::string("a string") : fmt::format("one of \"{}\"", fmt::join(allowed, "\", \""));
  POLYDEM_VERIFY(n, fmt::format("{}: missing key, expected {}", where(key), expected));
  read_.emplace(key);
  POLYDEM_VERIFY(n->is_string(), fmt::format("{}: expected {}", where(key), expected));
  std::string v = n->as_string()->get();
  POLYDEM_VERIFY(allowed.empty() || std::find(allowed.begin(), allowed.end(), v) != allowed.end(),
                 fmt::format("{}: expected {}, got \"{}\"", where(key), expected, v));
  return v;
}

bool DeckTable::boolean_or(std::string_view key, bool fallback) {
  const toml::node *n = table_.get(key);
  if (!n) return fallback;
  read_.emplace(key);
  POLYDEM_VERIFY(n->is_boolean(), fmt::format("{}: expected true or false", where(key)));
  return n->as_boolean()->get();
}

Vec3 DeckTable::vec3(std::string_view key) {
  const toml::node *n = table_.get(key);
  POLYDEM_VERIFY(n, fmt::format("{}: missing key, expected an array of 3 numbers", where(key)));
  read_.emplace(key);
  const toml::array *a = n->as_array();
  POLYDEM_VERIFY(a && a->size() == 3, fmt::format("{}: expected an array of 3 numbers", where(key)));
  Real c[3];
  for (int i = 0; i < 3; ++i) {
    const toml::node &e = *a->get(static_cast<size_t>(i));
    POLYDEM_VERIFY(e.is_number(), fmt::format("{}: expected an array of 3 numbers", where(key)));
    c[i] = e.is_integer() ? static_cast<Real>(e.as_integer()->get()) : e.as_floating_point()->get();
    POLYDEM_VERIFY(std::isfinite(c[i]), fmt::format("{}: expected finite numbers", where(key)));
  }
  return {c[0], c[1], c[2]};
}

DeckTable DeckTable::table(std::string_view key) {
  const toml::node *n = table_.get(key);
  POLYDEM_VERIFY(n && n->is_table(), fmt::format("{}: expected a table [{}]", where(key), dotted(path_, key)));
  read_.emplace(key);
  return DeckTable(*n->as_table(), dotted(path_, key), file_);
}

std::vector<std::string> DeckTable::table_keys() {
  std::vector<std::string> keys;
  for (const auto &[k, v] : table_)
    if (v.is_table()) keys.emplace_back(k.str());
  return keys;
}

void DeckTable::finish() const {
  std::vector<std::string> valid(read_.begin(), read_.end());
  for (const auto &[k, v] : table_)
    if (!read_.count(k.str()))
      throw Error(fmt::format("{}: {}: unknown key; valid keys here: {}", location(*file_, k.source()),
                              dotted(path_, k.str()),
                              valid.empty() ? "(none)" : fmt::format("{}", fmt::join(valid, ", "))));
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
    toml::table *parent = tree_.get();
    std::string_view rest = key;
    for (auto dot = rest.find('.'); dot != std::string_view::npos; dot = rest.find('.')) {
      toml::node *child = parent->get(rest.substr(0, dot));
      POLYDEM_VERIFY(child && child->is_table(),
                     fmt::format("--set {}: no table '{}' in {}", o, rest.substr(0, dot), file));
      parent = child->as_table();
      rest.remove_prefix(dot + 1);
    }
    POLYDEM_VERIFY(parent->contains(rest), fmt::format("--set {}: no key '{}' in {}", o, key, file));
    toml::table parsed;
    try {
      parsed = toml::parse("v = " + o.substr(eq + 1));
    } catch (const toml::parse_error &e) {
      throw Error(fmt::format("--set {}: the value is not valid TOML ({})", o, e.description()));
    }
    parent->insert_or_assign(rest, std::move(*parsed.get("v")));
  }
}

Deck::~Deck() = default;

DeckTable Deck::root() { return DeckTable(*tree_, "", file_); }

} // namespace polydem::io
