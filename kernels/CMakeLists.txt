# The OpenCL C sources, embedded into the binary at build time (a real dependency: editing any
# of them regenerates the embedded table). LUZ_KERNEL_DIR loads them from disk instead.
include(${PROJECT_SOURCE_DIR}/cmake/Embed.cmake)
set(LUZ_KERNEL_FILES
  luz.cl
  geom/cone.h
  geom/instance.h
  geom/offset.h
  geom/sphere_fp64.h
  geom/plane.h
  geom/sphere4.h
  geom/terminator.h
  geom/triangle4.h
  geom/triangle_fp64.h
  geom/vec.h
  shade/directions.h
  shade/lighting.h
  shade/sampling.h
  shade/texture.h
  shared/compat.h
  shared/kernel_args.h
  shared/scene_arrays.h
  shared/types.h
  stages/features.h
  stages/generate.h
  stages/instance_lanes.h
  stages/instances.h
  stages/packet.h
  stages/packet_trace.h
  stages/ray.h
  stages/scene_data.h
  stages/shade.h
  stages/surface.h
  stages/trace.h
  stages/traverse.h
)
# host_vector.h is the C++ stand-in for OpenCL's vector types: host only, never embedded.
luz_embed(TARGET luz_embedded_kernels SYMBOL luz_embedded_kernels BASE ${CMAKE_CURRENT_SOURCE_DIR}
          PREFIX kernels/ FILES ${LUZ_KERNEL_FILES})
