#include "cli/interrupt.h"

#include "image/replacing_file.h"

#include <csignal>
#include <ctime>

namespace luz::cli {

namespace {

std::atomic<bool> interrupted{false};
std::atomic<long long> first_ns{0};  // when the first SIGINT came (CLOCK_MONOTONIC)
static_assert(std::atomic<long long>::is_always_lock_free, "used in a signal handler");
static_assert(std::atomic<bool>::is_always_lock_free, "used in a signal handler");

long long monotonic_ns() {
    timespec ts{};
    clock_gettime(CLOCK_MONOTONIC, &ts);  // async-signal-safe (POSIX)
    return static_cast<long long>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

// The first SIGINT sets the flag. A later one, a second or more after it, ends the process the
// default way (death by SIGINT, so that a calling shell loop stops too); one sooner is ignored:
// a single Ctrl-C can arrive twice (GNU timeout signals the child and then its process group),
// and that must not turn a clean stop into a kill.
extern "C" void on_sigint(int) {
    const long long now = monotonic_ns();
    long long none = 0;
    if (first_ns.compare_exchange_strong(none, now)) {
        interrupted.store(true);
        return;
    }
    if (now - first_ns.load() >= 1000000000LL) {
        remove_unfinished_file();  // an image being written: the old file stays, and no half new one
        std::signal(SIGINT, SIG_DFL);
        std::raise(SIGINT);
    }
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
