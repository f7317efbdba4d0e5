#include "util/luz_cli.h"

#include "util/scenes.h"
#include "util/test_dir.h"

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace luz::test {

namespace {

std::string slurp(const std::filesystem::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

}  // namespace

std::string quoted(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

std::string quoted_source(const std::string& relative) { return quoted(source_path(relative)); }

LuzRun run_luz(const std::string& binary, const std::string& args, const std::string& env) {
    const std::filesystem::path dir = own_test_dir("cli", false);
    const std::string cache = std::string(LUZ_TEST_OUTPUT_DIR) + "/kernel-cache";
    // No background kernel builds (they would outlive the test), unless `env` asks for them.
    const std::string cmd = "cd " + quoted(dir.string()) + " && env LUZ_CACHE_DIR=" + quoted(cache) +
                            " LUZ_WAIT_FOR_KERNELS=1 " + env + " " + quoted(binary) + " " + args +
                            " > out.txt 2> err.txt";
    const int status = std::system(cmd.c_str());
    LuzRun r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(dir / "out.txt");
    r.err = slurp(dir / "err.txt");
    return r;
}

}  // namespace luz::test
