# `import luz` (python/luz_module.cpp): built when Python's headers and pybind11 are found
# (Debian: python3-dev, pybind11-dev; scripts/install-deps.sh installs them). The module holds the
# API and the engine itself. build/python/luz/ is the package: __init__.py, the extension _luz and a
# copy of the image module beside it (found there: host/image/oiio_codec.cpp), which is also what
# setup.py installs (`pip install --no-build-isolation .`).
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "pybind11 not found: no Python module (Debian: apt-get install pybind11-dev python3-dev)")
  return()
endif()
pybind11_add_module(luz_python MODULE luz_module.cpp $<TARGET_OBJECTS:luz_api> $<TARGET_OBJECTS:luz_bench_scenes>)
target_include_directories(luz_python PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(luz_python PRIVATE luz_engine luz_verify luz_reference)
set(LUZ_PYTHON_DIR ${PROJECT_BINARY_DIR}/python)
# No run path: the image module is found beside the extension, and pip copies the extension as
# it is, so a build-tree path in it would outlive the build folder.
set_target_properties(luz_python PROPERTIES OUTPUT_NAME _luz LIBRARY_OUTPUT_DIRECTORY ${LUZ_PYTHON_DIR}/luz SKIP_BUILD_RPATH ON)
add_custom_command(TARGET luz_python POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different $<TARGET_FILE:luz_oiio> ${LUZ_PYTHON_DIR}/luz/
  COMMENT "The image module beside the Python module")
# The package's __init__.py, copied again whenever it changes (not only when the module relinks).
add_custom_command(OUTPUT ${LUZ_PYTHON_DIR}/luz/__init__.py
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/luz/__init__.py ${LUZ_PYTHON_DIR}/luz/
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/luz/__init__.py
  COMMENT "The package's __init__.py")
add_custom_target(luz_python_package ALL DEPENDS ${LUZ_PYTHON_DIR}/luz/__init__.py)
add_dependencies(luz_python luz_oiio luz_python_package)
set(LUZ_PYTHON_DIR ${LUZ_PYTHON_DIR} PARENT_SCOPE)
