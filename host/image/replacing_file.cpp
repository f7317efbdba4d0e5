#include "image/replacing_file.h"

#include "util/error.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace luz {

namespace {

// The temporary file being written, for remove_unfinished_file(). One slot: a second write at the
// same time (never in luz) is simply not cleaned up by a signal.
std::atomic<const char*> unfinished{nullptr};
static_assert(std::atomic<const char*>::is_always_lock_free, "read in a signal handler");

}  // namespace

ReplacingFile::ReplacingFile(const std::string& target) : name_(target), target_(target) {
    namespace fs = std::filesystem;
    std::error_code ec;
    fs::path real = target;
    if (fs::is_symlink(real, ec)) {
        const fs::path resolved = fs::weakly_canonical(real, ec);
        if (!ec) real = resolved;
    }
    const fs::file_status status = fs::status(real, ec);
    if (fs::exists(status) && !fs::is_regular_file(status)) {
        direct_ = true;
        temp_ = target;
        return;
    }
    static std::atomic<unsigned> counter{0};
    target_ = real.string();
    // Appended piece by piece: GCC 12 misreads "." + std::string as an overlapping copy.
    std::string name = ".";
    name.append(real.filename().string()).append(".luz-tmp-").append(std::to_string(::getpid()));
    name.append("-").append(std::to_string(counter.fetch_add(1))).append(real.extension().string());
    temp_ = (real.parent_path() / name).string();
    // Made here, so that a folder that takes no new file is said as such (the writers open it again).
    const int fd = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (fd < 0) {
        const fs::path folder = real.parent_path().empty() ? fs::path(".") : real.parent_path();
        throw UserError(name_, 0,
                        "cannot create a file in the folder " + folder.string() +
                            " (images are written beside their file, then renamed over it): " + std::strerror(errno));
    }
    ::close(fd);
    const char* none = nullptr;
    unfinished.compare_exchange_strong(none, temp_.c_str());
}

ReplacingFile::~ReplacingFile() {
    if (direct_ || committed_) return;
    const char* mine = temp_.c_str();
    unfinished.compare_exchange_strong(mine, nullptr);
    std::remove(temp_.c_str());
}

void ReplacingFile::commit() {
    if (direct_ || committed_) return;
    struct stat old {};
    if (::stat(target_.c_str(), &old) == 0 && S_ISREG(old.st_mode)) ::chmod(temp_.c_str(), old.st_mode & 07777);
    // No fsync: this guards against the process dying, which the kernel's page cache survives;
    // rename is atomic against any reader.
    if (std::rename(temp_.c_str(), target_.c_str()) != 0) {
        const std::string why = std::strerror(errno);
        throw UserError(name_, 0, "cannot replace the file with the new image: " + why);
    }
    committed_ = true;
    const char* mine = temp_.c_str();
    unfinished.compare_exchange_strong(mine, nullptr);
}

void remove_unfinished_file() noexcept {
    if (const char* path = unfinished.load()) ::unlink(path);
}

}  // namespace luz
