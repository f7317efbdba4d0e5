luz_add_test(test_scene
  SOURCES
    test_features.cpp
    test_lexing.cpp
    test_geometry.cpp
    test_smooth_normals.cpp
    test_polygon.cpp
    test_transform.cpp
    test_nff.cpp
    test_json.cpp
    test_obj.cpp
    test_validate.cpp
    test_files.cpp
    test_obj_cache.cpp
    test_instances.cpp
  LIBS luz_scene)
