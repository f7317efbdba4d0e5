# Kernels (on the test device, PoCL in CI) against the double-precision reference: stages, images,
# ray counts, and the `luz verify` command. Every ctest entry is labelled `crosscheck`.

# The tables of docs/crosscheck.md (scripts/crosscheck-report.sh runs it).
add_executable(xc_report xc_report.cpp)
target_link_libraries(xc_report PRIVATE luz_test_util)

# Single samples traced through both engines, and the samples whose ray counts differ.
add_executable(xc_trace xc_trace.cpp)
target_link_libraries(xc_trace PRIVATE luz_test_util)

luz_add_test(test_crosscheck_images SOURCES test_images.cpp test_mutation_text.cpp LIBS luz_test_util)
luz_add_test(test_crosscheck_ties SOURCES test_ties.cpp LIBS luz_test_util)
luz_add_test(test_crosscheck_verify SOURCES test_verify_cli.cpp test_verify_obj.cpp LIBS luz_test_util)
target_compile_definitions(test_crosscheck_verify PRIVATE LUZ_BINARY="$<TARGET_FILE:luz>")
add_dependencies(test_crosscheck_verify luz)
luz_add_test(test_crosscheck_variants SOURCES test_build_variants.cpp test_cutoff.cpp LIBS luz_test_util)
luz_add_test(test_crosscheck_packets SOURCES test_packets.cpp LIBS luz_test_util)
luz_add_test(test_crosscheck_instances SOURCES test_instances.cpp LIBS luz_test_util)
luz_add_test(test_crosscheck_stages SOURCES test_stages.cpp test_shading.cpp stage_scenes.cpp LIBS luz_test_util)

# Data for the `luz verify` verdict: candidate verdicts over many seeds, correct and broken kernels.
add_executable(xc_verify_study xc_verify_study.cpp)
target_link_libraries(xc_verify_study PRIVATE luz_test_util)
