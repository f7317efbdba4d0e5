#include "lexing.h"

#include "limits.h"

#include <charconv>
#include <cmath>
#include <cstdlib>

namespace luz {

namespace {

bool is_special(std::string_view t) {  // nan, inf, infinity in any case, as from_chars reads them
    std::string lower;
    for (char c : t.substr(0, 16)) lower += static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    return lower.rfind("nan", 0) == 0 || lower == "inf" || lower == "infinity";
}

}  // namespace

NumberStatus parse_double(std::string_view token, double& out, Magnitude magnitude) {
    // from_chars takes no leading '+', which some writers emit.
    if (token.size() > 1 && token[0] == '+' && token[1] != '-' && token[1] != '+') token.remove_prefix(1);
    const std::string_view unsigned_part = !token.empty() && token[0] == '-' ? token.substr(1) : token;
    if (unsigned_part.empty()) return NumberStatus::NotANumber;
    const char c0 = unsigned_part[0];
    if (!((c0 >= '0' && c0 <= '9') || c0 == '.')) {
        return is_special(unsigned_part) ? NumberStatus::NotFinite : NumberStatus::NotANumber;
    }
    double value = 0.0;
    const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (ptr != token.data() + token.size()) return NumberStatus::NotANumber;
    if (ec == std::errc::result_out_of_range) {
        // Overflow or underflow: strtod tells which (HUGE_VAL, or a tiny value that is fine).
        const std::string copy(token);
        value = std::strtod(copy.c_str(), nullptr);
    } else if (ec != std::errc()) {
        return NumberStatus::NotANumber;
    }
    if (!std::isfinite(value)) return NumberStatus::NotFinite;
    if (magnitude == Magnitude::Float && !limits::within_float_range(value)) return NumberStatus::BeyondFloat;
    out = value;
    return NumberStatus::Ok;
}

bool parse_int(std::string_view token, long long lo, long long hi, long long& out) {
    if (token.size() > 1 && token[0] == '+') token.remove_prefix(1);
    long long value = 0;
    const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (ec != std::errc() || ptr != token.data() + token.size() || token.empty()) return false;
    if (value < lo || value > hi) return false;
    out = value;
    return true;
}

std::string quote_token(std::string_view token) {
    constexpr std::size_t kMax = 40;
    std::string s = "'";
    for (std::size_t i = 0; i < token.size() && i < kMax; ++i) {
        const auto c = static_cast<unsigned char>(token[i]);
        if (c >= 0x20 && c < 0x7f) {
            s += static_cast<char>(c);
        } else {
            static const char hex[] = "0123456789abcdef";
            s += "\\x";
            s += hex[c >> 4];
            s += hex[c & 15];
        }
    }
    if (token.size() > kMax) s += "...";
    s += "'";
    return s;
}

const char* describe(NumberStatus status) {
    switch (status) {
        case NumberStatus::Ok:
            return "is a number";
        case NumberStatus::NotANumber:
            return "is not a number";
        case NumberStatus::NotFinite:
            return "is not finite";
        case NumberStatus::BeyondFloat:
            return limits::kBeyondFloatRange;
    }
    return "is not a number";
}

}  // namespace luz
