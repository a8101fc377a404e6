#pragma once
// Strict access to TOML decks (toml++). Every value is read through a DeckTable, which knows the
// file, the table's dotted path and which keys were read: a missing key, a wrong type or an
// out-of-range value is an error naming file:line:column, the key and what was expected, and
// finish() rejects any key that was never read, listing the valid ones (DESIGN.md §6).
// `--set a.b.c=value` overrides are applied to the parsed tree before reading.

#include <memory>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

#include "polydem/core/vec3.hpp"

namespace polydem::io {

/// A closed or half-open interval for numeric checks, with the unit for messages.
struct Range {
  Real lo = -1e308, hi = 1e308;
  bool lo_open = false, hi_open = false;
  std::string_view unit;
  bool contains(Real v) const;
  std::string describe() const;
};
Range positive(std::string_view unit = {});     ///< (0, ∞)
Range non_negative(std::string_view unit = {}); ///< [0, ∞)

class DeckTable {
public:
  DeckTable(const toml::table &table, std::string path, std::shared_ptr<const std::string> file);

  Real real(std::string_view key, const Range &range);
  Real real_or(std::string_view key, Real fallback, const Range &range);
  std::int64_t integer(std::string_view key, std::int64_t lo, std::int64_t hi);
  std::string string(std::string_view key, const std::vector<std::string> &allowed = {});
  bool boolean_or(std::string_view key, bool fallback);
  Vec3 vec3(std::string_view key);
  bool has(std::string_view key) const;
  DeckTable table(std::string_view key);
  /// Names of the sub-tables of this table (e.g. the materials), in file order.
  std::vector<std::string> table_keys();

  /// Throws for every key not read (the first one named with its location and the valid keys).
  void finish() const;
  std::string where(std::string_view key) const; ///< "file:line:col: path.key"

private:
  const toml::table &table_;
  std::string path_;
  std::shared_ptr<const std::string> file_;
  std::set<std::string, std::less<>> read_;
};

/// A parsed deck: owns the TOML tree, gives its root table.
class Deck {
public:
  /// Parses the file; a syntax error names file:line:column. Applies the overrides
  /// ("dotted.key=toml-value"), each of which must name an existing key.
  Deck(const std::string &file, const std::vector<std::string> &overrides = {});
  ~Deck();
  DeckTable root();

private:
  std::unique_ptr<toml::table> tree_;
  std::shared_ptr<const std::string> file_;
};

} // namespace polydem::io
