#pragma once
// Strict access to TOML decks (toml++). Every value is read through a DeckTable, which knows the
// file, the table's dotted path and which keys were read: a missing key, a wrong type or an
// out-of-range value is an error naming file:line:column, the key and what was expected, and
// finish() rejects any key that was never read, listing the valid ones (DESIGN.md §6).
// `--set a.b.c=value` overrides are applied to the parsed tree before reading.
// The `_or` readers return the fallback when the key is absent; every key asked about (read or
// not) is listed as valid in finish()'s message.

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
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
  std::optional<Real> real_opt(std::string_view key, const Range &range);
  std::int64_t integer(std::string_view key, std::int64_t lo, std::int64_t hi);
  std::int64_t integer_or(std::string_view key, std::int64_t fallback, std::int64_t lo, std::int64_t hi);
  std::optional<std::int64_t> integer_opt(std::string_view key, std::int64_t lo, std::int64_t hi);
  std::string string(std::string_view key, const std::vector<std::string> &allowed = {});
  std::string string_or(std::string_view key, std::string fallback, const std::vector<std::string> &allowed = {});
  bool boolean_or(std::string_view key, bool fallback);
  Vec3 vec3(std::string_view key);
  Vec3 vec3_or(std::string_view key, Vec3 fallback);
  /// An array of exactly n finite numbers.
  std::vector<Real> reals(std::string_view key, std::size_t n);
  /// An array of at least min_count numbers.
  std::vector<Real> real_array(std::string_view key, std::size_t min_count);
  /// An array of exactly n strings.
  std::vector<std::string> strings(std::string_view key, std::size_t n);
  /// An array of at least min_count [x, y, z] arrays.
  std::vector<Vec3> vec3_array(std::string_view key, std::size_t min_count);
  /// An array of integers, each in [lo, hi]; empty when the key is absent.
  std::vector<std::int64_t> integers_or_empty(std::string_view key, std::int64_t lo, std::int64_t hi);
  /// An array of 3 booleans.
  std::array<bool, 3> booleans3_or(std::string_view key, std::array<bool, 3> fallback);
  bool has(std::string_view key) const;
  DeckTable table(std::string_view key);
  /// The elements of an array of tables ([[key]]), with paths "key[0]", "key[1]", ...; empty when
  /// the key is absent.
  std::vector<DeckTable> table_array(std::string_view key);
  /// Names of the sub-tables of this table (e.g. the materials), in file order.
  std::vector<std::string> table_keys();

  /// Throws for every key not read (the first one named with its location and the valid keys).
  void finish() const;
  /// Throws for a key not in `valid` (before reading: e.g. a misspelt top-level table is named
  /// before a missing required one).
  void allow_only(const std::vector<std::string> &valid) const;
  std::string where(std::string_view key) const; ///< "file:line:col: path.key"
  std::string here() const;                      ///< "file:line:col: path" of this table
  const std::string &path() const { return path_; }

private:
  const toml::node *get(std::string_view key); ///< marks the key known, and read if present
  std::vector<Real> reals_impl(std::string_view key, std::size_t lo, std::size_t hi);

  const toml::table *table_;
  std::string path_;
  std::shared_ptr<const std::string> file_;
  std::set<std::string, std::less<>> read_;
  mutable std::set<std::string, std::less<>> known_; ///< keys asked about (the valid ones)
};

/// Deck text that is not in a file (a checkpoint's resolved deck): `name` stands for the file.
struct DeckText {
  std::string name, text;
};

/// A parsed deck: owns the TOML tree, gives its root table.
class Deck {
public:
  explicit Deck(const DeckText &t);
  /// Parses the file; a syntax error names file:line:column. Applies the overrides
  /// ("dotted.key=toml-value"), each of which must name an existing key.
  Deck(const std::string &file, const std::vector<std::string> &overrides = {});
  ~Deck();
  DeckTable root();
  /// The tree after the overrides, as TOML text (toml++'s formatter; floats round-trip exactly).
  std::string resolved() const;

private:
  std::unique_ptr<toml::table> tree_;
  std::shared_ptr<const std::string> file_;
};

} // namespace polydem::io
