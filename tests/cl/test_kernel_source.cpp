// The kernel-source assembler: includes, #line markers, include-once, conditional includes,
// the LUZ_KERNEL_DIR override and the errors.
#include "cl/kernel_source.h"

#include "cl_test_support.h"
#include "util/error.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <map>

using ::testing::HasSubstr;
using ::testing::Not;

namespace luz {
namespace {

// A made-up kernel tree. The strings must outlive the table.
using Files = std::map<std::string, std::string>;

class Tree {
public:
    explicit Tree(Files files) : files_(std::move(files)) {
        for (const auto& [name, text] : files_) table_.push_back({name.c_str(), text.c_str(), text.size()});
    }
    KernelFiles files() const { return KernelFiles::embedded(table_); }

private:
    std::map<std::string, std::string> files_;
    std::vector<EmbeddedFile> table_;
};

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::size_t at = 0;
    while (at < text.size()) {
        const std::size_t eol = std::min(text.find('\n', at), text.size());
        out.push_back(text.substr(at, eol - at));
        at = eol + 1;
    }
    return out;
}

std::size_t count(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
}

// What a compiler would call each line of the assembled source: follows the #line directives
// and returns, for every line of the output that is not a directive the assembler made, the
// (file, line) it claims. This is how the tests check the markers: the claimed place of every
// original line must be where that line really is.
struct Place {
    std::string file;
    unsigned line;
    std::string text;
};
std::vector<Place> claimed_places(const std::string& source) {
    std::vector<Place> places;
    std::string file = "<source>";
    unsigned line = 1;
    for (const std::string& l : lines(source)) {
        if (l.starts_with("#line ")) {
            const std::size_t quote = l.find('"');
            line = static_cast<unsigned>(std::stoul(l.substr(6, quote - 6)));
            file = l.substr(quote + 1, l.rfind('"') - quote - 1);
            continue;
        }
        places.push_back({file, line, l});
        ++line;
    }
    return places;
}

// Every line of every file that reaches the output unchanged is claimed at its true place.
void expect_true_places(const std::string& source, const std::map<std::string, std::string>& files) {
    for (const Place& p : claimed_places(source)) {
        const auto it = files.find(p.file);
        if (it == files.end()) continue;  // the assembler's guards
        const std::vector<std::string> original = lines(it->second);
        ASSERT_GE(p.line, 1u) << p.file;
        if (p.text.starts_with("#ifndef LUZ_ONCE_") || p.text.starts_with("#define LUZ_ONCE_") || p.text == "#endif") {
            if (p.line > original.size() || original[p.line - 1] != p.text) continue;  // the assembler's own
        }
        ASSERT_LE(p.line, original.size()) << p.file << ": " << p.text;
        const std::string& o = original[p.line - 1];
        // Lines the assembler rewrote: includes and #pragma once.
        if (o.find("#include") != std::string::npos || o.find("#pragma once") != std::string::npos) continue;
        EXPECT_EQ(p.text, o) << p.file << ":" << p.line;
    }
}

const std::map<std::string, std::string> basic = {
    {"kernels/main.cl",
     "// main\n"
     "#include \"geom/sphere.h\"\n"
     "#include \"shared/types.h\"\n"
     "__kernel void k(void) { sphere(); }\n"},
    {"kernels/geom/sphere.h",
     "#pragma once\n"
     "#include \"vec.h\"\n"  // beside the includer: kernels/geom/vec.h
     "inline int sphere(void) { return vec() + 1; }\n"},
    {"kernels/geom/vec.h",
     "#pragma once\n"
     "#include \"shared/compat.h\"\n"  // from the root
     "inline int vec(void) { return 2; }\n"},
    {"kernels/shared/types.h",
     "#pragma once\n"
     "#include \"compat.h\"\n"
     "typedef int Types;\n"},
    {"kernels/shared/compat.h",
     "#pragma once\n"
     "#define COMPAT 1\n"},
};

TEST(AssembleKernelSource, ResolvesIncludesAndInlinesEachFileOnce) {
    const Tree tree(basic);
    const std::string s = assemble_kernel_source("kernels/main.cl", tree.files());
    EXPECT_EQ(count(s, "inline int sphere(void)"), 1u);
    EXPECT_EQ(count(s, "inline int vec(void)"), 1u);
    EXPECT_EQ(count(s, "typedef int Types;"), 1u);
    EXPECT_EQ(count(s, "#define COMPAT 1"), 1u);  // included by vec.h and by types.h
    EXPECT_EQ(count(s, "#include \""), 1u);       // only the commented-out repeat remains
    EXPECT_THAT(s, HasSubstr("// #include \"compat.h\" (already included)"));
    EXPECT_EQ(count(s, "#pragma once"), 0u);
    // Dependencies come before their users.
    EXPECT_LT(s.find("#define COMPAT 1"), s.find("inline int vec(void)"));
    EXPECT_LT(s.find("inline int vec(void)"), s.find("inline int sphere(void)"));
    EXPECT_LT(s.find("inline int sphere(void)"), s.find("__kernel void k"));
}

TEST(AssembleKernelSource, LineMarkersNameTheRightFileAndLine) {
    const Tree tree(basic);
    const std::string s = assemble_kernel_source("kernels/main.cl", tree.files());
    ASSERT_TRUE(s.starts_with("#line 1 \"kernels/main.cl\"\n")) << s;
    EXPECT_THAT(s, HasSubstr("#line 1 \"kernels/geom/sphere.h\"\n"));
    EXPECT_THAT(s, HasSubstr("#line 1 \"kernels/geom/vec.h\"\n"));
    EXPECT_THAT(s, HasSubstr("#line 1 \"kernels/shared/compat.h\"\n"));
    // After sphere.h (included on line 2 of main.cl) the text continues at main.cl line 3.
    EXPECT_THAT(s, HasSubstr("#endif\n#line 3 \"kernels/main.cl\"\n#ifndef LUZ_ONCE_kernels_shared_types_h"));
    expect_true_places(s, basic);
    // And the kernel line in particular.
    for (const Place& p : claimed_places(s))
        if (p.text.starts_with("__kernel")) {
            EXPECT_EQ(p.file + ":" + std::to_string(p.line), "kernels/main.cl:4");
        }
}

TEST(AssembleKernelSource, ParentRelativeAndDotPaths) {
    const std::map<std::string, std::string> files = {
        {"kernels/stages/a.cl", "#include \"../geom/b.h\"\n#include \"./c.h\"\nA\n"},
        {"kernels/geom/b.h", "B\n"},
        {"kernels/stages/c.h", "C\n"},
    };
    const Tree tree(files);
    const std::string s = assemble_kernel_source("kernels/stages/a.cl", tree.files());
    EXPECT_THAT(s, HasSubstr("#line 1 \"kernels/geom/b.h\"\nB\n"));
    EXPECT_THAT(s, HasSubstr("#line 1 \"kernels/stages/c.h\"\nC\n"));
    expect_true_places(s, files);
}

TEST(AssembleKernelSource, BesideTheIncluderWinsOverTheRoot) {
    const std::map<std::string, std::string> files = {
        {"kernels/main.cl", "#include \"geom/x.h\"\n"},
        {"kernels/geom/x.h", "#include \"y.h\"\n"},
        {"kernels/geom/y.h", "BESIDE\n"},
        {"kernels/y.h", "ROOT\n"},
    };
    const Tree tree(files);
    const std::string s = assemble_kernel_source("kernels/main.cl", tree.files());
    EXPECT_THAT(s, HasSubstr("BESIDE"));
    EXPECT_THAT(s, Not(HasSubstr("ROOT")));
}

TEST(AssembleKernelSource, IncludeCyclesEnd) {
    const std::map<std::string, std::string> files = {
        {"kernels/a.cl", "#include \"b.h\"\nA\n"},
        {"kernels/b.h", "#include \"c.h\"\nB\n"},
        {"kernels/c.h", "#include \"b.h\"\n#include \"a.cl\"\nC\n"},
    };
    const Tree tree(files);
    const std::string s = assemble_kernel_source("kernels/a.cl", tree.files());
    EXPECT_EQ(count(s, "\nA\n"), 1u);
    EXPECT_EQ(count(s, "\nB\n"), 1u);
    EXPECT_EQ(count(s, "\nC\n"), 1u);
}

// A file first included inside an #if block may be hidden there, so a later include must bring
// it again; the generated guard keeps it from being defined twice when the block is taken.
TEST(AssembleKernelSource, ConditionalIncludeIsGuardedAndRepeatedWhereItCouldBeHidden) {
    const std::map<std::string, std::string> files = {
        {"kernels/main.cl",
         "#ifdef LUZ_CONES\n"
         "#include \"cone.h\"\n"
         "#endif\n"
         "#include \"cone.h\"\n"
         "#include \"cone.h\"\n"
         "MAIN\n"},
        {"kernels/cone.h", "#pragma once\nCONE\n"},
    };
    const Tree tree(files);
    const std::string s = assemble_kernel_source("kernels/main.cl", tree.files());
    EXPECT_EQ(count(s, "\nCONE\n"), 2u);  // inside the #ifdef, and at the first unconditional include
    EXPECT_EQ(count(s, "#ifndef LUZ_ONCE_kernels_cone_h\n#define LUZ_ONCE_kernels_cone_h\n"), 2u);
    EXPECT_EQ(count(s, "// #include \"cone.h\" (already included)"), 1u);
    expect_true_places(s, files);
}

TEST(AssembleKernelSource, MissingConditionalIncludeIsLeftToTheCompiler) {
    // compat.h's host branch includes host_vector.h, which is not embedded.
    const std::map<std::string, std::string> files = {
        {"kernels/main.cl",
         "#ifndef __OPENCL_VERSION__\n"
         "#include \"host_only.h\"\n"
         "#include <cmath>\n"
         "#endif\n"
         "MAIN\n"},
    };
    const Tree tree(files);
    const std::string s = assemble_kernel_source("kernels/main.cl", tree.files());
    EXPECT_THAT(s, HasSubstr("#ifndef __OPENCL_VERSION__\n#include \"host_only.h\"\n#include <cmath>\n#endif\nMAIN\n"));
}

TEST(AssembleKernelSource, IncludesInBlockCommentsAreLeftAlone) {
    const std::map<std::string, std::string> files = {
        {"kernels/main.cl",
         "/* a comment that shows how:\n"
         "#include \"nowhere.h\"\n"
         "*/ int x; /* one-line */\n"
         "#include \"real.h\"\n"
         "const char* s = \"/*\";\n"
         "#include \"real2.h\"\n"},
        {"kernels/real.h", "REAL\n"},
        {"kernels/real2.h", "REAL2\n"},
    };
    const Tree tree(files);
    const std::string s = assemble_kernel_source("kernels/main.cl", tree.files());
    EXPECT_THAT(s, HasSubstr("#include \"nowhere.h\"\n"));
    EXPECT_THAT(s, HasSubstr("\nREAL\n"));
    EXPECT_THAT(s, HasSubstr("\nREAL2\n"));
}

// The include line is replaced; a block comment it opened would vanish with it and turn the
// comment's text into code.
TEST(AssembleKernelSource, BlockCommentOpenedOnAnIncludeLineIsRefused) {
    const Files files = {{"kernels/main.cl", "#include \"a.h\" /* starts here\n   and goes on */\n"},
                         {"kernels/a.h", "A\n"}};
    const Tree tree(files);
    try {
        assemble_kernel_source("kernels/main.cl", tree.files());
        ADD_FAILURE() << "no throw";
    } catch (const InternalError& e) {
        EXPECT_THAT(e.what(), HasSubstr("kernels/main.cl:1: a block comment opens on an #include line"));
    }
    // Closed on the same line, it is harmless.
    const Tree closed(Files{{"kernels/main.cl", "#include \"a.h\" /* fine */\nMAIN\n"}, {"kernels/a.h", "A\n"}});
    EXPECT_THAT(assemble_kernel_source("kernels/main.cl", closed.files()), HasSubstr("\nA\n"));
}

TEST(AssembleKernelSource, SpacingAndTrailingCommentsInDirectives) {
    const std::map<std::string, std::string> files = {
        {"kernels/main.cl", "  #  include   \"a.h\"  // why\n#pragma once // me too\n#include\"b.h\"\nEND"},
        {"kernels/a.h", "A\n"},
        {"kernels/b.h", "B"},  // no final newline
    };
    const Tree tree(files);
    const std::string s = assemble_kernel_source("kernels/main.cl", tree.files());
    EXPECT_THAT(s, HasSubstr("#line 1 \"kernels/a.h\"\nA\n"));
    EXPECT_THAT(s, HasSubstr("#line 1 \"kernels/b.h\"\nB\n#endif\n#line 4 \"kernels/main.cl\"\nEND\n"));
    EXPECT_THAT(s, Not(HasSubstr("#pragma once")));
}

UserError user_error(const std::string& entry, const KernelFiles& files) {
    try {
        assemble_kernel_source(entry, files);
    } catch (const UserError& e) {
        return e;
    }
    ADD_FAILURE() << "no UserError";
    return UserError("");
}

InternalError internal_error(const std::string& entry, const KernelFiles& files) {
    try {
        assemble_kernel_source(entry, files);
    } catch (const UserError& e) {
        ADD_FAILURE() << "UserError where an InternalError was expected: " << e.what();
    } catch (const InternalError& e) {
        return e;
    }
    ADD_FAILURE() << "no InternalError";
    return InternalError("");
}

TEST(AssembleKernelSource, MissingEmbeddedIncludeIsAnInternalErrorNamingFileAndLine) {
    const Tree tree(Files{{"kernels/main.cl", "// one\n#include \"geom/gone.h\"\n"}});
    const InternalError e = internal_error("kernels/main.cl", tree.files());
    EXPECT_THAT(e.what(), HasSubstr("kernels/main.cl:2: #include \"geom/gone.h\": no such kernel file"));
    EXPECT_THAT(e.what(), HasSubstr("kernels/geom/gone.h"));
}

TEST(AssembleKernelSource, MissingEntryIsAnInternalError) {
    const Tree tree(Files{{"kernels/main.cl", "x\n"}});
    EXPECT_THAT(internal_error("kernels/other.cl", tree.files()).what(), HasSubstr("kernels/other.cl"));
    EXPECT_THAT(internal_error("render.cl", tree.files()).what(), HasSubstr("not a path under kernels/"));
}

TEST(AssembleKernelSource, IncludesCannotLeaveTheKernelFolder) {
    const Tree tree(
        Files{{"kernels/main.cl", "#include \"../../etc/passwd\"\n"}, {"kernels/x.cl", "#include \"/etc/passwd\"\n"}});
    EXPECT_THAT(internal_error("kernels/main.cl", tree.files()).what(), HasSubstr("kernels/main.cl:1:"));
    EXPECT_THAT(internal_error("kernels/x.cl", tree.files()).what(), HasSubstr("kernels/x.cl:1:"));
}

// LUZ_KERNEL_DIR: the files come from a folder, and the markers still say kernels/...
class KernelDir : public ::testing::Test {
protected:
    void SetUp() override {
        root_ = test::fresh_output_dir() / "kernels";
        test::write_file(root_ / "main.cl", "#include \"geom/a.h\"\nMAIN_ON_DISK\n");
        test::write_file(root_ / "geom/a.h", "#pragma once\nA_ON_DISK\n");
    }
    std::filesystem::path root_;
};

TEST_F(KernelDir, EnvironmentVariableLoadsFromDisk) {
    test::ScopedEnv env("LUZ_KERNEL_DIR", root_.string());
    const std::string s = assemble_kernel_source("kernels/main.cl");
    EXPECT_EQ(s,
              "#line 1 \"kernels/main.cl\"\n"
              "#ifndef LUZ_ONCE_kernels_geom_a_h\n#define LUZ_ONCE_kernels_geom_a_h\n"
              "#line 1 \"kernels/geom/a.h\"\n\nA_ON_DISK\n#endif\n#line 2 \"kernels/main.cl\"\nMAIN_ON_DISK\n");
    EXPECT_TRUE(KernelFiles::from_environment().on_disk());
}

TEST_F(KernelDir, WithoutTheVariableTheEmbeddedTableIsUsed) {
    test::ScopedEnv env("LUZ_KERNEL_DIR", std::nullopt);
    EXPECT_FALSE(KernelFiles::from_environment().on_disk());
    // main.cl exists only on disk.
    EXPECT_THROW(assemble_kernel_source("kernels/main.cl"), InternalError);
}

TEST_F(KernelDir, EditsOnDiskAreSeenAtOnce) {
    test::ScopedEnv env("LUZ_KERNEL_DIR", root_.string());
    test::write_file(root_ / "geom/a.h", "A_EDITED\n");
    EXPECT_THAT(assemble_kernel_source("kernels/main.cl"), HasSubstr("A_EDITED"));
}

TEST_F(KernelDir, MissingIncludeIsAUserErrorNamingThePath) {
    test::write_file(root_ / "bad.cl", "\n\n#include \"geom/missing.h\"\n");
    test::ScopedEnv env("LUZ_KERNEL_DIR", root_.string());
    try {
        assemble_kernel_source("kernels/bad.cl");
        ADD_FAILURE() << "no throw";
    } catch (const UserError& e) {
        const std::string what = e.what();
        EXPECT_THAT(what,
                    HasSubstr((root_ / "bad.cl").string() + ":3: #include \"geom/missing.h\": no such kernel file"));
        EXPECT_THAT(what, HasSubstr((root_ / "geom/missing.h").string()));
        EXPECT_EQ(what.find('\n'), std::string::npos);
    }
}

TEST_F(KernelDir, MissingEntryIsAUserErrorNamingThePath) {
    const UserError e = user_error("kernels/none.cl", KernelFiles::directory(root_));
    EXPECT_THAT(e.what(), HasSubstr((root_ / "none.cl").string()));
}

// A relative LUZ_KERNEL_DIR is taken from the executable's folder, never the working directory.
TEST_F(KernelDir, RelativeFolderIsResolvedFromTheExecutable) {
    const std::filesystem::path exe_dir = std::filesystem::read_symlink("/proc/self/exe").parent_path();
    const std::filesystem::path relative = std::filesystem::relative(root_, exe_dir);
    ASSERT_TRUE(relative.is_relative());
    // A working directory where that relative path leads nowhere.
    const std::filesystem::path elsewhere = test::fresh_output_dir("elsewhere");
    const std::filesystem::path old_cwd = std::filesystem::current_path();
    std::filesystem::current_path(elsewhere);
    std::string s;
    EXPECT_NO_THROW({
        test::ScopedEnv env("LUZ_KERNEL_DIR", relative.string());
        s = assemble_kernel_source("kernels/main.cl");
    });
    std::filesystem::current_path(old_cwd);
    EXPECT_THAT(s, HasSubstr("MAIN_ON_DISK"));
}

TEST_F(KernelDir, SameSourceAsEmbeddedForTheSameFiles) {
    // The assembled text does not depend on where the files came from (so the cache key
    // does not either).
    const std::string main = test::read_file(root_ / "main.cl");
    const std::string a = test::read_file(root_ / "geom/a.h");
    const Tree tree(Files{{"kernels/main.cl", main}, {"kernels/geom/a.h", a}});
    EXPECT_EQ(assemble_kernel_source("kernels/main.cl", KernelFiles::directory(root_)),
              assemble_kernel_source("kernels/main.cl", tree.files()));
}

}  // namespace
}  // namespace luz
