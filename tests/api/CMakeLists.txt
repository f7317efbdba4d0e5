# The C++ API (include/luz/luz.h) as a program linking Luz::luz meets it: crops against the full
# render, the Renderer's preparation and repeated renders, cancelling, the settings' errors.
luz_add_test(test_api SOURCES test_api.cpp LIBS luz_library)
# What luz verify, info and bench print, as the API gives it: verify's report, a scene's info
# against a Renderer's preparation, the device choice, the benchmark's validated results.
luz_add_test(test_api_reports SOURCES test_api_reports.cpp LIBS luz_library)
