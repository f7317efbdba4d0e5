// The report's three outputs: report-<name>.csv (every measurement), report-<name>.md (the
// tables a reader looks things up in) and report-<name>.png (time against error, one curve per
// knob, the Pareto front marked; drawn by gnuplot, skipped with a message when it is absent).
#pragma once

#include "report/report_types.h"
#include "scene/scene.h"

#include <string>
#include <vector>

namespace luz::report {

struct ReportContext {
    std::string scene_label;  // the file, or "<default>"
    int width = 0, height = 0;
    std::string device;   // the OpenCL device and driver
    std::string machine;  // CPU model and cores
    std::string base;     // the scene's own settings (what every knob departs from)
    double total_seconds = 0.0;
};

void write_csv(const std::string& path, const std::vector<Measurement>& m);
void write_markdown(const std::string& path, const std::string& png_name, const Options& o, const ReportContext& c,
                    const std::vector<Measurement>& m);
// Returns false (and says why on stderr) when gnuplot is missing or fails.
bool write_plot(const std::string& path, const std::string& work_dir, const ReportContext& c,
                const std::vector<Measurement>& m);

}  // namespace luz::report
