#include "stop_signals.hpp"

#include <csignal>

namespace polydem::sim::detail {

namespace {

volatile std::sig_atomic_t received = 0;

extern "C" void record(int sig) { received = sig; }

} // namespace

void install_stop_signals() {
  struct sigaction a = {};
  a.sa_handler = record;
  sigemptyset(&a.sa_mask);
  a.sa_flags = SA_RESTART;
  sigaction(SIGTERM, &a, nullptr);
  sigaction(SIGUSR1, &a, nullptr);
}

int stop_signal() { return received; }

} // namespace polydem::sim::detail
