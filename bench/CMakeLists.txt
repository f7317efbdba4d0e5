# Benchmarks (docs/bench.md): the Google Benchmark suites (luz_bench), the Embree side-by-side
# tracer they compare against, and the speed-against-error report (luz_report).
# Not part of the normal test run: only one quick smoke entry per tool (label `bench`) keeps the
# code from rotting.

# Embree 3 is optional: without it the side-by-side benchmarks say so and the rest still runs.
find_package(embree 3 QUIET)
if(embree_FOUND)
  message(STATUS "Embree ${EMBREE_VERSION}: the benchmarks trace side by side with it")
else()
  message(STATUS "Embree 3 not found: luz_bench is built without the Embree side-by-side benchmarks")
endif()

# Where the benchmarks' kernel binaries are cached (never the user's cache), and where the
# scenes that are too large or not licensed for the repository live (read only, may be absent).
set(LUZ_BENCH_CACHE_DIR "${PROJECT_BINARY_DIR}/bench-cache")
set(LUZ_SHARED_SCENES_DIR "${PROJECT_SOURCE_DIR}/../shared/scenes/models")

add_library(luz_bench_support STATIC
  support/bench_scenes.cpp
  support/eye_samples.cpp
  support/luz_stages.cpp
  support/shadow_rays.cpp
  support/checks.cpp
)
target_include_directories(luz_bench_support PUBLIC ${PROJECT_SOURCE_DIR}/bench)
target_link_libraries(luz_bench_support PUBLIC luz_engine luz_reference)
target_compile_definitions(luz_bench_support PUBLIC
  LUZ_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  LUZ_BENCH_CACHE_DIR="${LUZ_BENCH_CACHE_DIR}"
  LUZ_SHARED_SCENES_DIR="${LUZ_SHARED_SCENES_DIR}")
if(embree_FOUND)
  target_sources(luz_bench_support PRIVATE
    embree/embree_scene.cpp
    embree/embree_single.cpp
    embree/embree_packets.cpp
    embree/embree_tracer.cpp
  )
  target_link_libraries(luz_bench_support PUBLIC embree Threads::Threads)
  target_compile_definitions(luz_bench_support PUBLIC LUZ_HAVE_EMBREE=1)
endif()

add_executable(luz_bench
  luz_bench.cpp
  bench_fixture.cpp
  bench_luz.cpp
  bench_embree.cpp
  bench_host.cpp
  ratio_reporter.cpp
)
target_link_libraries(luz_bench PRIVATE luz_bench_support benchmark::benchmark)
set_target_properties(luz_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# `luz render FILE` in one process through the public API: the speed table's in-process column.
add_executable(luz_file_bench file_bench.cpp)
target_link_libraries(luz_file_bench PRIVATE Luz::luz benchmark::benchmark)
set_target_properties(luz_file_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# A/B timing of kernel variants (copies of kernels/) against each other and Embree, one process.
add_executable(luz_kernel_ab kernel_ab.cpp bench_fixture.cpp)
target_link_libraries(luz_kernel_ab PRIVATE luz_bench_support benchmark::benchmark)
set_target_properties(luz_kernel_ab PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

add_executable(luz_report
  report/luz_report.cpp
  report/sweeps.cpp
  report/scaled_scenes.cpp
  report/report_output.cpp
)
target_link_libraries(luz_report PRIVATE luz_bench_support CLI11::CLI11)
set_target_properties(luz_report PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

if(LUZ_BUILD_TESTS)
  set(LUZ_BENCH_TEST_OUTPUT "${PROJECT_BINARY_DIR}/test-output/bench")
  file(MAKE_DIRECTORY "${LUZ_BENCH_TEST_OUTPUT}")
  # The suite's kernel cache (tests/util/device.cpp's, and LUZ_CACHE_DIR of every `luz` the tests
  # run): a program these tools build that a test builds too is compiled once per run.
  set(LUZ_SUITE_KERNEL_CACHE "${PROJECT_BINARY_DIR}/test-output/kernel-cache")
  # One pass over every benchmark of the smallest SPD scene at a tiny resolution: each kernel is
  # still validated before it is timed, and the binary fails if a validation fails.
  add_test(NAME bench.smoke
           COMMAND luz_bench --luz_resolution=48 --luz_scenes=tetra_s6 --benchmark_min_time=0.001
                   --luz_cache_dir=${LUZ_SUITE_KERNEL_CACHE})
  # The report's smallest sweep, on the default scene at a tiny size, into the test output.
  add_test(NAME bench.report_smoke
           COMMAND luz_report --smoke --out ${LUZ_BENCH_TEST_OUTPUT}/report
                   --cache-dir ${LUZ_SUITE_KERNEL_CACHE})
  # scripts/speed-table.sh's own pieces (the scene splitter, the table maker): a few seconds.
  add_test(NAME bench.speed_scripts
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_speed_scripts.sh $<TARGET_FILE:luz> ${PROJECT_SOURCE_DIR}
                   ${LUZ_BENCH_TEST_OUTPUT}/speed-scripts $<TARGET_FILE:luz_file_bench>)
  set_tests_properties(bench.smoke bench.report_smoke bench.speed_scripts PROPERTIES LABELS bench TIMEOUT 600)
  set_tests_properties(bench.speed_scripts PROPERTIES ENVIRONMENT "LUZ_CACHE_DIR=${LUZ_SUITE_KERNEL_CACHE}")
  luz_use_test_costs(PLAIN bench.smoke bench.report_smoke bench.speed_scripts)
endif()
