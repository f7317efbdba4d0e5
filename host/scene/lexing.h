// Strict conversions of text tokens to numbers, shared by the NFF and OBJ/MTL readers, and
// quoting of user text for one-line error messages.
#pragma once

#include <string>
#include <string_view>

namespace luz {

enum class NumberStatus {
    Ok,
    NotANumber,  // not entirely a decimal number ("abc", "1.5x", "0x10", "")
    NotFinite,   // nan, inf, or a value that overflows a double
};

// A decimal floating-point number (an optional sign, digits, '.', exponent), consuming the
// whole token. Values that underflow become 0 (or the nearest subnormal).
NumberStatus parse_double(std::string_view token, double& out);

// A decimal integer consuming the whole token, within [lo, hi]; false otherwise.
bool parse_int(std::string_view token, long long lo, long long hi, long long& out);

// The token as it may appear inside a one-line message: quoted, at most 40 characters, control
// and non-ASCII bytes written as \xNN.
std::string quote_token(std::string_view token);

// Human wording for a NumberStatus, e.g. "is not a number".
const char* describe(NumberStatus status);

}  // namespace luz
