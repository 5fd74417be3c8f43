#include "solver/Interrupt.hpp"

#include <csignal>

namespace sph {

namespace {
volatile std::sig_atomic_t received = 0;
extern "C" void onSignal(int signal) { received = signal; }
}  // namespace

void catchInterrupts() {
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
}

int interruptSignal() { return received; }

}  // namespace sph
