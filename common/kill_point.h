// Kill points: a test hook that lets the crash tests aim kill -9 at the write window. Code that
// writes durable state (WriteFileAtomic, progress.csv appends, the trainer's save) calls
// KillPoint("name") at each step; normally it does nothing. With the environment variable
//   SA_KILL_AT=N          the process raises SIGKILL at the N-th kill point it passes (1-based),
//   SA_KILL_AT=name@N     at the N-th pass of the named point (name@1 may be written as name),
// after printing "kill point N: name" to stderr (so a test knows where it died). A process
// without SA_KILL_AT pays one relaxed atomic load per call.
#pragma once

namespace sa {

/// True when SA_KILL_AT is set (a kill test runs this process).
bool KillPointsArmed();

/// Raises SIGKILL if SA_KILL_AT names this pass of this point; otherwise returns.
void KillPoint(const char* name);

}  // namespace sa
