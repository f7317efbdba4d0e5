luz_add_test(test_scene SOURCES test_features.cpp LIBS luz_scene)
