// The device's sizes of the structs in kernels/shared/types.h, compared with the host's by the
// test. Its main job is to prove that the real embedded headers assemble (types.h includes
// compat.h beside it) and compile for the device; the field-by-field layout check belongs to the
// kernels' own tests.
#include "shared/types.h"

__kernel void layout_probe(__global int* out) {
    int i = 0;
    out[i++] = (int)sizeof(LuzBvhNode);
    out[i++] = (int)sizeof(LuzTriangle);
    out[i++] = (int)sizeof(LuzTriangleShading);
    out[i++] = (int)sizeof(LuzCone);
    out[i++] = (int)sizeof(LuzPlane);
    out[i++] = (int)sizeof(LuzMaterial);
    out[i++] = (int)sizeof(LuzTexture);
    out[i++] = (int)sizeof(LuzLight);
    out[i++] = (int)sizeof(LuzGlobals);
    out[i++] = (int)sizeof(LuzRay);
    out[i++] = (int)sizeof(LuzHit);
    out[i++] = -12345;  // end marker: the host checks that the list has the length it expects
}
