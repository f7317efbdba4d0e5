# The `luz` command line as a user and scripts meet it (../shared/CLI.md): subcommands, the
# --stats JSON, exit codes and their one-line messages, a broken kernel's build log, Ctrl-C
# mid-render and during a cold kernel build, output images (--alpha's coverage too), the first render of a
# feature set, the help a new user meets first.
luz_add_test(test_cli SOURCES test_cli.cpp test_first_render.cpp test_interrupt.cpp test_interrupt_build.cpp
             test_output_image.cpp test_cli_habits.cpp test_alpha.cpp test_bench.cpp test_driver_settings.cpp
             test_concurrent_build.cpp test_help.cpp terminal_process.cpp LIBS luz_test_util)
target_compile_definitions(test_cli PRIVATE LUZ_BINARY="$<TARGET_FILE:luz>")
add_dependencies(test_cli luz)
