// Errors in an included header and in this file after the includes: the build log must name
// both files at the right lines.
#include "test/ok_header.h"
// the broken header after a good one (its own block, which clang-format does not sort into this)
#include "test/broken_header.h"

__kernel void broken_include(__global float* out) {
    const int i = (int)get_global_id(0);
    out[i] = ok_twice(broken_header_value());
    out[i] += missing_after_include;  // LUZ_BROKEN_AFTER_INCLUDE
}
