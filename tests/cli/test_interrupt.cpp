// Ctrl-C as the README promises it, end to end: `luz render` as a subprocess on a terminal,
// signalled once its progress bar shows a finished tile. The first SIGINT stops it after the
// tiles in flight: exit 130, the image written with the finished tiles and black elsewhere. A
// second SIGINT within a second of the first is ignored (one Ctrl-C can arrive twice); one
// after that ends the process at once, by SIGINT.
//
// The scene is slow on purpose: 256 samples a pixel and an area light of 4 points (a quarter of a
// second a tile on this 2-core machine when idle), or of 32 points for the test that needs the
// tiles still in flight after the first signal (three or four of them, at about a second each)
// to outlast the one-second grace period whatever the machine's load.
#include "terminal_process.h"
#include "util/test_dir.h"

#include "image/image_io.h"

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <regex>
#include <string>
#include <thread>

namespace luz::test {
namespace {

constexpr int kWidth = 640, kHeight = 256;
constexpr int kTile = 64;  // the CPU tile edge (host/render/renderer.cpp, tile_edge)

// 256 samples a pixel, lit by an area light of `light_samples` points; ambient light everywhere,
// so that every rendered pixel is lit.
std::string scene_json(int light_samples) {
    return R"({
  "camera": {"eye": [0, 3, 3], "look_at": [0, 0, 0], "fov": 40, "width": 640, "height": 256, "sampling": {"stratified": 16}},
  "background": [0.2, 0.3, 0.5], "ambient": 0.2,
  "materials": {"floor": {"ka": 0.5, "kd": 0.6}, "ball": {"ka": 0.3, "kd": 0.5, "ks": 0.4, "ns": 40}},
  "lights": [{"type": "rectangle", "corner": [-1, 3, -1], "edge_u": [2, 0, 0], "edge_v": [0, 0, 2], "samples": )" +
           std::to_string(light_samples) + R"(}],
  "objects": [{"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "material": "floor"},
              {"type": "sphere", "centre": [0, 0.6, 0], "radius": 0.6, "material": "ball"}]
})";
}

// The last "N/M tiles" of the progress bar, or -1.
long tiles_shown(const std::string& terminal) {
    static const std::regex progress(R"((\d+)/(\d+) tiles)");
    long last = -1;
    for (auto it = std::sregex_iterator(terminal.begin(), terminal.end(), progress); it != std::sregex_iterator(); ++it)
        last = std::stol((*it)[1]);
    return last;
}

struct Interrupted {
    std::filesystem::path dir;
    std::unique_ptr<TerminalProcess> luz;
    long tiles_before_signal = -1;
};

// Starts the render into dir/out.png and returns once its progress bar shows a finished tile
// (the kernels' first build for this feature set may take a while on a loaded machine).
Interrupted start_and_wait_for_a_tile(int light_samples) {
    Interrupted r;
    r.dir = own_test_dir("cli", true);
    std::ofstream(r.dir / "slow.json") << scene_json(light_samples);
    r.luz = std::make_unique<TerminalProcess>(
        LUZ_BINARY, std::vector<std::string>{"render", "slow.json", "--device", "cpu", "-o", "out.png"}, r.dir.string(),
        // its own kernels, and no background build left behind
        std::vector<std::string>{"LUZ_CACHE_DIR=" LUZ_TEST_OUTPUT_DIR "/kernel-cache", "LUZ_WAIT_FOR_KERNELS=1"});
    const bool shown = r.luz->read_until([](const std::string& t) { return tiles_shown(t) >= 1; }, 300.0);
    EXPECT_TRUE(shown) << "no finished tile on the progress bar; the terminal said:\n" << r.luz->terminal();
    r.tiles_before_signal = tiles_shown(r.luz->terminal());
    return r;
}

// The image is written, with the tiles the message names (the first ones, in raster order)
// rendered and every other pixel black.
void expect_finished_tiles_and_black(const Interrupted& r) {
    static const std::regex said(R"(interrupted: (\d+) of (\d+) tiles rendered, the rest of the image is black)");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(r.luz->terminal(), m, said)) << r.luz->terminal();
    const long done = std::stol(m[1]), total = std::stol(m[2]);
    const int tiles_per_row = (kWidth + kTile - 1) / kTile;
    ASSERT_EQ(total, long(tiles_per_row) * ((kHeight + kTile - 1) / kTile))
        << "the CPU tile edge is no longer " << kTile;
    EXPECT_GE(done, r.tiles_before_signal) << "tiles the progress bar showed as done before the signal";
    EXPECT_LT(done, total);
    const Image image = read_image((r.dir / "out.png").string(), true);
    ASSERT_EQ(image.width, kWidth);
    ASSERT_EQ(image.height, kHeight);
    std::size_t black_in_done = 0, lit_in_undone = 0;
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
            const float* p = image.pixel(x, y);
            const bool black = p[0] == 0 && p[1] == 0 && p[2] == 0;
            if (y / kTile * tiles_per_row + x / kTile < done)
                black_in_done += black;  // ambient 0.2 lights everything
            else
                lit_in_undone += !black;
        }
    EXPECT_EQ(black_in_done, 0u) << "black pixels in the " << done << " finished tiles";
    EXPECT_EQ(lit_in_undone, 0u) << "pixels outside the finished tiles that are not black";
    std::printf("signalled after %ld tiles; %s\n", r.tiles_before_signal, m[0].str().c_str());
}

TEST(Interrupt, FirstSigintWritesTheFinishedTilesAndExits130) {
    Interrupted r = start_and_wait_for_a_tile(4);
    ASSERT_TRUE(r.luz->signal(SIGINT)) << "the render ended before the signal: make the scene slower";
    const int status = r.luz->wait(300.0);
    ASSERT_TRUE(WIFEXITED(status)) << "ended by signal " << WTERMSIG(status) << "\n" << r.luz->terminal();
    EXPECT_EQ(WEXITSTATUS(status), 130) << r.luz->terminal();
    expect_finished_tiles_and_black(r);
}

TEST(Interrupt, SecondSigintWithinTheGracePeriodIsIgnored) {
    Interrupted r = start_and_wait_for_a_tile(4);
    ASSERT_TRUE(r.luz->signal(SIGINT));
    // Apart enough that the two are delivered as two signals, well inside the second of grace.
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    ASSERT_TRUE(r.luz->signal(SIGINT)) << "the render ended before the second signal: make the scene slower";
    const int status = r.luz->wait(300.0);
    ASSERT_TRUE(WIFEXITED(status)) << "ended by signal " << WTERMSIG(status) << ": the second SIGINT was not ignored\n"
                                   << r.luz->terminal();
    EXPECT_EQ(WEXITSTATUS(status), 130) << r.luz->terminal();
    expect_finished_tiles_and_black(r);
}

TEST(Interrupt, SecondSigintAfterTheGracePeriodEndsTheProcess) {
    Interrupted r = start_and_wait_for_a_tile(32);
    ASSERT_TRUE(r.luz->signal(SIGINT));
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // the grace period is one second
    ASSERT_TRUE(r.luz->signal(SIGINT)) << "the tiles in flight finished within 1.5 s: make the scene slower\n"
                                       << r.luz->terminal();
    const int status = r.luz->wait(60.0);
    ASSERT_TRUE(WIFSIGNALED(status)) << "exited with " << WEXITSTATUS(status) << " instead of ending by SIGINT\n"
                                     << r.luz->terminal();
    EXPECT_EQ(WTERMSIG(status), SIGINT);
    EXPECT_FALSE(std::filesystem::exists(r.dir / "out.png")) << "ended at once: no image";
}

}  // namespace
}  // namespace luz::test
