add_subdirectory(scene)
add_subdirectory(cl)

# luz_image: films written and read through OpenImageIO, and image metrics.
add_library(luz_image STATIC image/image_io.cpp)
target_include_directories(luz_image PUBLIC ${PROJECT_SOURCE_DIR}/host)
target_link_libraries(luz_image PRIVATE PkgConfig::OIIO)
