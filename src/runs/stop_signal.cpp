#include "runs/stop_signal.hpp"

#include <csignal>

namespace impactdem {

namespace {

volatile std::sig_atomic_t g_requested = 0;  // written by the handler only: async-signal-safe
int g_depth = 0;                             // StopSignals alive (the runs are single-threaded here)
struct sigaction g_old_term, g_old_int;

extern "C" void on_stop_signal(int sig) { g_requested = sig; }

}  // namespace

StopSignals::StopSignals() {
  if (g_depth++ > 0) return;
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;  // a write interrupted by the signal goes on
  sigaction(SIGTERM, &sa, &g_old_term);
  sigaction(SIGINT, &sa, &g_old_int);
}

StopSignals::~StopSignals() {
  if (--g_depth > 0) return;
  sigaction(SIGTERM, &g_old_term, nullptr);
  sigaction(SIGINT, &g_old_int, nullptr);
}

int stop_requested() { return g_requested; }

}  // namespace impactdem
