# luz_scene: the Scene model, validation and feature analysis here; each format's reader in a
# folder of its own (json/, nff/, obj/ with MTL).
add_library(luz_scene STATIC
  features.cpp
  # shared helpers
  lexing.cpp
  line_scanner.cpp
  text_file.cpp
  geometry.cpp
  smooth_normals.cpp
  polygon.cpp
  transform.cpp
  instances.cpp
  image_texture.cpp
  # native JSON (json/)
  json/json_reader.cpp
  json/json_scene.cpp
  json/json_objects.cpp
  # NFF (nff/)
  nff/nff_tokens.cpp
  nff/nff_scene.cpp
  # OBJ/MTL (obj/; obj_cache: the OBJ imports JSON scenes share)
  obj/obj_cache.cpp
  obj/tinyobj_impl.cpp
  obj/obj_scan.cpp
  obj/mtl_scan.cpp
  obj/mtl_material.cpp
  obj/obj_import.cpp
  obj/obj_framing.cpp
  obj/obj_scene.cpp
  # every format
  load.cpp
  validate.cpp
  spd_profile.cpp
  describe.cpp
  $<TARGET_OBJECTS:luz_embedded_scenes>
)
target_include_directories(luz_scene PUBLIC ${PROJECT_SOURCE_DIR}/host ${PROJECT_SOURCE_DIR})
# tinyobjloader is compiled from its header (obj/tinyobj_impl.cpp), in double precision; only its
# include directory is taken from the package.
target_compile_definitions(luz_scene PRIVATE TINYOBJLOADER_USE_DOUBLE)
target_include_directories(luz_scene SYSTEM PRIVATE $<TARGET_PROPERTY:tinyobjloader::tinyobjloader,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(luz_scene PUBLIC glm::glm Threads::Threads PRIVATE nlohmann_json::nlohmann_json luz_image)
if(LUZ_FUZZ)
  # Coverage instrumentation for libFuzzer and the sanitizers, in the code the fuzzers drive
  # (fuzz/CMakeLists.txt links the fuzzing runtime into the targets).
  target_compile_options(luz_scene PRIVATE -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all)
endif()
