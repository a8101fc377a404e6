#pragma once
// Internal to src/io: a checkpoint's datasets as columns of rows (what the writer writes and the
// reader reads back), and the checksum over them (checkpoint_file.hpp): a sum mod 2⁶⁴ of a hash
// per (object, row, values), so it does not depend on which rank wrote which rows.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "h5_handle.hpp"
#include "polydem/io/checkpoint_file.hpp"

namespace polydem::io::ckpt {

inline constexpr const char *format_tag = "polydem-checkpoint-2";

/// One dataset of width `cols`: integers (int32 or int64 on disk) or float64, row-major.
struct Column {
  std::string name;
  h5::Kind kind;
  hsize_t cols;
  const char *units;
  std::vector<std::int64_t> ints;
  std::vector<double> reals;
  hsize_t rows() const { return (kind == h5::Kind::Float64 ? reals.size() : ints.size()) / cols; }
};

/// The /bodies and /contacts columns of these bodies and contacts (in their order).
std::vector<Column> body_columns(const std::vector<CheckpointBody> &bodies);
std::vector<Column> contact_columns(const std::vector<interactions::ContactHistory::Entry> &contacts);
/// And back (the columns as read, complete).
std::vector<CheckpointBody> bodies_of(const std::vector<Column> &c);
std::vector<interactions::ContactHistory::Entry> contacts_of(const std::vector<Column> &c);

class Hash {
public:
  /// Row `row` of `object` (its global index in the file).
  void add(std::string_view object, std::uint64_t row, const std::int64_t *v, std::size_t n);
  void add(std::string_view object, std::uint64_t row, const double *v, std::size_t n);
  void add(std::string_view object, std::string_view text);
  /// Every row of a column, row k taken as global row rows[k] (empty: k itself).
  void add(const Column &c, const std::vector<hsize_t> &rows = {});
  /// The metadata rank 0 writes: attributes, walls, templates, scalars.
  void add_metadata(const Checkpoint &c);
  std::uint64_t value() const { return sum_; }

private:
  void add_bytes(std::string_view object, std::uint64_t row, const void *data, std::size_t bytes);
  std::uint64_t sum_ = 0;
};

std::string hex(std::uint64_t v);

} // namespace polydem::io::ckpt
