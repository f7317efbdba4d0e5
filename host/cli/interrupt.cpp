#include "cli/interrupt.h"

#include <csignal>
#include <ctime>
#include <unistd.h>

namespace luz::cli {

namespace {

std::atomic<bool> interrupted{false};
volatile std::sig_atomic_t first_seconds = 0;

std::sig_atomic_t monotonic_seconds() {
    timespec ts{};
    clock_gettime(CLOCK_MONOTONIC, &ts);  // async-signal-safe (POSIX)
    return static_cast<std::sig_atomic_t>(ts.tv_sec);
}

// The first SIGINT sets the flag. A later one ends the process at once, but only from the next
// second on: one Ctrl-C can arrive twice (GNU timeout signals the child and then its process
// group), and that must not turn a clean stop into a kill.
extern "C" void on_sigint(int) {
    if (!interrupted.load()) {
        first_seconds = monotonic_seconds();
        interrupted.store(true);
        return;
    }
    if (monotonic_seconds() - first_seconds >= 1) _exit(130);
}

}  // namespace

const std::atomic<bool>& install_interrupt_handler() {
    struct sigaction sa {};
    sa.sa_handler = on_sigint;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESTART;
    sigaction(SIGINT, &sa, nullptr);
    return interrupted;
}

}  // namespace luz::cli
