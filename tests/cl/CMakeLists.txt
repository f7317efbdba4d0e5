# Tests of the OpenCL device layer (host/cl), all on the device OpenCL offers here (PoCL in CI).

# The test kernels, embedded exactly as kernels/ is (so the same mechanism is under test), under
# the names kernels/test/<file>: the tests put this table in front of the real one, and the
# test kernels include the real headers ("shared/types.h") through the kernels/ root.
set(LUZ_TEST_CL_KERNEL_FILES
  broken.cl
  broken_header.h
  broken_include.cl
  layout_probe.cl
  medium.cl
  medium_math.h
  ok_header.h
  vector_add.cl
)
luz_embed(TARGET luz_test_cl_kernels SYMBOL luz_test_cl_kernels BASE ${CMAKE_CURRENT_SOURCE_DIR}/kernels
          PREFIX kernels/test/ FILES ${LUZ_TEST_CL_KERNEL_FILES})

luz_add_test(test_cl
  SOURCES
    test_binary_cache.cpp
    test_device.cpp
    test_embedded.cpp
    test_error.cpp
    test_handle.cpp
    test_kernel_source.cpp
    test_launch.cpp
    test_pocl_binary.cpp
    test_program.cpp
    $<TARGET_OBJECTS:luz_test_cl_kernels>
  LIBS luz_cl)

# Not a test: prints the cold and warm start-up times (tests never assert on time).
#   cl_startup_probe small|medium CACHE_DIR
add_executable(cl_startup_probe startup_probe.cpp $<TARGET_OBJECTS:luz_test_cl_kernels>)
target_link_libraries(cl_startup_probe PRIVATE luz_cl)
target_include_directories(cl_startup_probe PRIVATE ${PROJECT_SOURCE_DIR}/tests)
