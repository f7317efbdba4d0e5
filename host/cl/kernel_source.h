// One OpenCL program source from the kernel files: the entry file with its #include "..." lines
// replaced by the files they name. What specialises it travels as build options (-D), so one
// source serves every scene.
//
// Rules (what a C preprocessor with -I kernels/ would do, plus markers for the build log):
// - an include is looked up beside the including file, then under kernels/ (the root);
//   "..": allowed, but never out of kernels/;
// - every file is expanded at most once where it is included unconditionally, and wrapped in a
//   generated guard, so #pragma once semantics hold even for includes inside #if blocks;
// - each inserted fragment starts with `#line 1 "kernels/x/y.h"` and is followed by
//   `#line N "kernels/parent.cl"`, so compiler messages name the right file and line;
// - #pragma once lines become blank lines (clang warns about them in a main file);
// - an include that names no file is an error, unless it sits inside an #if block (then the
//   line is passed through: the compiler reports it if that block is taken);
// - includes inside /* */ comments are left alone; <...> and macro includes are passed through.
// Files come from the table embedded at build time, or from disk when LUZ_KERNEL_DIR names the
// kernels/ folder (relative: to the executable's folder; never the working directory).
#pragma once

#include "util/embedded.h"

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

// The table kernels/CMakeLists.txt embeds (names "kernels/<path>").
extern const luz::EmbeddedFile luz_embedded_kernels[];
extern const unsigned luz_embedded_kernels_count;

namespace luz {

// Where kernel files come from. Names are always "kernels/<path>".
class KernelFiles {
public:
    // The given table (a missing file is an InternalError: the build is broken).
    static KernelFiles embedded(std::span<const EmbeddedFile> table);
    // The files under a kernels/ folder (a missing file is a UserError naming its path).
    static KernelFiles directory(std::filesystem::path kernels_dir);
    // LUZ_KERNEL_DIR when it is set and not empty, else luz_embedded_kernels.
    static KernelFiles from_environment();

    // The file's text, or nothing when there is no such file.
    std::optional<std::string> read(const std::string& name) const;
    // What messages call the file: its path on disk, or its name.
    std::string location(const std::string& name) const;
    bool on_disk() const { return !dir_.empty(); }

private:
    std::span<const EmbeddedFile> table_;
    std::filesystem::path dir_;
};

// The program source for entry (e.g. "kernels/luz.cl"), files from the environment.
std::string assemble_kernel_source(const std::string& entry);
std::string assemble_kernel_source(const std::string& entry, const KernelFiles& files);

// The embedded kernel table as a span.
std::span<const EmbeddedFile> embedded_kernels();

}  // namespace luz
