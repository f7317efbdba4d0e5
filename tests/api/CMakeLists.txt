# The C++ API (include/luz/luz.h) as a program linking Luz::luz meets it: crops against the full
# render, the Renderer's preparation and repeated renders, cancelling, the settings' errors.
luz_add_test(test_api SOURCES test_api.cpp LIBS luz_library)
