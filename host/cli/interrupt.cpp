#include "cli/interrupt.h"

#include <csignal>

namespace luz::cli {

namespace {

std::atomic<bool> interrupted{false};

extern "C" void on_sigint(int) {
    interrupted.store(true);
    std::signal(SIGINT, SIG_DFL);  // a second Ctrl-C stops at once
}

}  // namespace

const std::atomic<bool>& install_interrupt_handler() {
    std::signal(SIGINT, on_sigint);
    return interrupted;
}

}  // namespace luz::cli
