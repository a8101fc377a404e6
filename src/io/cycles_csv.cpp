#include "polydem/io/cycles_csv.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>

#include <fmt/format.h>

#include "polydem/core/error.hpp"

namespace polydem::io {

namespace {

constexpr const char *header = "cycle,t_start_s,t_end_s,stiffness_kN_per_mm,permanent_mm,peak_mm,trough_mm\n";

/// The header and the first `rows` lines of an existing cycles.csv (throws naming it when short).
std::string kept_lines(const std::string &path, std::int64_t rows) {
  std::ifstream in(path);
  if (!in) throw Error(fmt::format("cycles: cannot continue '{}': {}", path, std::strerror(errno)));
  std::string text, line;
  std::int64_t n = 0;
  while (n <= rows && std::getline(in, line)) text += line + "\n", ++n;
  if (n != rows + 1 || text.rfind(header, 0) != 0)
    throw Error(fmt::format("cycles: cannot continue '{}': it holds {} of the {} cycle rows expected", path,
                            std::max<std::int64_t>(n - 1, 0), rows));
  return text;
}

} // namespace

CyclesCsv::CyclesCsv(const std::string &path, std::optional<std::int64_t> keep) : path_(path) {
  const std::string start = keep ? kept_lines(path, *keep) : std::string(header);
  file_.reset(std::fopen(path.c_str(), "w"));
  if (!file_) throw Error(fmt::format("cycles: cannot create '{}': {}", path_, std::strerror(errno)));
  write(start);
}

void CyclesCsv::append(const CycleRow &c) {
  POLYDEM_VERIFY(file_, "cycles: append() on a moved-from CyclesCsv");
  write(fmt::format("{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}\n", c.cycle, c.t_start, c.t_end, c.stiffness,
                    c.permanent, c.peak, c.trough));
}

void CyclesCsv::write(const std::string &text) {
  errno = 0;
  const bool ok = std::fwrite(text.data(), 1, text.size(), file_.get()) == text.size() && std::fflush(file_.get()) == 0;
  if (!ok) {
    const int err = errno;
    std::clearerr(file_.get());
    throw Error(fmt::format("cycles: cannot write '{}': {}", path_, err ? std::strerror(err) : "write failed"));
  }
}

} // namespace polydem::io
