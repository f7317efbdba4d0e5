# The C++ API (include/luz/luz.h) as a program linking Luz::luz meets it: crops against the full
# render, the Renderer's preparation and repeated renders, cancelling, the settings' errors.
# The suite's kernel cache, as every other test's: never the user's (~/.cache/luz), and the
# programs these renders share with the other tests' are built once.
luz_add_test(test_api SOURCES test_api.cpp LIBS luz_library ENVIRONMENT "LUZ_CACHE_DIR=${LUZ_TEST_OUTPUT_DIR}/kernel-cache")
# What luz verify, info and bench print, as the API gives it: verify's report, a scene's info
# against a Renderer's preparation, the device choice, the benchmark's validated results.
luz_add_test(test_api_reports SOURCES test_api_reports.cpp LIBS luz_library ENVIRONMENT "LUZ_CACHE_DIR=${LUZ_TEST_OUTPUT_DIR}/kernel-cache")
