// Checking the one-line "FILE:LINE: what is wrong" messages of the loaders.
#pragma once

#include "util/error.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

namespace luz::test {

// The message of the UserError `f` throws, or "" (and a test failure) when it throws none.
template <class F>
std::string user_error_of(F&& f) {
    try {
        f();
    } catch (const UserError& e) {
        return e.what();
    }
    ADD_FAILURE() << "expected a UserError";
    return "";
}

// The message starts with `location` ("scene.nff:12: " or "scene.json: /objects/0/radius: "),
// contains `fragment`, and is one line.
#define EXPECT_USER_ERROR(statement, location, fragment)                                \
    do {                                                                                \
        const std::string luz_message = ::luz::test::user_error_of([&] { statement; }); \
        EXPECT_THAT(luz_message, ::testing::StartsWith(location));                      \
        EXPECT_THAT(luz_message, ::testing::HasSubstr(fragment));                       \
        EXPECT_EQ(luz_message.find('\n'), std::string::npos) << luz_message;            \
    } while (0)

}  // namespace luz::test
