// Measures the start-up path of a render: device choice, context, source assembly, program build
// (through the cache), kernel creation, buffers and the first launch, each timed. Not a test:
// tests never assert on time. Usage:
//   cl_startup_probe small|medium CACHE_DIR     (CACHE_DIR "off" builds without the cache)
// Cold: an empty CACHE_DIR and POCL_KERNEL_CACHE=0 (PoCL's own cache would hide the compile).
#include "cl/kernel_source.h"
#include "cl/launch.h"
#include "cl/program.h"
#include "kernels/shared/host_vector.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

extern const luz::EmbeddedFile luz_test_cl_kernels[];
extern const unsigned luz_test_cl_kernels_count;

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3 || (std::string(argv[1]) != "small" && std::string(argv[1]) != "medium")) {
        std::fprintf(stderr, "usage: cl_startup_probe small|medium CACHE_DIR|off\n");
        return 1;
    }
    const bool medium = std::string(argv[1]) == "medium";
    const std::string cache_arg = argv[2];
    try {
        const Clock::time_point start = Clock::now();
        luz::Context ctx(luz::choose_device(""));
        const double t_context = since(start);

        std::vector<luz::EmbeddedFile> table(luz_test_cl_kernels, luz_test_cl_kernels + luz_test_cl_kernels_count);
        for (const luz::EmbeddedFile& f : luz::embedded_kernels()) table.push_back(f);
        const std::string source = luz::assemble_kernel_source(
            medium ? "kernels/test/medium.cl" : "kernels/test/vector_add.cl", luz::KernelFiles::embedded(table));
        const double t_source = since(start);

        const luz::CacheOptions cache{cache_arg != "off", cache_arg == "off" ? "" : cache_arg};
        luz::BuildResult b = luz::build_program(ctx, source, "", cache);
        for (const std::string& w : b.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
        const double t_build = since(start);

        const luz::Kernel k = luz::create_kernel(b.program, medium ? "medium_trace" : "vector_add");
        const int n = 64;
        std::size_t global = n;
        if (medium) {
            const std::vector<float4> spheres = {{3, 0, 0, 1}, {0, 5, 0, 0.5f}};
            const std::vector<float4> triangles = {{-100, -50, -100, 0}, {100, -50, -100, 0}, {0, -50, 100, 0}};
            std::vector<float4> rays;
            for (int i = 0; i < n; ++i) {
                rays.push_back({0, 0, 0, 0});
                rays.push_back({1, static_cast<float>(i - n / 2) / n, 0, 1e30f});
            }
            const auto ds = luz::create_buffer(ctx, "spheres", CL_MEM_READ_ONLY, spheres);
            const auto dt = luz::create_buffer(ctx, "triangles", CL_MEM_READ_ONLY, triangles);
            const auto dr = luz::create_buffer(ctx, "rays", CL_MEM_READ_ONLY, rays);
            const auto dh = luz::create_buffer<float4>(ctx, "hits", CL_MEM_WRITE_ONLY, n);
            const auto dc = luz::create_buffer<float4>(ctx, "colours", CL_MEM_WRITE_ONLY, n);
            luz::set_args(k.get(), ds, 2, dt, 1, dr, n, float4{5, 5, 5, 0}, float4{1, 1, 1, 0}, dh, dc);
            luz::launch(ctx, k.get(), "medium_trace", 1, &global, nullptr, nullptr);
            ctx.finish();
        } else {
            const auto da = luz::create_buffer(ctx, "a", CL_MEM_READ_ONLY, std::vector<float>(n, 1.0f));
            const auto dc = luz::create_buffer<float>(ctx, "c", CL_MEM_WRITE_ONLY, n);
            luz::set_args(k.get(), da, da, dc, n);
            luz::launch(ctx, k.get(), "vector_add", 1, &global, nullptr, nullptr);
            ctx.finish();
        }
        const double t_launch = since(start);
        std::printf(
            "{\"kernel\": \"%s\", \"source_lines\": %zu, \"from_cache\": %s, \"context_s\": %.4f, "
            "\"source_s\": %.4f, \"build_s\": %.4f, \"first_launch_done_s\": %.4f, \"build_call_s\": %.4f}\n",
            argv[1], static_cast<std::size_t>(std::count(source.begin(), source.end(), '\n')),
            b.from_cache ? "true" : "false", t_context, t_source - t_context, t_build - t_source, t_launch, b.seconds);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "cl_startup_probe: %s\n", e.what());
        return 2;
    }
    return 0;
}
