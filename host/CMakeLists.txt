add_subdirectory(scene)
add_subdirectory(cl)

# luz_image: films written and read (PNG by libpng, EXR by OpenEXR, other formats through the
# OpenImageIO module, loaded on first use), and image metrics. libluz_oiio.so goes beside build/luz
# (installed: in lib/luz/, found through the run paths set in cmake/Install.cmake).
add_library(luz_oiio MODULE image/oiio_module.cpp)
target_include_directories(luz_oiio PRIVATE ${PROJECT_SOURCE_DIR}/host)
target_link_libraries(luz_oiio PRIVATE PkgConfig::OIIO)
set_target_properties(luz_oiio PROPERTIES PREFIX "lib" OUTPUT_NAME luz_oiio LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}
                      CXX_VISIBILITY_PRESET hidden SKIP_BUILD_RPATH ON)  # its libraries are the system's; copied (pip) as it is
add_library(luz_image STATIC
  image/encoding.cpp
  image/exr_file.cpp
  image/image_io.cpp
  image/metrics.cpp
  image/oiio_codec.cpp
  image/png_file.cpp
  image/replacing_file.cpp
)
target_include_directories(luz_image PUBLIC ${PROJECT_SOURCE_DIR}/host)
target_link_libraries(luz_image PRIVATE PNG::PNG OpenEXR::OpenEXR ${CMAKE_DL_LIBS})
# Whatever links luz_image can load the module, so building it comes first.
add_dependencies(luz_image luz_oiio)

# luz_engine: the OpenCL renderer's host side: BVH, device layout, upload, kernel build options,
# tiled rendering.
add_library(luz_engine STATIC
  bvh/binned_builder.cpp
  bvh/bvh4.cpp
  render/build_options.cpp
  render/device_program.cpp
  render/device_set.cpp
  render/device_scene.cpp
  render/launch_args.cpp
  render/progress.cpp
  render/renderer.cpp
  render/scene_buffers.cpp
  render/tile_loop.cpp
  render/tile_pool.cpp
)
target_include_directories(luz_engine PUBLIC ${PROJECT_SOURCE_DIR}/host ${PROJECT_SOURCE_DIR}/kernels)
target_link_libraries(luz_engine PUBLIC luz_cl luz_scene luz_image glm::glm Threads::Threads)

# luz bench's standard scenes, embedded under their source-tree names in the API
# (luz::api::bench_scenes, host/api/bench_scenes.cpp).
include(${PROJECT_SOURCE_DIR}/cmake/Embed.cmake)
luz_embed(TARGET luz_bench_scenes SYMBOL luz_bench_scenes BASE ${PROJECT_SOURCE_DIR} PREFIX ""
          FILES tests/scenes/spd/balls_s3.nff tests/scenes/spd/teapot_s3.nff tests/scenes/spd/tetra_s4.nff
                tests/scenes/models/CornellBox-Original.obj tests/scenes/models/CornellBox-Original.mtl)
set_target_properties(luz_bench_scenes PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden)

# luz_api: the C++ API of include/luz/luz.h over the engine, the reference and the verifier: what
# libluz.so (Luz::luz) exports, and what the `luz` command links in itself.
add_library(luz_api OBJECT api/bench.cpp api/bench_scenes.cpp api/crop.cpp api/info.cpp api/render.cpp api/renderer.cpp
            api/scene.cpp api/settings.cpp api/verdict.cpp)
target_include_directories(luz_api PUBLIC ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/host)
target_compile_definitions(luz_api PRIVATE LUZ_VERSION="${PROJECT_VERSION}")
target_link_libraries(luz_api PUBLIC luz_engine luz_verify luz_reference)
set_target_properties(luz_api PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

# libluz.so: the API and everything under it in one shared library whose only exported symbols
# are luz::api's (--exclude-libs keeps the static libraries' symbols inside).
add_library(luz_library SHARED $<TARGET_OBJECTS:luz_api> $<TARGET_OBJECTS:luz_bench_scenes>)
target_include_directories(luz_library PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(luz_library PRIVATE luz_engine luz_verify luz_reference)
target_link_options(luz_library PRIVATE "LINKER:--exclude-libs,ALL")
set_target_properties(luz_library PROPERTIES OUTPUT_NAME luz EXPORT_NAME luz VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
add_library(Luz::luz ALIAS luz_library)

# The `luz` command line tool: build/luz.
add_executable(luz
  cli/background_build.cpp
  cli/bench_command.cpp
  cli/crop.cpp
  cli/devices_command.cpp
  cli/first_render.cpp
  cli/info_command.cpp
  cli/interrupt.cpp
  cli/leave_on_interrupt.cpp
  cli/main.cpp
  cli/render_command.cpp
  cli/scene_options.cpp
  cli/stdout_image.cpp
  cli/verify_command.cpp
  mpi/launch.cpp
  $<TARGET_OBJECTS:luz_api>
  $<TARGET_OBJECTS:luz_bench_scenes>
)
target_include_directories(luz PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(luz PRIVATE luz_engine luz_reference luz_verify nlohmann_json::nlohmann_json CLI11::CLI11)
# The MPI render (mpi/render.h): rank 0's coordinator and the workers, over luz_engine.
if(LUZ_WITH_MPI)
  add_library(luz_mpi STATIC mpi/coordinator.cpp mpi/session.cpp mpi/worker.cpp)
  target_include_directories(luz_mpi PUBLIC ${PROJECT_SOURCE_DIR}/host)
  target_link_libraries(luz_mpi PUBLIC luz_engine MPI::MPI_CXX PRIVATE nlohmann_json::nlohmann_json)
  target_link_libraries(luz PRIVATE luz_mpi)
  target_compile_definitions(luz PRIVATE LUZ_WITH_MPI)
endif()
set_target_properties(luz PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# The universal kernel built into the binary cache (LUZ_CACHE_DIR, else ~/.cache/luz, and
# PoCL's own) each time luz is built: a few seconds when the kernels changed, milliseconds
# otherwise. The first render of a new feature set then renders with it at once while its own
# kernels build in the background (host/cli/background_build.h). Without an OpenCL device the
# build goes on, and the first render of each feature set waits for its kernels instead.
option(LUZ_WARM_KERNEL_CACHE "Build the universal kernel into the binary cache after building luz" ON)
if(LUZ_WARM_KERNEL_CACHE)
  add_custom_command(TARGET luz POST_BUILD
    COMMAND sh -c "\"$0\" render --universal --width 8 --height 8 -o /dev/null --quiet || echo 'luz: no universal \
kernel cached (no OpenCL device?): the first render of each new feature set will wait for its kernels' >&2" $<TARGET_FILE:luz>
    COMMENT "Building the universal kernel into the binary cache"
    VERBATIM)
endif()

# luz_verify: what `luz verify` and the cross-check tests judge kernel images by: the fragility
# probe (which samples float rounding may legitimately change), on top of the reference.
add_library(luz_verify STATIC verify/fragility.cpp verify/judge.cpp)
target_include_directories(luz_verify PUBLIC ${PROJECT_SOURCE_DIR}/host ${PROJECT_SOURCE_DIR} PRIVATE ${PROJECT_SOURCE_DIR}/reference)
target_link_libraries(luz_verify PUBLIC luz_reference luz_scene)
