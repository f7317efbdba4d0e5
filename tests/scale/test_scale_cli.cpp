// `luz render` on several devices (--device lists, LUZ_DEVICE) and, built with MPI, across
// `mpirun --oversubscribe -np 3` ranks (rank 0 and two workers on this machine): the same image
// file and ray counts as one device, every rank's devices in --stats, and a failed or killed rank
// ending the job with an error and the old output file untouched. ctest gives these
// POCL_DEVICES="pthread pthread".
#include "util/luz_cli.h"
#include "util/scenes.h"
#include "util/test_dir.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace luz {
namespace {

using test::luz;
using test::quoted;
using test::quoted_source;

std::string file_bytes(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::filesystem::path cli_dir() { return test::own_test_dir("cli", false); }

nlohmann::json last_json_line(const std::string& out) {
    const std::size_t end = out.find_last_not_of('\n');
    const std::size_t start = out.rfind('\n', end);
    return nlohmann::json::parse(out.substr(start == std::string::npos ? 0 : start + 1, end + 1));
}

TEST(DeviceList, AMissingDeviceIsAOneLineUserErrorListingTheDevices) {
    const test::LuzRun r = luz("render --width 16 --height 12 -o /dev/null --device 0,7");
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("luz: no OpenCL device matches \"7\""), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("(devices: 0 "), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
}

TEST(DeviceList, VerifyUsesOneDeviceAndSaysSo) {
    const test::LuzRun r = luz("verify --pixels 10 --device all");
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("names several devices"), std::string::npos) << r.err;
}

// Both devices, named by --device all and by LUZ_DEVICE=0,1: the file and the counts of one.
TEST(DeviceList, AllDevicesWriteTheOneDeviceFileAndCounts) {
    const std::string scene = quoted_source("tests/scenes/spd/teapot_s3.nff") + " --spd --stats --quiet";
    const test::LuzRun one = luz("render " + scene + " --device 0 -o one.exr");
    ASSERT_EQ(one.code, 0) << one.err;
    const test::LuzRun all = luz("render " + scene + " --device all --tile 40 -o all.exr");
    ASSERT_EQ(all.code, 0) << all.err;
    const test::LuzRun env = luz("render " + scene + " -o env.exr", "LUZ_DEVICE=0,1");
    ASSERT_EQ(env.code, 0) << env.err;
    const nlohmann::json j1 = last_json_line(one.out), ja = last_json_line(all.out), je = last_json_line(env.out);
    EXPECT_EQ(j1["rays"], ja["rays"]);
    EXPECT_EQ(j1["rays"], je["rays"]);
    EXPECT_FALSE(j1.contains("devices")) << "one device: no split";
    ASSERT_TRUE(ja.contains("devices")) << all.out;
    ASSERT_EQ(ja["devices"].size(), 2u);
    std::uint64_t rays = 0, tiles = 0;
    for (const nlohmann::json& d : ja["devices"]) {
        rays += d["rays"].get<std::uint64_t>();
        tiles += d["tiles"].get<std::uint64_t>();
        EXPECT_EQ(d["rank"], 0);
    }
    EXPECT_EQ(rays, ja["rays"]["total"].get<std::uint64_t>());
    EXPECT_EQ(tiles, 13u * 13u) << "513² samples in tiles of 40";
    EXPECT_EQ(je["devices"].size(), 2u);
    const std::filesystem::path dir = cli_dir();
    const std::string want = file_bytes(dir / "one.exr");
    ASSERT_FALSE(want.empty());
    EXPECT_TRUE(file_bytes(dir / "all.exr") == want) << "the two-device image differs from the one-device image";
    EXPECT_TRUE(file_bytes(dir / "env.exr") == want) << "the LUZ_DEVICE=0,1 image differs from the one-device image";
}

#ifdef LUZ_MPIEXEC
// Each rank one PoCL device of one thread: 3 ranks on 2 cores stay within reason.
const char* kRankEnv = "POCL_DEVICES=pthread POCL_MAX_PTHREAD_COUNT=1";

test::LuzRun mpirun(int ranks, const std::string& args, const std::string& env = kRankEnv) {
    return test::run_luz(
        LUZ_MPIEXEC,
        "--allow-run-as-root --oversubscribe -np " + std::to_string(ranks) + " " + quoted(LUZ_BINARY) + " " + args,
        env);
}

// Every catalogue scene at 96×72 (SPD: 96×96), as tests/scale/test_multi_device.cpp renders
// them, among three ranks in tiles of 24 (12 tiles) and of 64 (4), at a fraction of the full
// sizes' cost. Both tile sizes in one test: they need the same program, and as two tests run side
// by side one only waited for the other's cold build of it.
std::vector<test::CatalogueScene> mpi_scenes() {
    std::vector<test::CatalogueScene> out;
    for (test::CatalogueScene s : test::catalogue()) {
        s.width = 96;
        s.height = s.spd ? 96 : 72;
        out.push_back(s);
    }
    return out;
}

std::string scene_args(const test::CatalogueScene& s) {
    std::string a = quoted_source(test::catalogue_path(s.name));
    if (s.spd) a += " --spd";
    if (s.width > 0) a += " --width " + std::to_string(s.width) + " --height " + std::to_string(s.height);
    return a;
}

class MpiRender : public ::testing::TestWithParam<test::CatalogueScene> {};

// Rank 0 and two workers against one process on one device: the same file, the same counts, and
// the three ranks' devices in the split, for each tile size.
TEST_P(MpiRender, ImageAndRayCountsEqualOneProcess) {
    const std::string scene = scene_args(GetParam()) + " --stats --quiet";
    const test::LuzRun one = luz("render " + scene + " -o one.exr", kRankEnv);
    ASSERT_EQ(one.code, 0) << one.err;
    const std::filesystem::path dir = cli_dir();
    const std::string want = file_bytes(dir / "one.exr");
    ASSERT_FALSE(want.empty());
    const nlohmann::json j1 = last_json_line(one.out);
    for (int tile : {24, 64}) {
        SCOPED_TRACE("tile " + std::to_string(tile));
        std::filesystem::remove(dir / "mpi.exr");
        const test::LuzRun many = mpirun(3, "render " + scene + " --tile " + std::to_string(tile) + " -o mpi.exr");
        ASSERT_EQ(many.code, 0) << many.err;
        const nlohmann::json jm = last_json_line(many.out);
        EXPECT_EQ(j1["rays"], jm["rays"]);
        EXPECT_EQ(many.out.find('\n'), many.out.size() - 1) << "one stats line, from rank 0 alone: " << many.out;
        ASSERT_TRUE(jm.contains("devices")) << many.out;
        std::set<int> ranks;
        std::uint64_t rays = 0;
        for (const nlohmann::json& d : jm["devices"]) {
            ranks.insert(d["rank"].get<int>());
            rays += d["rays"].get<std::uint64_t>();
        }
        EXPECT_EQ(ranks, (std::set<int>{0, 1, 2}));
        EXPECT_EQ(rays, jm["rays"]["total"].get<std::uint64_t>());
        EXPECT_TRUE(file_bytes(dir / "mpi.exr") == want) << "the 3-rank image differs from the one-process image";
    }
}

INSTANTIATE_TEST_SUITE_P(Catalogue, MpiRender, ::testing::ValuesIn(mpi_scenes()),
                         [](const ::testing::TestParamInfo<test::CatalogueScene>& p) {
                             return test::identifier(p.param.name);
                         });

void write_file(const std::filesystem::path& p, const std::string& bytes) {
    std::ofstream out(p, std::ios::binary);
    out << bytes;
}

// Rank 2 dies (SIGKILL) after sending three tiles (or before it reports, when ranks 0 and 1 render
// the frame while it still loads its kernels: it failed so once on a loaded machine with a cold
// kernel cache): the job ends with an error naming rank 2, in seconds, and the file that was
// there is still there, byte for byte.
TEST(MpiFailure, AKilledRankEndsTheJobAndLeavesTheOutputFile) {
    const std::filesystem::path dir = cli_dir();
    const std::string before = "not an image: what was here before the render";
    write_file(dir / "keep.png", before);
    const test::LuzRun r =
        mpirun(3, "render " + quoted_source("tests/scenes/spd/balls_s4.nff") + " --spd --tile 16 -o keep.png",
               std::string(kRankEnv) + " LUZ_TEST_MPI_KILL=2:3");
    EXPECT_NE(r.code, 0);
    EXPECT_NE(r.err.find("rank 2"), std::string::npos) << r.err;
    EXPECT_TRUE(file_bytes(dir / "keep.png") == before) << "the output file was touched";
    for (const auto& entry : std::filesystem::directory_iterator(dir))
        EXPECT_EQ(entry.path().filename().string().find("keep.png."), std::string::npos)
            << "left behind: " << entry.path();
}

// Rank 2 alone is told to use a device that does not exist (mpirun's second app context): rank 0
// reports it, naming the rank and its host, and nothing is written.
TEST(MpiFailure, AFailingRankIsNamedWithItsHostOnRankZero) {
    const std::filesystem::path dir = cli_dir();
    const std::string before = "the old file";
    write_file(dir / "keep.png", before);
    const std::string render = " render " + quoted_source("tests/scenes/spd/tetra_s4.nff") + " --spd -o keep.png";
    const test::LuzRun r = test::run_luz(LUZ_MPIEXEC,
                                         "--allow-run-as-root --oversubscribe -np 2 " + quoted(LUZ_BINARY) + render +
                                             " : -np 1 -x LUZ_DEVICE=99 " + quoted(LUZ_BINARY) + render,
                                         kRankEnv);
    EXPECT_NE(r.code, 0);
    char host[256] = {};
    gethostname(host, sizeof host - 1);
    EXPECT_NE(r.err.find("luz: rank 2 on " + std::string(host) +
                         " failed: no OpenCL device matches \"99\" (from LUZ_DEVICE)"),
              std::string::npos)
        << r.err;
    EXPECT_TRUE(file_bytes(dir / "keep.png") == before) << "the output file was touched";
}
#endif

}  // namespace
}  // namespace luz
