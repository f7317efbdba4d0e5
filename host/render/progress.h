// A progress bar on stderr for renders that take longer than about a second; silent when
// disabled (--quiet) or when stderr is not a terminal.
#pragma once

#include <chrono>
#include <cstddef>

namespace luz {

class Progress {
public:
    Progress(bool enabled, std::size_t total);
    ~Progress();
    void update(std::size_t done);
    void finish();

private:
    bool enabled_;
    bool shown_ = false;
    std::size_t total_;
    std::chrono::steady_clock::time_point start_;
};

}  // namespace luz
