#pragma once
// Sweep workers (`sweep --jobs N` runs each bed and case as a child process)
// die with their parent: a killed parent must not leave workers running,
// whose cases a rerun would then start a second time (docs/reliability.md).
namespace impactdem {

// The environment for a worker: this process's, plus
// IMPACTDEM_SWEEP_PARENT=<this pid>. Valid until the next call.
char** sweep_worker_environment();

// Called first by `sweep --case/--bed`: in a worker (IMPACTDEM_SWEEP_PARENT
// set), asks the kernel for SIGKILL when the parent dies
// (prctl(PR_SET_PDEATHSIG)), and exits at once if the parent is already gone
// (it died before the request). Outside a sweep: nothing.
void tie_to_sweep_parent();

}  // namespace impactdem
