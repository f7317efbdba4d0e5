#include "terminal_process.h"

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace luz::test {

namespace {

using Clock = std::chrono::steady_clock;

int milliseconds_left(Clock::time_point deadline) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    return left > 0 ? static_cast<int>(left) : 0;
}

Clock::time_point after(double seconds) {
    return Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

}  // namespace

TerminalProcess::TerminalProcess(const std::string& binary, const std::vector<std::string>& args,
                                 const std::string& dir, const std::vector<std::string>& env) {
    // Everything the child needs is made before fork(): after it, only async-signal-safe calls.
    std::vector<std::string> argv_text = {binary};
    argv_text.insert(argv_text.end(), args.begin(), args.end());
    std::vector<std::string> env_text;
    auto name_of = [](const std::string& entry) { return entry.substr(0, entry.find('=')); };
    for (char** e = environ; *e; ++e) {
        bool replaced = false;
        for (const std::string& add : env) replaced |= name_of(add) == name_of(*e);
        if (!replaced) env_text.push_back(*e);
    }
    env_text.insert(env_text.end(), env.begin(), env.end());
    std::vector<char*> argv, envp;
    for (std::string& a : argv_text) argv.push_back(a.data());
    argv.push_back(nullptr);
    for (std::string& e : env_text) envp.push_back(e.data());
    envp.push_back(nullptr);
    const std::string out_path = dir + "/out.txt";

    int slave = -1;
    if (openpty(&master_, &slave, nullptr, nullptr, nullptr) != 0)
        throw std::runtime_error(std::string("openpty: ") + std::strerror(errno));
    pid_ = fork();
    if (pid_ < 0) {
        close(master_);
        close(slave);
        throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
    }
    if (pid_ == 0) {
        setsid();  // its own session and process group: only the test's signals reach it
        const int in = open("/dev/null", O_RDONLY);
        const int out = open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (in < 0 || out < 0 || chdir(dir.c_str()) != 0) _exit(127);
        dup2(in, 0);
        dup2(out, 1);
        dup2(slave, 2);
        close(in);
        close(out);
        close(slave);
        close(master_);
        execve(argv[0], argv.data(), envp.data());
        _exit(127);
    }
    close(slave);
}

TerminalProcess::~TerminalProcess() {
    if (!ended_) {
        kill(pid_, SIGKILL);
        waitpid(pid_, &status_, 0);
    }
    close(master_);
}

bool TerminalProcess::read_some(int timeout_ms) {
    pollfd p{master_, POLLIN, 0};
    const int ready = poll(&p, 1, timeout_ms);
    if (ready <= 0) return ready == 0 || errno == EINTR;
    char buffer[4096];
    const ssize_t n = read(master_, buffer, sizeof buffer);
    if (n > 0) {
        terminal_.append(buffer, static_cast<std::size_t>(n));
        return true;
    }
    return n < 0 && errno == EINTR;  // 0 or EIO: every writer of the terminal has closed it
}

bool TerminalProcess::reap(bool block) {
    if (ended_) return true;
    if (waitpid(pid_, &status_, block ? 0 : WNOHANG) != pid_) return false;
    ended_ = true;
    pollfd p{master_, POLLIN, 0};
    while (poll(&p, 1, 0) > 0 && read_some(0)) {
    }  // what it wrote before it ended
    return true;
}

bool TerminalProcess::read_until(const std::function<bool(const std::string&)>& done, double seconds) {
    const Clock::time_point deadline = after(seconds);
    while (!done(terminal_)) {
        const int left = milliseconds_left(deadline);
        if (left == 0 || !read_some(left)) return done(terminal_);
    }
    return true;
}

bool TerminalProcess::signal(int sig) { return !reap(false) && kill(pid_, sig) == 0; }

int TerminalProcess::wait(double seconds) {
    const Clock::time_point deadline = after(seconds);
    while (!reap(false)) {
        if (milliseconds_left(deadline) == 0) {
            kill(pid_, SIGKILL);
            reap(true);
            break;
        }
        if (!read_some(50)) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return status_;
}

}  // namespace luz::test
