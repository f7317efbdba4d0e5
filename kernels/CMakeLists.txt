# The OpenCL C sources, embedded into the binary at build time (a real dependency: editing any
# of them regenerates the embedded table). LUZ_KERNEL_DIR loads them from disk instead.
include(${PROJECT_SOURCE_DIR}/cmake/Embed.cmake)
set(LUZ_KERNEL_FILES
  shared/compat.h
  shared/types.h
)
luz_embed(TARGET luz_embedded_kernels SYMBOL luz_embedded_kernels BASE ${CMAKE_CURRENT_SOURCE_DIR}
          PREFIX kernels/ FILES ${LUZ_KERNEL_FILES})
