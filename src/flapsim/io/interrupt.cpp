#include "flapsim/io/interrupt.hpp"

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstring>

namespace flapsim::io {

namespace {

std::atomic<int> g_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "the signal flag must be lock-free");

extern "C" void on_signal(int sig) {
  if (g_signal.exchange(sig) != 0) _exit(128 + sig);  // the second signal: at once
}

}  // namespace

void install_interrupt_handlers() {
  struct sigaction sa;
  std::memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;  // a write in progress completes
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

bool interrupt_requested() { return g_signal.load() != 0; }
int interrupt_signal() { return g_signal.load(); }
void clear_interrupt() { g_signal.store(0); }
void request_interrupt(int sig) { g_signal.store(sig); }

Interrupted::Interrupted(int signal, long step, double t_s)
    : std::runtime_error("interrupted by signal " + std::to_string(signal) + " after step " +
                         std::to_string(step)),
      signal_(signal),
      step_(step),
      t_(t_s) {}

void check_interrupt(long step, double t_s) {
  const int sig = g_signal.load();
  if (sig != 0) throw Interrupted(sig, step, t_s);
}

}  // namespace flapsim::io
