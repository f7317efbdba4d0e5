# `cmake --install` into a temporary prefix, the prefix moved (the tree is relocatable), a
# program built against its CMake package (examples/embed) and run, and the installed luz run
# from another folder writing a format only the OpenImageIO module writes.
add_test(NAME Install.PrefixBuildsAndRunsTheEmbedExample
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}/examples/embed
                 ${CMAKE_COMMAND} ${CMAKE_CXX_COMPILER})
set_tests_properties(Install.PrefixBuildsAndRunsTheEmbedExample PROPERTIES LABELS install TIMEOUT 300)
luz_use_test_costs(PLAIN Install.PrefixBuildsAndRunsTheEmbedExample)
