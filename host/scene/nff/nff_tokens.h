// NFF as a stream of white-space separated tokens with their line numbers (the SPD writes a
// cone on one line although the specification shows three). '#' starts a comment that runs
// to the end of the line, wherever it appears.
#pragma once

#include <optional>
#include <string_view>

namespace luz {

struct NffToken {
    std::string_view text;
    int line = 0;
};

class NffTokens {
public:
    explicit NffTokens(std::string_view text) : text_(text) {}

    std::optional<NffToken> next();
    std::optional<NffToken> peek();
    int last_line() const { return last_; }  // line of the last token next() returned
    std::size_t bytes_left() const { return text_.size() - pos_; }

private:
    std::optional<NffToken> scan();

    std::string_view text_;
    std::size_t pos_ = 0;
    int line_ = 1;  // line at pos_
    int last_ = 1;
    bool has_peek_ = false;
    std::optional<NffToken> peeked_;
};

}  // namespace luz
