add_subdirectory(scene)
add_subdirectory(cl)

# luz_image: films written and read (through the OpenImageIO module, loaded on first use), and
# image metrics. libluz_oiio.so goes beside build/luz.
add_library(luz_oiio MODULE image/oiio_module.cpp)
target_include_directories(luz_oiio PRIVATE ${PROJECT_SOURCE_DIR}/host)
target_link_libraries(luz_oiio PRIVATE PkgConfig::OIIO)
set_target_properties(luz_oiio PROPERTIES PREFIX "lib" OUTPUT_NAME luz_oiio LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}
                      CXX_VISIBILITY_PRESET hidden)
add_library(luz_image STATIC image/image_io.cpp image/metrics.cpp)
target_include_directories(luz_image PUBLIC ${PROJECT_SOURCE_DIR}/host)
target_compile_definitions(luz_image PRIVATE LUZ_OIIO_MODULE_PATH="$<TARGET_FILE:luz_oiio>")
target_link_libraries(luz_image PRIVATE ${CMAKE_DL_LIBS})
# Whatever links luz_image can load the module, so building it comes first.
add_dependencies(luz_image luz_oiio)

# luz_engine: the OpenCL renderer's host side: BVH, device layout, upload, kernel build options,
# tiled rendering.
add_library(luz_engine STATIC
  bvh/bvh4.cpp
  render/build_options.cpp
  render/device_program.cpp
  render/device_scene.cpp
  render/progress.cpp
  render/renderer.cpp
  render/scene_buffers.cpp
)
target_include_directories(luz_engine PUBLIC ${PROJECT_SOURCE_DIR}/host ${PROJECT_SOURCE_DIR}/kernels)
target_link_libraries(luz_engine PUBLIC luz_cl luz_scene luz_image glm::glm)

# The `luz` command line tool: build/luz.
add_executable(luz
  cli/devices_command.cpp
  cli/info_command.cpp
  cli/interrupt.cpp
  cli/leave_on_interrupt.cpp
  cli/main.cpp
  cli/render_command.cpp
  cli/scene_options.cpp
  cli/verify_command.cpp
)
target_link_libraries(luz PRIVATE luz_engine luz_reference luz_verify nlohmann_json::nlohmann_json CLI11::CLI11)
set_target_properties(luz PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# luz_verify: what `luz verify` and the cross-check tests judge kernel images by: the fragility
# probe (which samples float rounding may legitimately change), on top of the reference.
add_library(luz_verify STATIC verify/fragility.cpp)
target_include_directories(luz_verify PUBLIC ${PROJECT_SOURCE_DIR}/host ${PROJECT_SOURCE_DIR} PRIVATE ${PROJECT_SOURCE_DIR}/reference)
target_link_libraries(luz_verify PUBLIC luz_reference luz_scene)
