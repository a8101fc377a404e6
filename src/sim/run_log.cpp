#include "run_log.hpp"

#include <cmath>

#include <fmt/format.h>

#include "polydem/core/error.hpp"

namespace polydem::sim {

RunLog::RunLog(std::ostream &console, const std::string &path, bool active, bool append)
    : console_(console), active_(active) {
  if (!active_) return;
  file_.open(path, append ? std::ios::app : std::ios::trunc);
  POLYDEM_VERIFY(file_.good(), fmt::format("cannot write the log file {}", path));
}

void RunLog::line(const std::string &s) {
  if (!active_) return;
  console_ << s << '\n';
  console_.flush();
  file_ << s << '\n';
  file_.flush();
}

void RunLog::console_only(const std::string &s) {
  if (!active_) return;
  console_ << s << '\n';
  console_.flush();
}

std::string clock_time(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long s = std::lround(seconds);
  return s >= 3600 ? fmt::format("{}:{:02}:{:02}", s / 3600, (s / 60) % 60, s % 60)
                   : fmt::format("{}:{:02}", s / 60, s % 60);
}

} // namespace polydem::sim
