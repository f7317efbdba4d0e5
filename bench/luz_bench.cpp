// luz_bench: Luz's Google Benchmark suites with Embree side by side (docs/bench.md).
//
//   build-bench/luz_bench [Google Benchmark flags] [--luz_scenes=balls_s4,bunny]
//                         [--luz_resolution=N] [--luz_cache_dir=DIR] [--luz_threads=N]
//                         [--luz_table=FILE.md] [--luz_csv=FILE.csv]
//
// Exit status 1 when a validation failed (a benchmark whose output was wrong reports no speed),
// 0 otherwise; missing optional scenes are skipped with a message. scripts/bench.sh runs the
// whole suite and writes docs/report-bench.md.
#include "bench_common.h"
#include "ratio_reporter.h"
#include "support/bench_scenes.h"
#include "util/error.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace {

std::vector<std::string> split(const std::string& s) {
    std::vector<std::string> out;
    std::stringstream in(s);
    std::string item;
    while (std::getline(in, item, ','))
        if (!item.empty()) out.push_back(item);
    return out;
}

bool take(const char* arg, const char* flag, std::string* value) {
    const std::size_t n = std::strlen(flag);
    if (std::strncmp(arg, flag, n) != 0 || arg[n] != '=') return false;
    *value = arg + n + 1;
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    using namespace luz::bench;
    try {
        std::string table, csv, value;
        std::vector<char*> rest;
        for (int i = 0; i < argc; ++i) {
            if (i > 0 && take(argv[i], "--luz_scenes", &value)) {
                bench_options().scenes = split(value);
            } else if (i > 0 && take(argv[i], "--luz_resolution", &value)) {
                bench_options().resolution = std::stoi(value);
            } else if (i > 0 && take(argv[i], "--luz_cache_dir", &value)) {
                bench_options().cache_dir = value;
            } else if (i > 0 && take(argv[i], "--luz_threads", &value)) {
                // Both engines on N threads: Embree's tracer threads, and PoCL's worker threads
                // (read by PoCL when the first OpenCL call initialises it, which is later).
                bench_options().threads = std::stoi(value);
                setenv("POCL_MAX_PTHREAD_COUNT", value.c_str(), 1);
            } else if (i > 0 && take(argv[i], "--luz_table", &value)) {
                table = value;
            } else if (i > 0 && take(argv[i], "--luz_csv", &value)) {
                csv = value;
            } else {
                rest.push_back(argv[i]);
            }
        }
        if (bench_options().scenes.empty())
            for (const BenchSceneInfo& s : bench_scenes()) bench_options().scenes.push_back(s.name);
        for (const std::string& s : bench_options().scenes)
            if (!find_bench_scene(s)) throw luz::UserError("--luz_scenes: no bench scene named \"" + s + "\"");

        int rest_argc = static_cast<int>(rest.size());
        rest.push_back(nullptr);
        benchmark::Initialize(&rest_argc, rest.data());
        if (benchmark::ReportUnrecognizedArguments(rest_argc, rest.data())) return 1;

        // Registered scene by scene, so that a filter on a scene name runs everything for it.
        for (const std::string& s : bench_options().scenes) {
            register_luz_benchmarks(s);
            register_embree_benchmarks(s);
            register_host_benchmarks(s);
        }
        RatioReporter reporter(table, csv, bench_options().scenes);
        benchmark::RunSpecifiedBenchmarks(&reporter);
        benchmark::Shutdown();
        if (validation_failed()) {
            std::fprintf(stderr, "luz_bench: a validation failed (see the FAILED checks above)\n");
            return 1;
        }
        return 0;
    } catch (const luz::UserError& e) {
        std::fprintf(stderr, "luz_bench: %s\n", e.what());
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "luz_bench: internal error: %s\n", e.what());
        return 2;
    }
}
