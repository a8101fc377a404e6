#pragma once
// CyclesCsv: DIR/cycles.csv, one line per load cycle of a cyclic sleeper test (layout:
// docs/output.md). Header
//   cycle,t_start_s,t_end_s,stiffness_kN_per_mm,permanent_mm,peak_mm,trough_mm
// then one line per append(): the cycle number, then the reals with 17 significant digits
// ({:.17g}, so they read back exactly; NaN is written "nan"). Every line is flushed as written,
// so a killed run keeps every cycle appended.

#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "polydem/io/cycle_row.hpp"

namespace polydem::io {

class CyclesCsv {
public:
  /// Creates (truncates) `path` and writes the header. Throws polydem::Error naming the path
  /// when it cannot be created or written.
  /// With `keep`, continues the existing file instead: its header and first `keep` rows stay
  /// (the rest is cut off) and the next appends follow them; throws naming it when it holds fewer.
  explicit CyclesCsv(const std::string &path, std::optional<std::int64_t> keep = std::nullopt);
  /// Writes one line and flushes it. Throws polydem::Error naming the path on a failed write.
  void append(const CycleRow &c);
  const std::string &path() const { return path_; }

private:
  struct Closer {
    void operator()(std::FILE *f) const { std::fclose(f); }
  };
  void write(const std::string &text);
  std::string path_;
  std::unique_ptr<std::FILE, Closer> file_;
};

} // namespace polydem::io
