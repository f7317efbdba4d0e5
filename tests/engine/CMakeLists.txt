luz_add_test(test_engine_host SOURCES test_bvh.cpp test_kernel_headers.cpp LIBS luz_engine)
