#pragma once
// Errors. POLYDEM_VERIFY is always on and throws polydem::Error with file:line; POLYDEM_ASSERT
// is for debug builds. Kernels (contact, laws, integration) never throw: they return status codes.

#include <stdexcept>
#include <string>

namespace polydem {

/// A user-facing error: the message names the file, key or value and what was expected.
class Error : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

[[noreturn]] void fail_verify(const char *file, int line, const std::string &msg);

} // namespace polydem

#define POLYDEM_VERIFY(cond, msg)                                                                                      \
  do {                                                                                                                 \
    if (!(cond)) ::polydem::fail_verify(__FILE__, __LINE__, (msg));                                                    \
  } while (0)

#ifndef NDEBUG
#define POLYDEM_ASSERT(cond) POLYDEM_VERIFY(cond, "assertion failed: " #cond)
#else
#define POLYDEM_ASSERT(cond) ((void)0)
#endif
