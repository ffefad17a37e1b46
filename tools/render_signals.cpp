#include "tools/render_signals.h"

#include <csignal>
#include <initializer_list>

namespace wf {
namespace {

// The handler only stores: the render polls between wavefronts and writes from its own thread.
volatile std::sig_atomic_t gStopSignal = 0;

void OnStopSignal(int signal) {
  if (gStopSignal == 0) gStopSignal = signal;  // the first one names the stop
}

}  // namespace

void InstallStopSignals() {
  struct sigaction action = {};
  action.sa_handler = OnStopSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // a write in progress carries on: the render checks between wavefronts
  for (const int s : {SIGINT, SIGTERM, SIGUSR1}) sigaction(s, &action, nullptr);
}

int StopSignal() { return gStopSignal; }

const char* StopSignalName(int signal) {
  switch (signal) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    case SIGUSR1: return "SIGUSR1";
    default: return "a signal";
  }
}

}  // namespace wf
