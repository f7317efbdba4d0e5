#include "cli/leave_on_interrupt.h"

#include <unistd.h>

#include <cstdio>
#include <iostream>

namespace luz::cli {

void LeaveOnInterrupt::say(const std::string& line) const {
    if (!quiet_) std::cerr << line << '\n';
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
