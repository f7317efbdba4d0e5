// luz_file_bench: `luz render FILE --width W --height H` in one process, through the public API
// (include/luz/luz.h) as the command calls it: one Renderer per file and size, one warm-up
// render, then timed renders, each iteration timed by the render's own seconds
// (Stats::render_seconds, what `luz render --stats` reports as "render"). The speed table
// (scripts/speed-table.sh) puts it beside `luz render`'s own render seconds (`--stats`; the
// process start, load, BVH and program are outside both): their ratio is what a one-shot render
// pays that the renders after it do not (issue 11: within 10 % at 512²).
//
//   build/luz_file_bench --file=NAME=PATH [--file=...] --size=WxH [--size=...]
//                        [Google Benchmark flags, e.g. --benchmark_out=FILE.json]
//
// Each benchmark, "render/NAME/WxH", reports rays (every render's, checked equal) and Mrays/s.
// Exit status 1 on a bad argument or a failed load or render (its message names it).
#include "luz/luz.h"

#include <benchmark/benchmark.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace {

struct File {
    std::string name, path;
};

struct Size {
    int width = 0, height = 0;
};

bool take(const char* arg, const char* flag, std::string* value) {
    const std::size_t n = std::strlen(flag);
    if (std::strncmp(arg, flag, n) != 0 || arg[n] != '=') return false;
    *value = arg + n + 1;
    return true;
}

Size parse_size(const std::string& s) {
    Size z;
    char x = 0;
    char rest = 0;
    if (std::sscanf(s.c_str(), "%d%c%d%c", &z.width, &x, &z.height, &rest) != 3 || x != 'x' || z.width <= 0 ||
        z.height <= 0)
        throw std::invalid_argument("--size: \"" + s + "\" is not WIDTHxHEIGHT (e.g. 512x512)");
    return z;
}

void render_file(benchmark::State& state, const File& file, Size size) {
    try {
        luz::api::Settings settings;
        settings.width = size.width;
        settings.height = size.height;
        const luz::api::Renderer renderer(luz::api::Scene::from_file(file.path), settings);
        luz::api::Stats stats;
        renderer.render(&stats);  // the warm-up: the first launch, the film's first pages
        const std::uint64_t rays = stats.total();
        for (auto _ : state) {
            renderer.render(&stats);
            state.SetIterationTime(stats.render_seconds);
            if (stats.total() != rays) {
                state.SkipWithError("the ray count changed between renders of the same scene");
                return;
            }
        }
        state.counters["rays"] = static_cast<double>(rays);
        state.counters["Mrays/s"] =
            benchmark::Counter(static_cast<double>(rays) / 1e6, benchmark::Counter::kIsIterationInvariantRate);
        state.SetLabel(stats.device + ", " + stats.kernel + " kernel");
    } catch (const std::exception& e) {
        state.SkipWithError((file.path + ": " + e.what()).c_str());
    }
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<File> files;
    std::vector<Size> sizes;
    std::vector<char*> rest;
    try {
        for (int i = 0; i < argc; ++i) {
            std::string value;
            if (i > 0 && take(argv[i], "--file", &value)) {
                const std::size_t eq = value.find('=');
                if (eq == std::string::npos || eq == 0 || eq + 1 == value.size())
                    throw std::invalid_argument("--file: \"" + value + "\" is not NAME=PATH");
                files.push_back({value.substr(0, eq), value.substr(eq + 1)});
            } else if (i > 0 && take(argv[i], "--size", &value)) {
                sizes.push_back(parse_size(value));
            } else {
                rest.push_back(argv[i]);
            }
        }
        if (files.empty() || sizes.empty())
            throw std::invalid_argument("give at least one --file=NAME=PATH and one --size=WxH");
    } catch (const std::exception& e) {
        std::fprintf(stderr, "luz_file_bench: %s\n", e.what());
        return 1;
    }
    int rest_argc = static_cast<int>(rest.size());
    rest.push_back(nullptr);
    benchmark::Initialize(&rest_argc, rest.data());
    if (benchmark::ReportUnrecognizedArguments(rest_argc, rest.data())) return 1;
    for (const Size& z : sizes)
        for (const File& f : files)
            benchmark::RegisterBenchmark(
                ("render/" + f.name + "/" + std::to_string(z.width) + "x" + std::to_string(z.height)).c_str(),
                [f, z](benchmark::State& s) { render_file(s, f, z); })
                ->UseManualTime()
                ->Unit(benchmark::kMillisecond);
    // A failed render is an error, not a missing figure.
    struct FailureCounter : benchmark::ConsoleReporter {
        bool failed = false;
        void ReportRuns(const std::vector<Run>& runs) override {
            for (const Run& r : runs) failed = failed || r.error_occurred;
            ConsoleReporter::ReportRuns(runs);
        }
    } console;
    benchmark::RunSpecifiedBenchmarks(&console);
    benchmark::Shutdown();
    return console.failed ? 1 : 0;
}
