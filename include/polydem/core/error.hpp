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

/// An error every rank of a parallel run throws alike (a bad deck, a failure the ranks agreed
/// on): the run ends with one message from rank 0 instead of an abort.
class CollectiveError : public Error {
public:
  using Error::Error;
};

/// Runs f(); an Error it throws is rethrown as a CollectiveError — for work every rank does on
/// the same inputs (reading the deck, building the set-up), so all ranks fail alike.
template <class F> auto collectively(F &&f) -> decltype(f()) {
  try {
    return f();
  } catch (const CollectiveError &) {
    throw;
  } catch (const Error &e) {
    throw CollectiveError(e.what());
  }
}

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
