# The OpenCL engine: host-only unit tests (BVH builder, the kernels' pure headers and stages compiled as
# C++) and tests that run the kernels on the device.
luz_add_test(test_engine_host SOURCES test_bvh.cpp test_kernel_headers.cpp test_stages_host.cpp test_stages_off.cpp test_stages_instances.cpp test_stages_packet.cpp LIBS luz_engine LABELS engine-host)
luz_add_test(test_engine_device SOURCES test_engine_device.cpp test_cold_start.cpp kernel_reachability.cpp LIBS luz_engine
             LABELS engine-device)
# The C preprocessor that expands a built program's source (kernel_reachability.h): the compiler
# the tests are built with.
target_compile_definitions(test_engine_device PRIVATE LUZ_PREPROCESSOR="${CMAKE_CXX_COMPILER}")
