luz_add_test(test_engine_host SOURCES test_bvh.cpp test_kernel_headers.cpp LIBS luz_engine)
luz_add_test(test_engine_device SOURCES test_engine_device.cpp LIBS luz_engine)
