// What the OpenCL layer's tests share: environment variables set for one test, a fresh output
// folder per test, the test kernel table, and the device the tests run on.
#pragma once

#include "cl/context.h"
#include "cl/kernel_source.h"
#include "util/test_dir.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

extern const luz::EmbeddedFile luz_test_cl_kernels[];
extern const unsigned luz_test_cl_kernels_count;

namespace luz::test {

// Sets (or, with nullopt, unsets) an environment variable until the end of the scope.
class ScopedEnv {
public:
    ScopedEnv(const char* name, std::optional<std::string> value) : name_(name) {
        if (const char* old = std::getenv(name)) old_ = old;
        if (value)
            ::setenv(name, value->c_str(), 1);
        else
            ::unsetenv(name);
    }
    ~ScopedEnv() {
        if (old_)
            ::setenv(name_.c_str(), old_->c_str(), 1);
        else
            ::unsetenv(name_.c_str());
    }
    ScopedEnv(const ScopedEnv&) = delete;
    ScopedEnv& operator=(const ScopedEnv&) = delete;

private:
    std::string name_;
    std::optional<std::string> old_;
};

// LUZ_TEST_OUTPUT_DIR/cl/<suite>.<test>[.<tag>], empty.
inline std::filesystem::path fresh_output_dir(const std::string& tag = "") { return own_test_dir("cl", true, tag); }

inline std::string read_file(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    EXPECT_TRUE(in.is_open()) << path;
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline void write_file(const std::filesystem::path& path, const std::string& text) {
    std::filesystem::create_directories(path.parent_path());
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << text;
    ASSERT_TRUE(out.good()) << path;
}

// The 1-based line of the first line of text that contains marker (0 when none does).
inline unsigned line_of(const std::string& text, const std::string& marker) {
    unsigned line = 1;
    for (std::size_t at = 0; at < text.size(); ++line) {
        const std::size_t eol = std::min(text.find('\n', at), text.size());
        if (text.substr(at, eol - at).find(marker) != std::string::npos) return line;
        at = eol + 1;
    }
    return 0;
}

// The test kernels (kernels/test/...) in front of the real ones (kernels/...).
inline const std::vector<EmbeddedFile>& test_kernel_table() {
    static const std::vector<EmbeddedFile> table = [] {
        std::vector<EmbeddedFile> t(luz_test_cl_kernels, luz_test_cl_kernels + luz_test_cl_kernels_count);
        const std::span<const EmbeddedFile> real = embedded_kernels();
        t.insert(t.end(), real.begin(), real.end());
        return t;
    }();
    return table;
}
inline KernelFiles test_kernel_files() { return KernelFiles::embedded(test_kernel_table()); }

// The device the tests run on: the default choice (LUZ_DEVICE may move it), PoCL in CI.
inline Context test_context() { return Context(choose_device("")); }

}  // namespace luz::test
