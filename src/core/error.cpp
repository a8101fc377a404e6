#include "polydem/core/error.hpp"

#include <fmt/format.h>

namespace polydem {

void fail_verify(const char *file, int line, const std::string &msg) {
  throw Error(fmt::format("{} ({}:{})", msg, file, line));
}

} // namespace polydem
