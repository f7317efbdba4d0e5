// Ctrl-C while `luz render` builds the kernels: the process leaves at once with exit code 130
// and the user's existing output file stays byte for byte what it was. Before, the render
// waited out PoCL's compile (seconds) and then wrote an all-black image over the file.
#include "util/scenes.h"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace luz::test {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// `luz` with stderr on a pipe (to wait for a line) and the given variables set.
struct Child {
    pid_t pid = -1;
    int err = -1;
    std::string err_text;

    Child(const std::vector<std::string>& args, const std::vector<std::string>& env) {
        const auto name = [](const std::string& var) { return var.substr(0, var.find('=') + 1); };
        std::vector<std::string> vars = env;
        for (char** e = environ; *e; ++e) {
            bool replaced = false;
            for (const std::string& mine : env) replaced |= name(*e) == name(mine);
            if (!replaced) vars.push_back(*e);
        }
        std::vector<char*> argv{const_cast<char*>(LUZ_BINARY)}, envp;
        for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        for (std::string& v : vars) envp.push_back(v.data());
        envp.push_back(nullptr);
        int fds[2];
        if (pipe(fds) != 0) return;
        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
        posix_spawn_file_actions_adddup2(&actions, fds[1], 2);
        posix_spawn_file_actions_addclose(&actions, fds[0]);
        if (posix_spawn(&pid, LUZ_BINARY, &actions, nullptr, argv.data(), envp.data()) != 0) pid = -1;
        posix_spawn_file_actions_destroy(&actions);
        close(fds[1]);
        err = fds[0];
    }
    ~Child() {
        if (pid > 0 && waitpid(pid, nullptr, WNOHANG) == 0) {
            kill(pid, SIGKILL);
            waitpid(pid, nullptr, 0);
        }
        if (err >= 0) close(err);
    }

    // Reads stderr until `line` has appeared; false at the end of the output or after `limit`.
    bool wait_for_line(const std::string& line, std::chrono::seconds limit) {
        const auto end = Clock::now() + limit;
        while (err_text.find(line + "\n") == std::string::npos) {
            const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(end - Clock::now()).count();
            pollfd p{err, POLLIN, 0};
            if (left <= 0 || poll(&p, 1, static_cast<int>(left)) <= 0) return false;
            char buf[4096];
            const ssize_t n = read(err, buf, sizeof buf);
            if (n <= 0) return false;
            err_text.append(buf, static_cast<std::size_t>(n));
        }
        return true;
    }

    // The exit status, once the process has ended (-1 after `limit`, or on death by a signal).
    int wait_exit(std::chrono::seconds limit) {
        const auto end = Clock::now() + limit;
        int status = 0;
        while (waitpid(pid, &status, WNOHANG) == 0) {
            if (Clock::now() > end) return -1;
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
        }
        pid = -1;
        char buf[4096];
        for (ssize_t n; (n = read(err, buf, sizeof buf)) > 0;) err_text.append(buf, static_cast<std::size_t>(n));
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }
};

TEST(CliInterrupt, CtrlCDuringAColdKernelBuildLeavesAtOnceAndKeepsTheOutputFile) {
    const fs::path dir = fs::path(LUZ_TEST_OUTPUT_DIR) / "cli" / "CliInterrupt.ColdBuild";
    fs::remove_all(dir);
    fs::create_directories(dir / "luz-cache");
    fs::create_directories(dir / "pocl-cache");
    const fs::path output = dir / "out.png";
    const std::string before = "the user's image, which an interrupted render must not replace\n";
    std::ofstream(output, std::ios::binary) << before;

    // Empty caches: the build compiles from source in PoCL (10 s and more on this machine; at
    // least a second anywhere), so the signal below lands inside it.
    Child luz({"render", source_path("scenes/seed/02-diffuse.json"), "-o", output.string(), "--verbose"},
              {"LUZ_CACHE_DIR=" + (dir / "luz-cache").string(), "POCL_CACHE_DIR=" + (dir / "pocl-cache").string(),
               "LUZ_WAIT_FOR_KERNELS=1"});
    ASSERT_GT(luz.pid, 0);
    ASSERT_TRUE(luz.wait_for_line("preparing the device (BVH, upload, kernel build) ...", std::chrono::seconds(60)))
        << luz.err_text;
    std::this_thread::sleep_for(std::chrono::milliseconds(300));  // into the compile
    const auto signalled = Clock::now();
    ASSERT_EQ(kill(luz.pid, SIGINT), 0);
    const int code = luz.wait_exit(std::chrono::seconds(60));
    const double seconds = std::chrono::duration<double>(Clock::now() - signalled).count();

    EXPECT_EQ(code, 130) << luz.err_text;
    // A bound on responsiveness, not a speed measurement: the old behaviour waited for the
    // whole build (seconds) before it stopped.
    EXPECT_LT(seconds, 1.0) << luz.err_text;
    EXPECT_NE(luz.err_text.find("interrupted while preparing the device (BVH, upload, kernel build): nothing was "
                                "rendered; " +
                                output.string() + " was not written"),
              std::string::npos)
        << luz.err_text;
    EXPECT_EQ(slurp(output), before);
    // The build's lock file (<entry>.lock) may be there; an entry may not.
    std::error_code ec;
    for (const fs::directory_entry& e : fs::directory_iterator(dir / "luz-cache", ec))
        EXPECT_NE(e.path().extension(), ".clbin")
            << e.path() << ": the build finished before the signal: the test proved nothing";
}

}  // namespace
}  // namespace luz::test
