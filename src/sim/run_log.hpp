#pragma once
// The run's console: every line goes to the terminal and to DIR/log.txt (flushed per line, so a
// killed run keeps its log).

#include <fstream>
#include <ostream>
#include <string>

namespace polydem::sim {

class RunLog {
public:
  /// An inactive log (the ranks other than 0 of a parallel run) writes nothing.
  /// With `append` (a restarted run) the lines go after the log's earlier ones.
  RunLog(std::ostream &console, const std::string &path, bool active = true, bool append = false);
  void line(const std::string &s);
  void console_only(const std::string &s);

private:
  std::ostream &console_;
  std::ofstream file_;
  bool active_;
};

/// "1:02:03" / "2:03" for a duration in seconds.
std::string clock_time(double seconds);

} // namespace polydem::sim
