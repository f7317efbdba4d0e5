#include "cli/leave_on_interrupt.h"

#include "util/work_progress.h"

#include <unistd.h>

#include <cstdio>
#include <iostream>

namespace luz::cli {

void LeaveOnInterrupt::say(const std::string& line) const {
    if (!quiet_) std::cerr << line << '\n';
}

bool LeaveOnInterrupt::show_progress(std::chrono::steady_clock::time_point start) const {
    if (quiet_ || !isatty(STDERR_FILENO)) return false;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const WorkProgress::Snapshot p = WorkProgress::global().snapshot();
    if (elapsed < 1.0 || !p.what) return false;
    if (p.total == 0)  // a step without a count: its name and the time
        std::fprintf(stderr, "\r\033[K%s ...  %.1fs", p.what, elapsed);
    else
        std::fprintf(stderr, "\r\033[K%s: %3d%%  %zu/%zu  %.1fs", p.what, static_cast<int>(100.0 * p.done / p.total),
                     p.done, p.total, elapsed);
    std::fflush(stderr);
    return true;
}

void LeaveOnInterrupt::clear_progress() const {
    std::fputs("\r\033[K", stderr);
    std::fflush(stderr);
}

void LeaveOnInterrupt::say_nothing_rendered(const std::string& when) const {
    const std::string file = output_ == "/dev/null" ? "" : "; " + output_ + " was not written";
    say("interrupted " + when + ": nothing was rendered" + file);
}

void LeaveOnInterrupt::leave(const std::string& when) const {
    say_nothing_rendered(when);
    std::cout.flush();
    std::cerr.flush();
    std::fflush(nullptr);
    _exit(130);
}

}  // namespace luz::cli
