# luz_scene: the Scene model, its loaders (JSON, NFF, OBJ/MTL), validation and feature analysis.
add_library(luz_scene STATIC
  features.cpp
  $<TARGET_OBJECTS:luz_embedded_scenes>
)
target_include_directories(luz_scene PUBLIC ${PROJECT_SOURCE_DIR}/host ${PROJECT_SOURCE_DIR})
target_link_libraries(luz_scene PUBLIC glm::glm PRIVATE nlohmann_json::nlohmann_json tinyobjloader::tinyobjloader PkgConfig::OIIO)
