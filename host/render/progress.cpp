#include "render/progress.h"

#include <unistd.h>
#include <cstdio>

namespace luz {

Progress::Progress(bool enabled, std::size_t total)
    : enabled_(enabled && isatty(STDERR_FILENO)), total_(total), start_(std::chrono::steady_clock::now()) {}

Progress::~Progress() { finish(); }

void Progress::update(std::size_t done) {
    if (!enabled_ || total_ == 0) return;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (!shown_ && elapsed < 1.0) return;  // short renders stay quiet
    shown_ = true;
    const int width = 40;
    const int filled = static_cast<int>(width * done / total_);
    std::fprintf(stderr, "\r[%.*s%*s] %3d%%  %zu/%zu tiles  %.1fs", filled, "########################################",
                 width - filled, "", static_cast<int>(100 * done / total_), done, total_, elapsed);
    std::fflush(stderr);
}

void Progress::finish() {
    if (shown_) std::fputc('\n', stderr);
    shown_ = false;
    enabled_ = false;
}

}  // namespace luz
