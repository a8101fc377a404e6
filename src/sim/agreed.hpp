#pragma once
// agreed(): work that one rank (or every rank) does on its own, with its failure turned into the
// same CollectiveError on every rank, so no rank is left waiting in a later collective (private to
// sim).

#include <exception>
#include <string>

#include "polydem/core/error.hpp"
#include "polydem/parallel/comm.hpp"

namespace polydem::sim::detail {

/// Runs f on rank 0 (on every rank with all = true); throws the first failing rank's message as a
/// CollectiveError on every rank.
template <class F> void agreed(const parallel::Comm &c, F f, bool all = false) {
  std::string msg;
  if (all || c.root()) try {
      f();
    } catch (const std::exception &e) {
      msg = e.what();
      if (msg.empty()) msg = "unknown error";
    }
  if (!c.any(!msg.empty())) return;
  c.broadcast(msg, c.first(!msg.empty()));
  throw CollectiveError(msg);
}

} // namespace polydem::sim::detail
