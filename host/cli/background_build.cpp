#include "cli/background_build.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>

extern char** environ;

namespace luz::cli {

namespace {

std::string lock_path(const std::string& entry) { return entry + ".building"; }

// Closes the descriptor when it goes out of scope.
struct Fd {
    int fd = -1;
    ~Fd() {
        if (fd >= 0) ::close(fd);
    }
};

}  // namespace

std::string start_background_build(const std::vector<std::string>& render_args, const std::string& kind,
                                   const std::string& entry) {
    Fd lock{::open(lock_path(entry).c_str(), O_RDWR | O_CREAT | O_APPEND | O_CLOEXEC, 0644)};
    if (lock.fd < 0) return "cannot create " + lock_path(entry) + ": " + std::strerror(errno);
    // Held by the builder's copy of the descriptor (the same open file) until it exits.
    if (::flock(lock.fd, LOCK_EX | LOCK_NB) != 0) return errno == EWOULDBLOCK ? "" : "cannot lock " + lock_path(entry);

    std::error_code ec;
    const std::string self = std::filesystem::read_symlink("/proc/self/exe", ec).string();
    if (ec) return "cannot find the luz executable: " + ec.message();
    std::vector<std::string> args = {"luz"};
    args.insert(args.end(), render_args.begin(), render_args.end());
    args.insert(args.end(), {kBuildKernelsOption, kind});
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);

    posix_spawn_file_actions_t files;
    posix_spawn_file_actions_init(&files);
    posix_spawn_file_actions_addopen(&files, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&files, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_adddup2(&files, lock.fd, 2);  // what a failed build says stays in the lock file
    posix_spawn_file_actions_adddup2(&files, lock.fd, 3);  // also clears close-on-exec when lock.fd is 3
#if defined(__GLIBC__) && (__GLIBC__ > 2 || __GLIBC_MINOR__ >= 34)
    posix_spawn_file_actions_addclosefrom_np(&files, 4);  // nothing else of this process leaks into it
#endif
    posix_spawnattr_t attributes;
    posix_spawnattr_init(&attributes);
    sigset_t none;
    sigemptyset(&none);
    posix_spawnattr_setsigmask(&attributes, &none);
    posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSID | POSIX_SPAWN_SETSIGMASK);
    pid_t pid = 0;
    const int rc = posix_spawn(&pid, self.c_str(), &files, &attributes, argv.data(), environ);
    posix_spawn_file_actions_destroy(&files);
    posix_spawnattr_destroy(&attributes);
    // Not waited for: it outlives this process (and is reaped by whoever inherits it).
    return rc == 0 ? "" : std::string("cannot start the background build: ") + std::strerror(rc);
}

void lower_build_priority() {
    const int niceness = ::nice(10);  // failing, it builds at the render's priority: no harm
    (void)niceness;
}

void release_build_lock(const std::string& entry) {
    std::error_code ec;
    std::filesystem::remove(lock_path(entry), ec);
}

}  // namespace luz::cli
