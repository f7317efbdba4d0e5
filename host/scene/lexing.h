// Strict conversions of text tokens to numbers, shared by the NFF and OBJ/MTL readers, and
// quoting of user text for one-line error messages.
#pragma once

#include <string>
#include <string_view>

namespace luz {

enum class NumberStatus {
    Ok,
    NotANumber,   // not entirely a decimal number ("abc", "1.5x", "0x10", "")
    NotFinite,    // nan, inf, or a value that overflows a double
    BeyondFloat,  // finite, but larger in magnitude than a float holds (the kernels compute in float)
};

// What range a number must lie in. The kernels compute in float, so what they receive as
// written must fit a float; the components of normals and directions, normalised first (without
// overflow), may have any finite size.
enum class Magnitude { Float, Any };

// A decimal floating-point number (an optional sign, digits, '.', exponent), consuming the
// whole token. Values that underflow become 0 (or the nearest subnormal); with Magnitude::Float,
// values beyond float's range (|v| > 3.4e38) are BeyondFloat.
NumberStatus parse_double(std::string_view token, double& out, Magnitude magnitude = Magnitude::Float);

// A decimal integer consuming the whole token, within [lo, hi]; false otherwise.
bool parse_int(std::string_view token, long long lo, long long hi, long long& out);

// The token as it may appear inside a one-line message: quoted, at most 40 characters, control
// and non-ASCII bytes written as \xNN.
std::string quote_token(std::string_view token);

// Human wording for a NumberStatus, e.g. "is not a number".
const char* describe(NumberStatus status);

}  // namespace luz
