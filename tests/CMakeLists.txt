include(GoogleTest)

# Where tests find their inputs (absolute, never the working directory) and write what they
# produce for a human to look at (images and difference images of failed comparisons).
set(LUZ_TEST_OUTPUT_DIR "${CMAKE_BINARY_DIR}/test-output")
file(MAKE_DIRECTORY "${LUZ_TEST_OUTPUT_DIR}")

# luz_add_test(<name> SOURCES <files...> LIBS <libs...> [LABELS <labels...>] [ENVIRONMENT <NAME=value...>])
# One executable per area; each GoogleTest case becomes its own ctest entry, labelled with the
# folder's name unless LABELS says otherwise (.ci/run selects the sanitized run by label).
function(luz_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS;ENVIRONMENT" ${ARGN})
  if(NOT T_LABELS)
    get_filename_component(T_LABELS "${CMAKE_CURRENT_SOURCE_DIR}" NAME)
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gmock GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/host ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    LUZ_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    LUZ_TEST_OUTPUT_DIR="${LUZ_TEST_OUTPUT_DIR}")
  if(LUZ_SANITIZE)
    # AddressSanitizer intercepts dlopen, which then searches the sanitizer runtime's run path
    # instead of the test binary's: the image module (libluz_oiio.so, found through the build
    # run path otherwise) is named by LD_LIBRARY_PATH for the sanitized tests.
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${T_LABELS}"
                         ENVIRONMENT "LD_LIBRARY_PATH=${PROJECT_BINARY_DIR};${T_ENVIRONMENT}")
  elseif(T_ENVIRONMENT)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${T_LABELS}" ENVIRONMENT "${T_ENVIRONMENT}")
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${T_LABELS}")
  endif()
  luz_use_test_costs()
endfunction()

# The cold-cache seconds of the slowest tests (tests/cold_costs.cmake, made from a cold run's log
# by tests/tools/cold_costs.py; docs/testing.md, "What the suite costs") as ctest's COST: `ctest -j`
# starts the costliest first, so that a kernel build of minutes does not start late and run alone
# while the other job has nothing left. A fresh build directory, as in CI, has no
# Testing/Temporary/CTestCostData.txt to order by; ctest reads that file only for tests whose COST
# is 0, so the tests named here keep these cold-cache figures in every build directory.
# The file names tests of every folder: each folder whose tests gtest_discover_tests makes
# includes it after them (deferred to the end of the folder), and ctest ignores the names it does
# not define there, so a renamed test only loses its place in the queue. A folder of plain
# add_test entries names them (PLAIN): their COST is read from the file here, since ctest
# includes the file before a folder's plain entries.
function(luz_use_test_costs)
  cmake_parse_arguments(C "" "" "PLAIN" ${ARGN})
  set(costs "${PROJECT_SOURCE_DIR}/tests/cold_costs.cmake")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${costs}")
  if(C_PLAIN)
    file(STRINGS "${costs}" lines REGEX "^set_tests_properties")
    foreach(test IN LISTS C_PLAIN)
      foreach(line IN LISTS lines)
        if(line MATCHES "^set_tests_properties\\(\\[==\\[${test}\\]==\\] PROPERTIES COST ([0-9]+)\\)$")
          set_tests_properties(${test} PROPERTIES COST ${CMAKE_MATCH_1})
        endif()
      endforeach()
    endforeach()
    return()
  endif()
  get_property(done DIRECTORY PROPERTY LUZ_TEST_COSTS_USED)
  if(NOT done)
    set_property(DIRECTORY PROPERTY LUZ_TEST_COSTS_USED TRUE)
    # A deferred call's variables are read when it runs, in the folder's scope: no ${costs} there.
    cmake_language(DEFER CALL set_property DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES
                   "${PROJECT_SOURCE_DIR}/tests/cold_costs.cmake")
  endif()
endfunction()

# Not a test: an LD_PRELOAD shim logging every clBuildProgram of a run, to count what a cold
# suite compiles and for which test (tests/tools/cl_build_log.cpp, build_log_summary.py).
add_library(luz_cl_build_log MODULE tools/cl_build_log.cpp)
target_compile_definitions(luz_cl_build_log PRIVATE CL_TARGET_OPENCL_VERSION=120)
# Not linked to libOpenCL: loaded into every process of the run, it reaches the real functions
# through dlsym(RTLD_NEXT) and loads nothing into the processes that do not use OpenCL.
target_include_directories(luz_cl_build_log PRIVATE ${OpenCL_INCLUDE_DIRS})
target_link_libraries(luz_cl_build_log PRIVATE ${CMAKE_DL_LIBS})
set_target_properties(luz_cl_build_log PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}" PREFIX "lib")

add_subdirectory(scene)
add_subdirectory(reference)
add_subdirectory(cl)
add_subdirectory(image)
add_subdirectory(engine)
add_subdirectory(util)
add_subdirectory(crosscheck)
add_subdirectory(hard)
add_subdirectory(cli)
add_subdirectory(scale)
add_subdirectory(api)
