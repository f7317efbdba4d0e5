// One scene through both engines: the kernel image and its per-sample ray counts, the double
// reference's, the metrics, and every difference sorted into explained (fragile, with its cause)
// and unexplained. The image test asserts on it; xc_report prints it as tables.
#pragma once

#include "image/metrics.h"
#include "render/renderer.h"
#include "util/reference_samples.h"
#include "verify/fragility.h"

#include <map>
#include <string>
#include <vector>

namespace luz::test {

struct Unexplained {
    int x, y;
    std::string what;  // the two values
};

struct CrossCheck {
    Image kernel, reference;
    KernelRenderStats stats;
    ref::RayCounts ref_totals;
    ErrorMetrics metrics;
    std::size_t over = 0;                         // pixels over 1/255
    std::size_t fragile_pixels = 0;               // pixels with a fragile decision (when counted)
    std::map<std::string, int> over_causes;       // their causes (fragility.h)
    std::vector<Unexplained> unexplained_pixels;  // over 1/255 without a fragile decision
    std::size_t differing_items = 0;              // work-items whose ray counts differ
    std::map<std::string, int> count_causes;
    std::vector<Unexplained> unexplained_counts;
    std::vector<std::string> count_mismatches;  // eye counts that differ, or totals that disagree
    double kernel_seconds = 0, reference_seconds = 0;
};

// Renders `scene` with a KernelRenderer on `ctx` and with ref::Renderer<double>, and compares.
// count_fragile: ask the probe about every pixel, not only those over 1/255 (for the floors of
// tests/util/flip_floors.h; about a second per 100,000 pixels).
CrossCheck cross_check(const Context& ctx, const Scene& scene, const RenderSettings& settings, ProbeOptions probe = {},
                       bool count_fragile = false);

// "cause: n; cause: n"
std::string format_causes(const std::map<std::string, int>& causes);

// "n unexplained, first at (x, y) values": what an assertion on unexplained pixels prints.
std::string format_unexplained(const std::vector<Unexplained>& pixels);

}  // namespace luz::test
