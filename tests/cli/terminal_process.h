// `luz` as a child process whose stderr is a pseudo-terminal, as when a person runs it: it draws
// its progress bar there (it stays silent on a pipe), and the test reads that output as it comes
// and signals the child when it has seen what it waits for (a marker, never a fixed sleep).
//   TerminalProcess p(LUZ_BINARY, {"render", "scene.json", "-o", "x.png"}, dir, {"LUZ_CACHE_DIR=..."});
//   p.read_until([](const std::string& err) { ... }, 120.0);
//   p.signal(SIGINT);
//   const int status = p.wait(60.0);   // waitpid's status
#pragma once

#include <sys/types.h>

#include <functional>
#include <string>
#include <vector>

namespace luz::test {

class TerminalProcess {
public:
    // Starts `binary args...` in the folder `dir`, with `env` ("NAME=value") added to this
    // process's environment; stdout goes to dir/out.txt, stdin is /dev/null. Throws
    // std::runtime_error when the child cannot be started.
    TerminalProcess(const std::string& binary, const std::vector<std::string>& args, const std::string& dir,
                    const std::vector<std::string>& env);
    ~TerminalProcess();  // kills the child if it still runs
    TerminalProcess(const TerminalProcess&) = delete;
    TerminalProcess& operator=(const TerminalProcess&) = delete;

    // Reads the terminal until `done(everything read so far)` holds (true), the child closes it
    // or `seconds` pass (false).
    bool read_until(const std::function<bool(const std::string&)>& done, double seconds);

    // Sends `sig` to the child; false when it has already ended.
    bool signal(int sig);

    // Waits up to `seconds` for the child to end and returns waitpid's status; a child still
    // running then is killed (SIGKILL) and the status says so. Reads the terminal meanwhile.
    int wait(double seconds);

    const std::string& terminal() const { return terminal_; }  // everything it wrote to stderr

private:
    pid_t pid_ = -1;
    int master_ = -1;
    bool ended_ = false;
    int status_ = 0;
    std::string terminal_;

    bool read_some(int timeout_ms);  // false at end of output
    bool reap(bool block);
};

}  // namespace luz::test
