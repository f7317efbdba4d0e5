# libFuzzer targets for the three scene readers (LUZ_FUZZ=ON, clang only). Build and run them
# with scripts/run-fuzzers.sh, which configures its own build directory:
#   cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DLUZ_FUZZ=ON -DLUZ_BUILD_TESTS=OFF -DLUZ_BUILD_BENCH=OFF
# host/scene/CMakeLists.txt instruments luz_scene (-fsanitize=fuzzer-no-link,address,undefined)
# when LUZ_FUZZ is on; the targets here add the fuzzing runtime and its main().
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "LUZ_FUZZ=ON needs clang (libFuzzer): configure a separate build directory with "
                      "-DCMAKE_CXX_COMPILER=clang++ (see scripts/run-fuzzers.sh)")
endif()

foreach(reader nff obj json)
  add_executable(fuzz_${reader} fuzz_${reader}.cpp)
  target_link_libraries(fuzz_${reader} PRIVATE luz_scene)
  target_include_directories(fuzz_${reader} PRIVATE ${PROJECT_SOURCE_DIR}/host)
  target_compile_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
  target_link_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
