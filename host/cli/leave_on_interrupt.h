// Ctrl-C before the first tile: loading a scene and building the kernels cannot stop half-way
// (PoCL compiles a program in one call that may take seconds), so they run on a worker thread
// while the main thread watches the SIGINT flag and leaves at once (exit 130) when it is set.
// Nothing has been rendered then, so nothing is written: an existing output file stays whole.
#pragma once

#include <atomic>
#include <chrono>
#include <future>
#include <string>

namespace luz::cli {

class LeaveOnInterrupt {
public:
    // `output` is the image the command would write ("/dev/null": none).
    LeaveOnInterrupt(const std::atomic<bool>& interrupted, std::string output, bool quiet, bool verbose)
        : interrupted_(interrupted), output_(std::move(output)), quiet_(quiet), verbose_(verbose) {}

    // step() on a worker thread: its result, or its exception rethrown here. When the flag is
    // set before or while it runs, the process leaves (see leave) without waiting for it.
    // `doing` names the step in messages ("building the kernels"); --verbose prints it first.
    template <class Step>
    auto run(const char* doing, Step&& step) const -> decltype(step()) {
        if (verbose_) say(std::string(doing) + " ...");
        const std::string when = std::string("while ") + doing;
        if (interrupted_.load()) leave(when);
        auto done = std::async(std::launch::async, std::forward<Step>(step));
        const auto start = std::chrono::steady_clock::now();
        bool shown = false;
        while (done.wait_for(std::chrono::milliseconds(20)) != std::future_status::ready) {
            if (interrupted_.load()) {
                if (shown) clear_progress();  // the message below gets a line of its own
                leave(when);
            }
            shown |= show_progress(start);
        }
        if (shown) clear_progress();
        if (interrupted_.load()) leave(when);
        return done.get();
    }

    // "interrupted WHEN: nothing was rendered; FILE was not written" on stderr (unless quiet);
    // `when` is "while loading the scene", "as the render began", ...
    void say_nothing_rendered(const std::string& when) const;

    // The message above, then exit code 130 at once: no destructor runs, so a worker thread still
    // inside the OpenCL compiler is not waited for (the binary cache writes atomically, so an
    // unfinished build leaves nothing behind).
    [[noreturn]] void leave(const std::string& when) const;

private:
    void say(const std::string& line) const;
    // After a second, on a terminal and unless quiet: the step's WorkProgress on one line of
    // stderr (util/work_progress.h); returns whether it printed.
    bool show_progress(std::chrono::steady_clock::time_point start) const;
    void clear_progress() const;

    const std::atomic<bool>& interrupted_;
    std::string output_;
    bool quiet_, verbose_;
};

}  // namespace luz::cli
