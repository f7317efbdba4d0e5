// The mutations' text edits (tests/util/mutations.h) without a device: each one's line is in its
// kernel file exactly once, and it is still found when the kernels are reformatted
// (scripts/format.sh may re-space a statement or break it over lines), while text that is not
// there, or there twice, is refused by name.
#include "util/mutations.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace luz {
namespace {

using ::testing::HasSubstr;

std::string kernel_text(const std::string& file) {
    std::ifstream in(std::filesystem::path(LUZ_SOURCE_DIR) / "kernels" / file, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

class MutationText : public ::testing::TestWithParam<test::Mutation> {};

TEST_P(MutationText, AppliesToItsKernelFileOnce) {
    const test::Mutation& m = GetParam();
    const std::string before = kernel_text(m.file);
    ASSERT_FALSE(before.empty()) << "kernels/" << m.file;
    const std::string after = test::apply_mutation(before, m);
    EXPECT_NE(after, before);
    EXPECT_NE(after.find(m.to), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(Mutations, MutationText, ::testing::ValuesIn(test::mutations()),
                         [](const auto& info) { return info.param.name; });

test::Mutation attenuation() { return test::mutation("attenuation"); }  // "a.z * d * d;" -> "a.z * d;"

TEST(MutationMatch, FindsTheStatementReSpacedAndBrokenOverLines) {
    const std::string text = "    real k = a.x + a.y * d +\n             a.z *  d\n\t* d;  // quadratic\n";
    EXPECT_EQ(test::apply_mutation(text, attenuation()),
              "    real k = a.x + a.y * d +\n             a.z * d;  // quadratic\n");
}

TEST(MutationMatch, RefusesTextThatIsMissingOrTwice) {
    for (const std::string text : {std::string("real k = a.z * d;\n"), std::string("a.z * d * d; a.z*d*d;\n")}) {
        try {
            test::apply_mutation(text, attenuation());
            ADD_FAILURE() << "applied to: " << text;
        } catch (const std::runtime_error& e) {
            EXPECT_THAT(e.what(), HasSubstr("attenuation"));
            EXPECT_THAT(e.what(), HasSubstr("kernels/shade/lighting.h exactly once"));
        }
    }
}

}  // namespace
}  // namespace luz
