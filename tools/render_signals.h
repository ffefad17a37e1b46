#pragma once
// The signals that stop a render cleanly: SIGINT (Ctrl-C), SIGTERM (a scheduler's time limit,
// scancel, preemption: Slurm sends SIGKILL KillWait seconds later) and SIGUSR1 (sent ahead of
// a limit, e.g. by `sbatch --signal`). Each ends the render after the wavefront in flight; the
// image of the samples done is written and render exits with 128 + the signal's number, as a
// shell reports a process the signal killed.

namespace wf {

/// Installs the handlers (once, before any render).
void InstallStopSignals();
/// The first stop signal received, or 0.
int StopSignal();
/// "SIGINT", "SIGTERM", "SIGUSR1" (or "signal N").
const char* StopSignalName(int signal);

}  // namespace wf
