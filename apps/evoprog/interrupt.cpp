// SIGINT/SIGTERM during a long command (evolve, adapt, bench): the first
// signal sets a flag that the work polls, so that it stops between planner runs
// and keeps what it has done (issue 13); a second signal ends at once.
#include <unistd.h>

#include <csignal>

#include "commands.hpp"

namespace evoprog::cli {

std::atomic<bool> g_cancel{false};
volatile std::sig_atomic_t g_signal = 0;

namespace {

extern "C" void on_interrupt(int sig) {
  // Only async-signal-safe calls here.
  if (g_cancel.load()) _exit(128 + sig);
  g_signal = sig;
  g_cancel.store(true);
}

}  // namespace

struct InterruptGuard::Saved {
  struct sigaction old_int {
  }, old_term{};
};

InterruptGuard::InterruptGuard() : saved_(std::make_unique<Saved>()) {
  g_cancel.store(false);
  g_signal = 0;
  struct sigaction sa {};
  sa.sa_handler = on_interrupt;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, &saved_->old_int);
  sigaction(SIGTERM, &sa, &saved_->old_term);
}

InterruptGuard::~InterruptGuard() {
  sigaction(SIGINT, &saved_->old_int, nullptr);
  sigaction(SIGTERM, &saved_->old_term, nullptr);
}

int InterruptGuard::signal() const { return g_signal; }

const char* InterruptGuard::signal_name() const { return g_signal == SIGTERM ? "SIGTERM" : "SIGINT"; }

}  // namespace evoprog::cli
