// The console reporter of luz_bench, plus the tables that only make sense across benchmarks of
// one run: Luz / Embree per scene and mode (with the geometric mean over the SPD scenes), what
// specialisation buys, Luz against the reference renderer, and the host-side costs. Printed
// after the benchmarks, and written as Markdown and CSV where --luz_table / --luz_csv say.
// Repetitions are summarised by their median (Google Benchmark's aggregate where it reported
// one, else the median of the repetitions seen).
#pragma once

#include <benchmark/benchmark.h>

#include <map>
#include <string>
#include <vector>

namespace luz::bench {

class RatioReporter : public benchmark::ConsoleReporter {
public:
    RatioReporter(std::string table_path, std::string csv_path, std::vector<std::string> scenes);

    bool ReportContext(const Context& context) override;
    void ReportRuns(const std::vector<Run>& runs) override;
    void Finalize() override;

private:
    struct Series {
        std::vector<double> rates, real_ms;           // per repetition
        double median_rate = -1.0, median_ms = -1.0;  // from an aggregate, if reported
        std::map<std::string, double> counters;
        bool failed = false;
        std::string error;
    };
    double rate(const std::string& name) const;  // Rays/s, or -1
    double ms(const std::string& name) const;    // real time per iteration, or -1
    double counter(const std::string& name, const std::string& key) const;
    std::string tables() const;
    std::string csv() const;

    std::string table_path_, csv_path_;
    std::vector<std::string> scenes_;
    std::map<std::string, Series> series_;
    int repetitions_ = 1;
};

// One line describing this machine and the OpenCL device: CPU model, cores, PoCL version.
std::string machine_description();

}  // namespace luz::bench
