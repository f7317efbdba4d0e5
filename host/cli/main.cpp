// The `luz` command. Errors end in one line on stderr and an exit code: 1 for the user's
// (bad input or options), 2 for everything else (OpenCL failures, bugs).
#include "cli/commands.h"
#include "cli/engine_errors.h"

#include "luz/luz.h"

#include "cl/error.h"
#include "util/error.h"

#include <iostream>

namespace luz::cli {
int& exit_code() {
    static int code = 0;
    return code;
}
std::vector<std::string>& command_line() {
    static std::vector<std::string> args;
    return args;
}
}  // namespace luz::cli

namespace {

// A parse error's line, the option first: CLI11 says "The following argument was not expected:
// --colour red" for an unknown option; its other messages already start with the option.
std::string parse_error_line(const CLI::ParseError& e) {
    const std::string what = e.what();
    const auto colon = what.find(": ");
    if (!dynamic_cast<const CLI::ExtrasError*>(&e) || colon == std::string::npos) return what;
    const std::string rest = what.substr(colon + 2);
    const std::string first = rest.substr(0, rest.find(' '));
    return first + (first.rfind('-', 0) == 0 ? ": unknown option" : ": unexpected argument");
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{
        "luz: an OpenCL Whitted ray tracer (the illumination models of the seed, checked against a double-precision "
        "reference)"};
    app.require_subcommand(1);
    app.set_version_flag("--version", "luz " + luz::api::version());  // the library's, which the CMake project sets
    luz::cli::add_render_command(app);
    luz::cli::add_info_command(app);
    luz::cli::add_devices_command(app);
    luz::cli::add_verify_command(app);
    luz::cli::add_bench_command(app);
    // After the commands, which would inherit it.
    app.footer(
        "\nFirst steps:\n"
        "  luz devices                  the OpenCL devices (a CPU through PoCL is one)\n"
        "  luz render -o out.png        the embedded default scene, 640x480\n"
        "  luz render scene.json --width 320 --height 240 --samples 2 -o out.exr\n"
        "  luz verify scene.json        the kernels against the double-precision reference\n"
        "  luz COMMAND --help           a command's options\n"
        "Exit codes: 0 success, 1 bad input or options (the message names the file, line or option), 2 an "
        "internal error (OpenCL), 3 verify over its thresholds, 130 interrupted.");
    luz::cli::command_line().assign(argv + 1, argv + argc);
    try {
        // CLI11 says only "A subcommand is required" for a misspelt one: name it.
        const std::string first = argc > 1 ? argv[1] : "";
        std::string names;
        bool known = false;
        for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
            names += (names.empty() ? "" : ", ") + sub->get_name();
            known = known || sub->get_name() == first;
        }
        if (!first.empty() && first[0] != '-' && !known)
            throw CLI::ParseError("unknown command '" + first + "': expected one of " + names,
                                  CLI::ExitCodes::ExtrasError);
        luz::cli::engine_errors([&] { app.parse(argc, argv); });
        return luz::cli::exit_code();
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::cerr << "luz: " << parse_error_line(e) << " (see luz --help)\n";
        return 1;
    } catch (const luz::UserError& e) {
        std::cerr << "luz: " << e.what() << '\n';
        return 1;
    } catch (const luz::ClBuildError& e) {
        std::cerr << "luz: " << e.what() << '\n';
        return 2;
    } catch (const luz::api::Error& e) {  // one of the API's own (nothing nested)
        std::cerr << "luz: " << (e.user() ? "" : "internal error: ") << e.what() << '\n';
        return e.user() ? 1 : 2;
    } catch (const std::exception& e) {
        std::cerr << "luz: internal error: " << e.what() << '\n';
        return 2;
    }
}
