# Shared helpers of the cross-check and hard-case tests: the test device and settings, the stage
# kernels over host arrays, image comparison with failure images, the scene catalogue, ray
# generators and the derived float error bounds.
add_library(luz_test_util STATIC
  device.cpp
  stages.cpp
  image_check.cpp
  scenes.cpp

  reference_samples.cpp
  crosscheck.cpp
  catalogue_agreement.cpp
  bounds.cpp
  rays.cpp
  mutations.cpp
  luz_cli.cpp
)
target_include_directories(luz_test_util PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/host ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(luz_test_util PUBLIC luz_verify luz_engine luz_reference luz_image GTest::gtest)
target_compile_definitions(luz_test_util PUBLIC
  LUZ_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  LUZ_TEST_OUTPUT_DIR="${LUZ_TEST_OUTPUT_DIR}")
