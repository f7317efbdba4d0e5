#include "scene/nff/nff_tokens.h"

namespace luz {

namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f'; }

}  // namespace

std::optional<NffToken> NffTokens::scan() {
    const std::size_t n = text_.size();
    while (pos_ < n) {
        const char c = text_[pos_];
        if (c == '\n') {
            ++line_;
            ++pos_;
        } else if (c == '\r') {
            // "\r\n" counts once; a lone '\r' is a line end too.
            ++pos_;
            if (pos_ < n && text_[pos_] == '\n') ++pos_;
            ++line_;
        } else if (is_space(c)) {
            ++pos_;
        } else if (c == '#') {
            while (pos_ < n && text_[pos_] != '\n' && text_[pos_] != '\r') ++pos_;
        } else {
            const std::size_t start = pos_;
            while (pos_ < n && !is_space(text_[pos_]) && text_[pos_] != '#') ++pos_;
            return NffToken{text_.substr(start, pos_ - start), line_};
        }
    }
    return std::nullopt;
}

std::optional<NffToken> NffTokens::next() {
    std::optional<NffToken> t = has_peek_ ? peeked_ : scan();
    has_peek_ = false;
    if (t) last_ = t->line;  // at the end, last_ stays on the last token's line
    return t;
}

std::optional<NffToken> NffTokens::peek() {
    if (!has_peek_) {
        peeked_ = scan();
        has_peek_ = true;
    }
    return peeked_;
}

}  // namespace luz
