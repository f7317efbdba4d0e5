#include "ratio_reporter.h"

#include "bench_fixture.h"
#include "support/bench_scenes.h"

#ifdef LUZ_HAVE_EMBREE
#include <embree3/rtcore_config.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

namespace luz::bench {

namespace {

double median(std::vector<double> v) {
    if (v.empty()) return -1.0;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string fmt(const char* f, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, f, v);
    return buf;
}

std::string mrays(double rate) { return rate > 0 ? fmt("%.2f", rate / 1e6) : "–"; }
std::string ratio(double a, double b) { return a > 0 && b > 0 ? fmt("%.2f", a / b) : "–"; }

struct Mode {
    const char* stage;  // benchmark name part
    const char* label;
};
constexpr Mode kModes[] = {
    {"closest", "primary (closest hit, same eye rays)"},
    {"any", "shadow rays only (any hit, same rays)"},
    {"primary+shadow", "primary + shadow (+ local shading)"},
    {"whitted", "Whitted (full tree)"},
};
constexpr int kPackets[] = {4, 8, 16};

std::string cpu_model() {
    std::ifstream in("/proc/cpuinfo");
    std::string line;
    while (std::getline(in, line)) {
        if (line.rfind("model name", 0) == 0) {
            const auto colon = line.find(':');
            if (colon != std::string::npos) return line.substr(colon + 2);
        }
    }
    return "unknown CPU";
}

}  // namespace

std::string machine_description() {
    std::string s = cpu_model() + ", " + std::to_string(std::thread::hardware_concurrency()) + " hardware threads";
    try {
        const DeviceInfo& d = bench_context().device_info();
        s += "; OpenCL: " + d.platform_version + ", device " + d.name + " (driver " + d.driver_version + ")";
    } catch (const std::exception& e) {
        s += std::string("; no OpenCL device: ") + e.what();
    }
#ifdef LUZ_HAVE_EMBREE
    s += "; Embree " RTC_VERSION_STRING;
#endif
    return s;
}

RatioReporter::RatioReporter(std::string table_path, std::string csv_path, std::vector<std::string> scenes)
    : table_path_(std::move(table_path)), csv_path_(std::move(csv_path)), scenes_(std::move(scenes)) {}

bool RatioReporter::ReportContext(const Context& context) { return ConsoleReporter::ReportContext(context); }

void RatioReporter::ReportRuns(const std::vector<Run>& runs) {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs) {
        Series& s = series_[r.run_name.function_name];
        repetitions_ = std::max<int>(repetitions_, static_cast<int>(r.repetitions));
        if (r.error_occurred) {
            s.failed = true;
            s.error = r.error_message;
            continue;
        }
        const auto rays = r.counters.find("Rays/s");
        if (r.run_type == Run::RT_Aggregate) {
            if (r.aggregate_name != "median") continue;
            if (rays != r.counters.end()) s.median_rate = rays->second.value;
            s.median_ms = r.GetAdjustedRealTime();
            for (const auto& [k, c] : r.counters) s.counters[k] = c.value;
            continue;
        }
        if (rays != r.counters.end()) s.rates.push_back(rays->second.value);
        s.real_ms.push_back(r.GetAdjustedRealTime());
        if (s.median_rate < 0)
            for (const auto& [k, c] : r.counters) s.counters[k] = c.value;
    }
}

double RatioReporter::rate(const std::string& name) const {
    const auto it = series_.find(name);
    if (it == series_.end() || it->second.failed) return -1.0;
    return it->second.median_rate > 0 ? it->second.median_rate : median(it->second.rates);
}

double RatioReporter::ms(const std::string& name) const {
    const auto it = series_.find(name);
    if (it == series_.end() || it->second.failed) return -1.0;
    return it->second.median_ms > 0 ? it->second.median_ms : median(it->second.real_ms);
}

double RatioReporter::counter(const std::string& name, const std::string& key) const {
    const auto it = series_.find(name);
    if (it == series_.end() || it->second.failed) return -1.0;
    const auto c = it->second.counters.find(key);
    return c == it->second.counters.end() ? -1.0 : c->second;
}

std::string RatioReporter::tables() const {
    std::ostringstream o;
    o << "Machine: " << machine_description() << "\n";
    const char* pocl_threads = std::getenv("POCL_MAX_PTHREAD_COUNT");
    o << "Medians of " << repetitions_ << " repetition" << (repetitions_ == 1 ? "" : "s")
      << "; Mrays/s over wall-clock time; "
      << (bench_options().threads > 0 ? std::to_string(bench_options().threads) + " thread(s)"
                                      : std::string("all threads"))
      << " for Luz (PoCL" << (pocl_threads ? std::string(", POCL_MAX_PTHREAD_COUNT=") + pocl_threads : std::string())
      << ") and Embree.\n\n";

    // ---- Luz / Embree ----
    o << "### Luz / Embree\n\n";
    o << "| scene | mode | Luz Mrays/s | Embree 1-ray Mrays/s | Luz / Embree 1-ray | Embree packets Mrays/s (best "
         "width) | Luz / packets |\n";
    o << "|---|---|---:|---:|---:|---:|---:|\n";
    std::map<std::string, std::vector<double>> log_single, log_packet;  // mode -> log ratios over SPD scenes
    for (const std::string& scene : scenes_) {
        const BenchSceneInfo* info = find_bench_scene(scene);
        for (const Mode& m : kModes) {
            const double luz = rate(std::string("Luz/") + m.stage + "/" + scene);
            const double single = rate(std::string("Embree1/") + m.stage + "/" + scene);
            double best = -1.0;
            int best_width = 0;
            for (int p : kPackets) {
                const double r = rate("Embree" + std::to_string(p) + "/" + m.stage + "/" + scene);
                if (r > best) {
                    best = r;
                    best_width = p;
                }
            }
            if (luz < 0 && single < 0 && best < 0) continue;
            o << "| " << scene << " | " << m.label << " | " << mrays(luz) << " | " << mrays(single) << " | "
              << ratio(luz, single) << " | " << mrays(best)
              << (best_width ? " (" + std::to_string(best_width) + ")" : "") << " | " << ratio(luz, best) << " |\n";
            if (info && info->spd && luz > 0) {
                if (single > 0) log_single[m.stage].push_back(std::log(luz / single));
                if (best > 0) log_packet[m.stage].push_back(std::log(luz / best));
            }
        }
    }
    for (const Mode& m : kModes) {
        const auto& ls = log_single[m.stage];
        const auto& lp = log_packet[m.stage];
        if (ls.empty() && lp.empty()) continue;
        auto geo = [](const std::vector<double>& v) {
            if (v.empty()) return std::string("–");
            double s = 0;
            for (double x : v) s += x;
            return fmt("%.2f", std::exp(s / static_cast<double>(v.size())));
        };
        o << "| **SPD geometric mean** (" << ls.size() << " scenes) | " << m.label << " | | | **" << geo(ls)
          << "** | | **" << geo(lp) << "** |\n";
    }

    // ---- robust Embree ----
    o << "\n### Whitted against Embree in robust mode (RTC_SCENE_FLAG_ROBUST: watertight and conservative, like "
         "Luz)\n\n";
    o << "| scene | Luz Mrays/s | Embree robust 1-ray Mrays/s | Luz / Embree robust |\n|---|---:|---:|---:|\n";
    std::vector<double> log_robust;
    for (const std::string& scene : scenes_) {
        const double luz = rate("Luz/whitted/" + scene), rob = rate("Embree1-robust/whitted/" + scene);
        if (luz < 0 && rob < 0) continue;
        o << "| " << scene << " | " << mrays(luz) << " | " << mrays(rob) << " | " << ratio(luz, rob) << " |\n";
        const BenchSceneInfo* info = find_bench_scene(scene);
        if (info && info->spd && luz > 0 && rob > 0) log_robust.push_back(std::log(luz / rob));
    }
    if (!log_robust.empty()) {
        double s = 0;
        for (double x : log_robust) s += x;
        o << "| **SPD geometric mean** (" << log_robust.size() << " scenes) | | | **"
          << fmt("%.2f", std::exp(s / static_cast<double>(log_robust.size()))) << "** |\n";
    }

    // ---- specialisation ----
    o << "\n### What specialisation buys (Whitted kernel, same run)\n\n";
    o << "| scene | specialised Mrays/s | general Mrays/s | specialised / general |\n|---|---:|---:|---:|\n";
    for (const std::string& scene : scenes_) {
        const double s = rate("Luz/whitted/" + scene), g = rate("Luz/whitted-general/" + scene);
        if (s < 0 && g < 0) continue;
        o << "| " << scene << " | " << mrays(s) << " | " << mrays(g) << " | " << ratio(s, g) << " |\n";
    }

    // ---- reference ----
    const std::string all = std::to_string(std::max(1u, std::thread::hardware_concurrency())) + "threads";
    o << "\n### Luz against the reference renderer (Whitted, double, same scenes)\n\n";
    o << "| scene | reference 1 thread Mrays/s | reference " << all
      << " Mrays/s | Luz Mrays/s | Luz / reference (all threads) |\n";
    o << "|---|---:|---:|---:|---:|\n";
    for (const std::string& scene : scenes_) {
        const double r1 = rate("Reference/whitted-1thread/" + scene),
                     ra = rate("Reference/whitted-" + all + "/" + scene);
        const double luz = rate("Luz/whitted/" + scene);
        if (r1 < 0 && ra < 0) continue;
        o << "| " << scene << " | " << mrays(r1) << " | " << mrays(ra) << " | " << mrays(luz) << " | " << ratio(luz, ra)
          << " |\n";
    }

    // ---- host side ----
    o << "\n### Host side: build, upload, program, memory\n\n";
    o << "| scene | primitives | Luz BVH Mprims/s (layout incl.) | Embree HIGH build Mprims/s | upload ms | program "
         "cold ms | program cached ms | Luz B/prim | Embree B/prim |\n";
    o << "|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const std::string& scene : scenes_) {
        const double bvh = counter("Host/bvh-build/" + scene, "BvhPrims/s"),
                     layout = counter("Host/bvh-build/" + scene, "Prims/s");
        const double ebuild = counter("Host/embree-build/" + scene, "Prims/s");
        const double up = ms("Host/upload/" + scene), cold = ms("Host/program-cold/" + scene),
                     cached = ms("Host/program-cached/" + scene);
        const double lb = counter("Host/memory/" + scene, "luz_B/prim"),
                     eb = counter("Host/memory/" + scene, "embree_B/prim");
        const double bytes = counter("Host/memory/" + scene, "luz_bytes");
        if (bvh < 0 && up < 0 && lb < 0 && cold < 0 && cached < 0) continue;
        const double prims = lb > 0 && bytes > 0 ? bytes / lb : -1.0;
        o << "| " << scene << " | " << (prims > 0 ? fmt("%.0f", prims) : "–") << " | "
          << (bvh > 0 ? fmt("%.2f", bvh / 1e6) + " (" + fmt("%.2f", layout / 1e6) + ")" : "–") << " | "
          << (ebuild > 0 ? fmt("%.2f", ebuild / 1e6) : "–") << " | " << (up > 0 ? fmt("%.2f", up) : "–") << " | "
          << (cold > 0 ? fmt("%.0f", cold) : "–") << " | " << (cached > 0 ? fmt("%.1f", cached) : "–") << " | "
          << (lb > 0 ? fmt("%.0f", lb) : "–") << " | " << (eb > 0 ? fmt("%.0f", eb) : "–") << " |\n";
    }

    // ---- what failed or was skipped ----
    bool header = false;
    for (const auto& [name, s] : series_) {
        if (!s.failed) continue;
        if (!header) o << "\nNot measured:\n\n";
        header = true;
        o << "- " << name << ": " << s.error << "\n";
    }
    return o.str();
}

std::string RatioReporter::csv() const {
    std::ostringstream o;
    o << "benchmark,rays_per_s,real_ms_per_iteration,status\n";
    for (const auto& [name, s] : series_) {
        o << name << "," << (s.failed ? -1.0 : rate(name)) << "," << (s.failed ? -1.0 : ms(name)) << ","
          << (s.failed ? "\"" + s.error + "\"" : std::string("ok")) << "\n";
    }
    return o.str();
}

void RatioReporter::Finalize() {
    ConsoleReporter::Finalize();
    const std::string t = tables();
    std::cout << "\n" << t << std::flush;
    if (!table_path_.empty()) {
        std::ofstream out(table_path_);
        out << t;
        if (!out) std::cerr << "luz_bench: cannot write " << table_path_ << "\n";
    }
    if (!csv_path_.empty()) {
        std::ofstream out(csv_path_);
        out << csv();
        if (!out) std::cerr << "luz_bench: cannot write " << csv_path_ << "\n";
    }
}

}  // namespace luz::bench
