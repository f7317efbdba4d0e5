# Reference-renderer tests (analytic scenes, intersection, the ray tree, SPD ray statistics).
luz_add_test(test_reference
  SOURCES
    test_lighting.cpp
    test_refraction.cpp
    test_shadows.cpp
    test_transparency.cpp
    test_mesh_shading.cpp
    test_textures.cpp
    test_intersection.cpp
    test_camera.cpp
    test_spd.cpp
    test_precision.cpp
    test_gallery.cpp
    test_obj_framing.cpp
    test_instances.cpp
  LIBS luz_reference luz_image)
