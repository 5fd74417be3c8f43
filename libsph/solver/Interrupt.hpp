#pragma once
// Description
//     Ctrl-C (SIGINT) and kill (SIGTERM) during a run: the handler only records the signal;
//     the step loop sees it between steps, writes the current state and exits.

namespace sph {

//- Install the handlers (once)
void catchInterrupts();
//- The signal received since catchInterrupts, or 0
int interruptSignal();

}  // namespace sph
