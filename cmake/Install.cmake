# `cmake --install build --prefix P`: bin/luz, lib/libluz.so (Luz::luz), lib/luz/libluz_oiio.so
# (the OpenImageIO module, loaded on first use), include/luz/, and the CMake package
# lib/cmake/Luz (find_package(Luz) -> Luz::luz). The tree is relocatable: every run path is
# relative to $ORIGIN, so the prefix may be moved or copied as a whole.
include(CMakePackageConfigHelpers)

set(LUZ_MODULE_DIR "${CMAKE_INSTALL_LIBDIR}/luz")
# bin/luz and lib/libluz.so each dlopen the module by name, which searches the caller's run path.
file(RELATIVE_PATH luz_bin_to_module "/prefix/${CMAKE_INSTALL_BINDIR}" "/prefix/${LUZ_MODULE_DIR}")
file(RELATIVE_PATH luz_lib_to_module "/prefix/${CMAKE_INSTALL_LIBDIR}" "/prefix/${LUZ_MODULE_DIR}")
set_target_properties(luz PROPERTIES INSTALL_RPATH "$ORIGIN/${luz_bin_to_module}")
set_target_properties(luz_library PROPERTIES INSTALL_RPATH "$ORIGIN/${luz_lib_to_module}")

install(TARGETS luz RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS luz_oiio LIBRARY DESTINATION ${LUZ_MODULE_DIR})
install(TARGETS luz_library EXPORT LuzTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/luz DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

set(LUZ_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/Luz")
install(EXPORT LuzTargets NAMESPACE Luz:: DESTINATION ${LUZ_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/LuzConfig.cmake.in ${PROJECT_BINARY_DIR}/LuzConfig.cmake
                              INSTALL_DESTINATION ${LUZ_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/LuzConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/LuzConfig.cmake ${PROJECT_BINARY_DIR}/LuzConfigVersion.cmake DESTINATION ${LUZ_CMAKE_DIR})
