// The first render of a feature set, as a user meets it: it says what it waits for before it
// waits; with the universal kernel cached it does not wait at all, and a detached builder puts the
// scene's own kernels into the cache for the next render; no builder outlives the test. Each test
// has a binary cache of its own (PoCL's cache stays the shared one, so builds are mostly its hits).
#include "util/luz_cli.h"
#include "util/scenes.h"
#include "util/test_dir.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

namespace luz::test {
namespace {

namespace fs = std::filesystem;

std::string last_line(const std::string& s) {
    std::string t = s;
    while (!t.empty() && t.back() == '\n') t.pop_back();
    const auto at = t.rfind('\n');
    return at == std::string::npos ? t : t.substr(at + 1);
}

// Processes whose environment holds exactly `entry` (NAME=value): the builders of one cache.
std::vector<std::string> processes_with(const std::string& entry) {
    std::vector<std::string> pids;
    std::error_code ec;
    for (const auto& p : fs::directory_iterator("/proc", ec)) {
        const std::string pid = p.path().filename().string();
        if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
        std::ifstream in(p.path() / "environ", std::ios::binary);
        const std::string env{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
        for (std::size_t at = 0; at < env.size();) {
            const std::size_t end = env.find('\0', at);
            if (env.compare(at, (end == std::string::npos ? env.size() : end) - at, entry) == 0) pids.push_back(pid);
            if (end == std::string::npos) break;
            at = end + 1;
        }
    }
    return pids;
}

class FirstRender : public ::testing::Test {
protected:
    void SetUp() override {
        cache = own_test_dir("first-render", true);
        env = "LUZ_CACHE_DIR=" + quoted(cache.string()) + " LUZ_WAIT_FOR_KERNELS=0";
    }
    // Waits for this cache's builders (a cold build on a loaded machine takes minutes; normally
    // PoCL's cache makes it seconds), then checks that none is left.
    void TearDown() override { EXPECT_TRUE(no_builder_left()) << "builders still running: " << running(); }

    // A builder holds the flock of its entry's .building file until it exits: a lock held is a
    // builder at work, even in the moment when /proc does not show it (its exec under way).
    bool lock_held() {
        std::error_code ec;
        for (const auto& e : fs::directory_iterator(cache, ec)) {
            if (e.path().extension() != ".building") continue;
            const int fd = ::open(e.path().c_str(), O_RDONLY | O_CLOEXEC);
            if (fd < 0) continue;  // removed since: its builder has finished
            const bool held = ::flock(fd, LOCK_EX | LOCK_NB) != 0;
            ::close(fd);
            if (held) return true;
        }
        return false;
    }
    bool no_builder_left() {
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(20);
        while (lock_held() || !processes_with("LUZ_CACHE_DIR=" + cache.string()).empty()) {
            if (std::chrono::steady_clock::now() > deadline) return false;
            std::this_thread::sleep_for(std::chrono::milliseconds(100));
        }
        return true;
    }
    std::string running() {
        std::string s;
        for (const std::string& pid : processes_with("LUZ_CACHE_DIR=" + cache.string())) s += pid + " ";
        return s;
    }
    // The cache's files by kind: entries and builders' locks.
    int count(const std::string& extension) {
        int n = 0;
        std::error_code ec;
        for (const auto& e : fs::directory_iterator(cache, ec)) n += e.path().extension() == extension;
        return n;
    }
    // What the builders of failed builds said (their stderr stays in the lock file).
    std::string failed_builds() {
        std::string said;
        std::error_code ec;
        for (const auto& e : fs::directory_iterator(cache, ec))
            if (e.path().extension() == ".building") {
                std::ifstream in(e.path());
                said += e.path().filename().string() + ": " +
                        std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()) + "\n";
            }
        return said;
    }

    fs::path cache;
    std::string env;
};

TEST_F(FirstRender, AColdCacheSaysWhatItWaitsForBeforeWaiting) {
    const LuzRun r = luz("render --width 8 --height 8 -o /dev/null", env);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.err.rfind("building the kernels for this scene's features (first time for them", 0), 0u) << r.err;
    // It also started the universal kernel's build, for the next new feature set.
    ASSERT_TRUE(no_builder_left());
    EXPECT_EQ(count(".clbin"), 2) << r.err << failed_builds();
    EXPECT_EQ(count(".building"), 0) << r.err << failed_builds();
}

TEST_F(FirstRender, QuietSaysNothingEvenOnAColdCache) {
    const LuzRun r = luz("render --width 8 --height 8 -o /dev/null --quiet", env);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.err, "");
}

TEST_F(FirstRender, TheUniversalKernelRendersAtOnceAndTheNextRenderUsesTheBackgroundBuild) {
    ASSERT_EQ(luz("render --universal --width 8 --height 8 -o /dev/null --quiet", env).code, 0);
    ASSERT_EQ(count(".clbin"), 1);
    const std::string render =
        "render " + quoted_source("scenes/seed/04-attenuation.json") + " --width 16 --height 12 -o /dev/null --stats";

    const LuzRun first = luz(render, env);
    ASSERT_EQ(first.code, 0) << first.err;
    EXPECT_EQ(first.err.find("building the kernels"), std::string::npos) << first.err;
    EXPECT_NE(first.err.find("note: rendering with the universal kernel"), std::string::npos) << first.err;
    EXPECT_EQ(nlohmann::json::parse(last_line(first.out)).at("kernel"), "universal");

    ASSERT_TRUE(no_builder_left());
    EXPECT_EQ(count(".clbin"), 2) << "the builder stored the scene's own kernels; " << failed_builds();
    EXPECT_EQ(count(".building"), 0) << "and removed its lock; " << failed_builds();
    const LuzRun next = luz(render, env);
    ASSERT_EQ(next.code, 0) << next.err;
    const nlohmann::json stats = nlohmann::json::parse(last_line(next.out));
    EXPECT_EQ(stats.at("kernel"), "specialised");
    EXPECT_EQ(stats.at("cache_hit"), true);
    EXPECT_EQ(next.err.find("universal"), std::string::npos) << next.err;
}

// For timings and scripts: the scene's own kernels, built now, and no process left behind.
TEST_F(FirstRender, WaitForKernelsBuildsTheScenesOwnAndStartsNoBuilder) {
    ASSERT_EQ(luz("render --universal --width 8 --height 8 -o /dev/null --quiet", env).code, 0);
    const LuzRun r = luz("render " + quoted_source("scenes/seed/05-coloured-lights.json") +
                             " --width 16 --height 12 -o /dev/null --stats --wait-for-kernels",
                         env);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(processes_with("LUZ_CACHE_DIR=" + cache.string()).empty());
    const nlohmann::json stats = nlohmann::json::parse(last_line(r.out));
    EXPECT_EQ(stats.at("kernel"), "specialised");
    EXPECT_EQ(stats.at("cache_hit"), false);
    EXPECT_NE(r.err.find("building the kernels for this scene's features"), std::string::npos) << r.err;
    EXPECT_EQ(count(".building"), 0);
}

}  // namespace
}  // namespace luz::test
