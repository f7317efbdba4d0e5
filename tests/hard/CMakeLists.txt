# The hard numerical cases, each a named test run on the kernels (PoCL in CI) and the reference:
# grazing light and view, self-intersection across scales, watertightness, extreme spheres,
# refraction at the critical angle and in nested media, degenerate input, NaN and Inf rays.
# Every ctest entry is labelled `hard`.
luz_add_test(test_hard
  SOURCES
    test_self_intersection.cpp
    test_ground_spheres.cpp
    test_ground_polygons.cpp
    test_geometry_cases.cpp
    test_shading_cases.cpp
    test_normals_winding.cpp
    test_terminator.cpp
    ../crosscheck/stage_scenes.cpp
    ../../bench/report/scaled_scenes.cpp
  LIBS luz_test_util)
target_include_directories(test_hard PRIVATE ${PROJECT_SOURCE_DIR}/kernels ${PROJECT_SOURCE_DIR}/bench)
