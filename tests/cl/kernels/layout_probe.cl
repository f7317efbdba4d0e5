// The device's sizes of the structs in kernels/shared/types.h, compared with the host's by the
// test. Its main job is to prove that the real embedded headers assemble (types.h includes
// compat.h beside it) and compile for the device; the field-by-field layout check belongs to the
// kernels' own probe (luz_layout_probe). Both take their list from LUZ_LAYOUTS.
#include "shared/types.h"

#define PROBE_SIZE(type, bytes) out[i++] = (int)sizeof(type);
#define PROBE_NO_FIELD(type, field, bytes)
__kernel void layout_probe(__global int* out) {
    int i = 0;
    LUZ_LAYOUTS(PROBE_SIZE, PROBE_NO_FIELD)
    out[i++] = -12345;  // end marker: the host checks that the list has the length it expects
}
