# luz_cl: the OpenCL device layer: errors, handles, device choice, the context, kernel-source
# assembly (with the embedded kernel table), program builds through the binary cache, buffers
# and launches.
add_library(luz_cl STATIC
  binary_cache.cpp
  buffer.cpp
  context.cpp
  device.cpp
  device_choice.cpp
  device_table.cpp
  driver_settings.cpp
  error.cpp
  kernel_files.cpp
  kernel_source.cpp
  launch.cpp
  pocl_binary.cpp
  program.cpp
  sha256.cpp
  $<TARGET_OBJECTS:luz_embedded_kernels>
)
target_include_directories(luz_cl PUBLIC ${PROJECT_SOURCE_DIR}/host ${PROJECT_SOURCE_DIR})
# The OpenCL 1.2 host API: every device must work (PoCL here; NVIDIA, AMD and Intel GPUs
# elsewhere), and the 1.2 headers keep the 2.0+ calls out of reach.
target_compile_definitions(luz_cl PUBLIC CL_TARGET_OPENCL_VERSION=120)
# The source tree's root, for error places shown relative to it (error.cpp): __FILE__ cannot
# say it where ccache's base_dir rewrites the compiler's paths to relative ones.
set_source_files_properties(error.cpp PROPERTIES COMPILE_DEFINITIONS "LUZ_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}/\"")
target_link_libraries(luz_cl PUBLIC OpenCL::OpenCL PRIVATE OpenSSL::Crypto)
