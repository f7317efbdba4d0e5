# luz_reference: the scalar reference renderer (the oracle), a template on the scalar type
# instantiated for double (the oracle) and float (to measure what precision alone costs).
# It shares the Scene description with the host and the offset rule (kernels/geom/offset.h) with the kernels.
add_library(luz_reference STATIC
  bvh.cpp
  camera.cpp
  cone.cpp
  intersect.cpp
  lights.cpp
  materials.cpp
  plane.cpp
  render.cpp
  renderer.cpp
  shade.cpp
  shadows.cpp
  sphere.cpp
  texture.cpp
  trace.cpp
  triangle.cpp
  world.cpp
)
target_include_directories(luz_reference PUBLIC ${PROJECT_SOURCE_DIR}/reference ${PROJECT_SOURCE_DIR}/host)
# kernels/geom/offset.h: the spawned-ray offset rule, shared with the kernels (reference/offset.h)
target_include_directories(luz_reference PUBLIC ${PROJECT_SOURCE_DIR}/kernels)
target_link_libraries(luz_reference PUBLIC luz_scene glm::glm Threads::Threads)
