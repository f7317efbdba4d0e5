#include "line_scanner.h"

#include "util/error.h"

namespace luz {

void reject_nul_bytes(std::string_view text, const std::string& source) {
    const std::size_t nul = text.find('\0');
    if (nul == std::string_view::npos) return;
    int line = 1;
    for (std::size_t i = 0; i < nul; ++i) line += text[i] == '\n';
    throw UserError(source, line, "NUL byte: not a text file");
}

bool LineScanner::next_line() {
    if (pos_ >= text_.size()) return false;
    const std::size_t start = pos_;
    std::size_t end = text_.find_first_of("\r\n", start);
    if (end == std::string_view::npos) {
        end = text_.size();
        pos_ = end;
    } else {
        pos_ = end + 1;
        if (text_[end] == '\r' && pos_ < text_.size() && text_[pos_] == '\n') ++pos_;
    }
    ++line_;
    rest_ = text_.substr(start, end - start);
    const std::size_t hash = rest_.find('#');
    had_comment_ = hash != std::string_view::npos;
    if (had_comment_) rest_ = rest_.substr(0, hash);
    return true;
}

std::string_view LineScanner::token() {
    std::size_t i = 0;
    while (i < rest_.size() && is_blank(rest_[i])) ++i;
    std::size_t j = i;
    while (j < rest_.size() && !is_blank(rest_[j])) ++j;
    const std::string_view t = rest_.substr(i, j - i);
    rest_ = rest_.substr(j);
    return t;
}

std::string_view LineScanner::rest_trimmed() {
    std::string_view r = rest_;
    while (!r.empty() && is_blank(r.front())) r.remove_prefix(1);
    while (!r.empty() && is_blank(r.back())) r.remove_suffix(1);
    rest_ = {};
    return r;
}

}  // namespace luz
