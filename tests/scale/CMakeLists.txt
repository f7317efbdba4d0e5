# Scale-out: several OpenCL devices in one process (two PoCL CPU devices, POCL_DEVICES), and
# MPI ranks when Luz is built with MPI.
luz_add_test(test_multi_device SOURCES test_multi_device.cpp LIBS luz_test_util LABELS scale
             ENVIRONMENT "POCL_DEVICES=pthread pthread")
luz_add_test(test_scale_cli SOURCES test_scale_cli.cpp LIBS luz_test_util LABELS scale
             ENVIRONMENT "POCL_DEVICES=pthread pthread")
target_compile_definitions(test_scale_cli PRIVATE LUZ_BINARY="$<TARGET_FILE:luz>")
if(LUZ_WITH_MPI)
  target_compile_definitions(test_scale_cli PRIVATE LUZ_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
add_dependencies(test_scale_cli luz)
