#include "materials.h"

namespace luz::ref {

bool any_positive(const Color& c) { return c.r > 0.0 || c.g > 0.0 || c.b > 0.0; }

Combination combination(const Material& m) {
    Combination w;
    const Color kt(m.kt);
    if (m.combine == CombineRule::Spd) {
        // The SPD's additive weights: I = local + kr·I_mirror + kt·I_refracted. Only a
        // refractive material transmits under this rule.
        w.mirror = m.kr;
        if (m.transparency == Transparency::Refractive) {
            w.transmitted = kt;
            w.refracts = true;
        }
        return w;
    }
    switch (m.transparency) {
        case Transparency::None:
        case Transparency::Mask:  // the mask acts in intersection: where drawn, the surface is opaque
            w.mirror = m.kr;
            break;
        case Transparency::Interpolated:  // (1 − kt)·(local + kr·I_mirror) + kt·I_behind
            w.local = Color(1.0) - kt;
            w.mirror = (Color(1.0) - kt) * m.kr;
            w.transmitted = kt;
            break;
        case Transparency::Filtered:  // (local + kr·I_mirror) + kt·Ot·I_behind
            w.mirror = m.kr;
            w.transmitted = kt * m.ot;
            break;
        case Transparency::Refractive:  // (1 − kt)·(local + kr·I_mirror) + kt·I_refracted
            w.local = Color(1.0) - kt;
            w.mirror = (Color(1.0) - kt) * m.kr;
            w.transmitted = kt;
            w.refracts = true;
            break;
    }
    return w;
}

Color shadow_filter(const Material& m, bool opaque_shadows) {
    if (opaque_shadows) return Color(0.0);
    switch (m.transparency) {
        case Transparency::Interpolated:
        case Transparency::Refractive:
            return Color(m.kt);
        case Transparency::Filtered:
            return m.kt * m.ot;
        case Transparency::None:
        case Transparency::Mask:
            return Color(0.0);
    }
    return Color(0.0);
}

bool mask_drops(const Material& m, int x, int y) {
    if (m.transparency != Transparency::Mask) return false;
    static constexpr int bayer4[4][4] = {{0, 8, 2, 10}, {12, 4, 14, 6}, {3, 11, 1, 9}, {15, 7, 13, 5}};
    const int col = ((x % 4) + 4) % 4;  // a true modulo, should an address ever be negative
    const int row = ((y % 4) + 4) % 4;
    return (bayer4[row][col] + 0.5) / 16.0 < m.kt;
}

}  // namespace luz::ref
