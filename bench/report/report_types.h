// The speed-against-error report (docs/bench.md): what one measured setting is, and the
// options of a report run.
#pragma once

#include "image/metrics.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace luz::report {

struct Measurement {
    std::string knob;                // "light samples", "supersampling", "depth", "cut-off", "offset", "precision", ...
    std::string setting;             // "16", "1/256", "fixed 1e-4", ...
    std::string label;               // short, for the plot: "d3", "1/256", "1e-4", ...
    double x = 0.0;                  // the knob's value as a number (for ordering and plots)
    std::string engine = "kernels";  // "kernels" or "reference float"
    double seconds = 0.0;            // median render time over the runs
    std::uint64_t rays = 0;          // rays traced by one render
    ErrorMetrics error;              // against `reference`
    std::string reference;           // what the error is measured against
    std::optional<std::size_t> acne, leaks;  // offset sweep: shadow-mask pixels dark / lit where the reference is not
    std::string scene;                       // "" for the report's scene; the scaled test scene's name otherwise
    bool pareto = false;                     // on the time/error Pareto front of the report's scene
    double mrays() const { return seconds > 0 ? static_cast<double>(rays) / seconds / 1e6 : 0.0; }
};

struct Options {
    std::string scene_path;  // empty: the embedded default scene
    std::string name;        // output file stem: report-<name>.*
    std::string out_dir;     // where the CSV, Markdown and PNG go
    std::string cache_dir;   // the kernels' binary cache
    std::string device = "cpu";
    int width = 0, height = 0;        // 0: the scene's size scaled so the longer side is 320
    int runs = 5;                     // timed renders per setting (the median is reported)
    int ref_light_samples = 1024;     // the light-sample sweep's converged reference
    int ref_supersampling = 8;        // the supersampling sweep's reference: N×N stratified
    std::vector<std::string> sweeps;  // empty: all; else of sampling, depth, cutoff, offset, scaled, precision
    bool smoke = false;               // the smallest sweep at a tiny size (the ctest smoke entry)
    std::string command_line;         // for the report's header
};

}  // namespace luz::report
