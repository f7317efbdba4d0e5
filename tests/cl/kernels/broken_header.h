// A header with an error on a known line (found by its marker).
#pragma once

inline float broken_header_value(void) {
    return missing_in_header;  // LUZ_BROKEN_HEADER_LINE
}
