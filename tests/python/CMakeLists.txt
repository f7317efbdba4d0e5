# pytest on `import luz` (tests/python/test_luz.py), run by ctest with the build's module first
# on the path and build/luz for the comparisons with the CLI (which waits for its kernels and so
# leaves no background build behind).
add_test(NAME Python.pytest
         COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# The suite's kernel cache (never the user's): the module and build/luz render the programs the
# other tests build, and build them once.
set_tests_properties(Python.pytest PROPERTIES LABELS python TIMEOUT 300
  ENVIRONMENT "LUZ_CACHE_DIR=${PROJECT_BINARY_DIR}/test-output/kernel-cache;LUZ_WAIT_FOR_KERNELS=1;PYTHONPATH=${LUZ_PYTHON_DIR};LUZ_BINARY=$<TARGET_FILE:luz>;LUZ_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
luz_use_test_costs(PLAIN Python.pytest)
