// Splitting a text into lines and white-space separated tokens without copying, for the
// line-oriented formats (OBJ, MTL). Lines end at "\n", "\r\n" or a lone "\r"; a '#' starts a
// comment that runs to the end of the line.
#pragma once

#include <string>
#include <string_view>

namespace luz {

class LineScanner {
public:
    explicit LineScanner(std::string_view text) : text_(text) {}

    // Advances to the next line; false at the end of the text.
    bool next_line();
    int line() const { return line_; }               // 1-based number of the current line
    std::string_view rest() const { return rest_; }  // what is left of the line (comment removed)
    // The next token of the current line, or an empty view when there is none.
    std::string_view token();
    // The rest of the line without surrounding white space (names that may contain spaces);
    // consumes it.
    std::string_view rest_trimmed();
    bool had_comment() const { return had_comment_; }  // the current line held a '#'

private:
    std::string_view text_;
    std::size_t pos_ = 0;
    int line_ = 0;
    std::string_view rest_;
    bool had_comment_ = false;
};

// A UserError "SOURCE:LINE: NUL byte: not a text file" at the first NUL byte: a binary file
// given as OBJ or MTL is named as such instead of failing on its first garbled keyword.
void reject_nul_bytes(std::string_view text, const std::string& source);

// Only space and tab separate tokens: tinyobjloader (which reads the same text after the strict
// scans) knows no other separator, and the two passes must split every line the same way.
inline bool is_blank(char c) { return c == ' ' || c == '\t'; }

}  // namespace luz
