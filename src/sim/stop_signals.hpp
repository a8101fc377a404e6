#pragma once
// SIGTERM and SIGUSR1 — what batch schedulers send before they kill a job — ask a run to write a
// checkpoint and stop (exit code 3, docs/output.md "Checkpoints"). Private to sim.

namespace polydem::sim::detail {

/// Installs the handlers (idempotent); they only record the signal.
void install_stop_signals();
/// The last stop signal received (SIGTERM or SIGUSR1), or 0.
int stop_signal();

} // namespace polydem::sim::detail
