#pragma once
// Agreement: the steps of a collective write, agreed on after each (private to the io module,
// used by final_writer.cpp and packing_file.cpp). Once any rank has failed, every rank skips the
// remaining steps; raise() then throws the first failing rank's message on all ranks — so a
// failure on one rank never leaves the others waiting in a collective.

#include <exception>
#include <string>

#include "polydem/core/error.hpp"
#include "polydem/parallel/comm.hpp"

namespace polydem::io {

class Agreement {
public:
  explicit Agreement(const parallel::Comm &comm) : comm_(comm) {}
  /// Runs f unless a rank has failed, then agrees (one MPI_Allreduce).
  template <class F> void step(F &&f) {
    if (failed_) return;
    try {
      f();
    } catch (const std::exception &e) {
      message_ = e.what();
      if (message_.empty()) message_ = "unknown error";
    }
    failed_ = comm_.any(!message_.empty());
  }
  bool failed() const { return failed_; }
  /// Throws Error(prefix + the first failing rank's message) on every rank.
  [[noreturn]] void raise(const std::string &prefix = {}) const {
    std::string msg = message_;
    comm_.broadcast(msg, comm_.first(!message_.empty()));
    throw Error(prefix + msg);
  }

private:
  const parallel::Comm &comm_;
  std::string message_;
  bool failed_ = false;
};

} // namespace polydem::io
