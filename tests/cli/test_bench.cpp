// luz bench: one validated result per device (two PoCL CPU devices, as tests/scale gets them),
// and each scene's ray counts those of `luz render --stats` for the same scene and size: the
// bench measures what the renderer (and the Google Benchmark suite, over the same renderer)
// traces.
#include "util/luz_cli.h"
#include "util/scenes.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>

namespace luz::test {
namespace {

const char* kTwoDevices = "POCL_DEVICES='pthread pthread'";

nlohmann::json last_json_line(const std::string& out) {
    const std::size_t end = out.find_last_not_of('\n');
    const std::size_t start = out.rfind('\n', end);
    return nlohmann::json::parse(out.substr(start == std::string::npos ? 0 : start + 1, end + 1));
}

TEST(Bench, GivesOneValidatedResultPerDeviceWithTheRenderersRayCounts) {
    const LuzRun r = luz("bench --device all --json --quick --quiet", kTwoDevices);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.err, "");
    const nlohmann::json j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j.at("devices").size(), 2u) << r.out;
    std::vector<std::string> names;
    for (const nlohmann::json& d : j.at("devices")) {
        EXPECT_EQ(d.at("scenes").size(), 4u);
        EXPECT_EQ(d.at("validated").get<int>(), 4) << d.dump();
        EXPECT_GT(d.at("score").get<double>(), 0.0);
        for (const nlohmann::json& s : d.at("scenes")) {
            names.push_back(s.at("name"));
            EXPECT_TRUE(s.at("pass").get<bool>()) << s.dump();
            EXPECT_GT(s.at("psnr").get<double>(), 50.0) << s.dump();
            EXPECT_GT(s.at("mrays_per_s").get<double>(), 0.0) << s.dump();
        }
    }
    // Either device renders the same rays (one image, one renderer).
    for (std::size_t i = 0; i < 4; ++i)
        EXPECT_EQ(j["devices"][0]["scenes"][i]["rays"], j["devices"][1]["scenes"][i]["rays"]) << names[i];
    EXPECT_NE(std::find(names.begin(), names.end(), "teapot"), names.end());
    EXPECT_NE(std::find(names.begin(), names.end(), "cornell"), names.end());

    // The command it names, run by luz render from the source tree's file: the same rays.
    for (const nlohmann::json& s : j["devices"][0]["scenes"]) {
        std::string command = s.at("render_command");
        const std::string file = s.at("file");
        ASSERT_EQ(command.rfind("luz render " + file, 0), 0u) << command;
        command = "render " + quoted_source(file) + command.substr(std::string("luz render ").size() + file.size());
        const LuzRun render = luz(command + " --device 0 --stats --quiet -o /dev/null", kTwoDevices);
        ASSERT_EQ(render.code, 0) << command << "\n" << render.err;
        nlohmann::json rays = s.at("rays");
        EXPECT_EQ(last_json_line(render.out).at("rays"), rays) << command;
    }
}

TEST(Bench, BadValuesAreOneLineNamingTheOption) {
    for (const char* args : {"--size 3", "--repeat 0", "--device 9"}) {
        const LuzRun r = luz(std::string("bench --quick ") + args);
        EXPECT_EQ(r.code, 1) << args << "\n" << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    }
}

}  // namespace
}  // namespace luz::test
