// Light sample points (scene.h, "Lights"): area lights at the Hammersley set
//   (s_i, t_i) = ((i + 0.5)/N, radical_inverse_base2(i)),  i = 0..N-1,
// each a point light of intensity Il/N; point and directional lights as one point each.
#include "world.h"

#include <algorithm>
#include <cmath>

namespace luz::ref {

double radical_inverse_base2(std::uint32_t i) {
    // Reverse the 32 bits of i: the binary digits mirrored about the radix point.
    std::uint32_t r = 0;
    for (int bit = 0; bit < 32; ++bit) {
        r = (r << 1) | (i & 1u);
        i >>= 1;
    }
    return double(r) / 4294967296.0;  // 2^32
}

template <class Real>
std::vector<LightPoint<Real>> sample_light(const Light& l) {
    std::vector<LightPoint<Real>> out;
    switch (l.kind) {
        case LightKind::Point:
            out.push_back({to_real<Real>(l.position), false, l.intensity, l.attenuation});
            break;
        case LightKind::Directional:
            // `direction` is where the light travels; shading wants the way towards it.
            out.push_back({-glm::normalize(to_real<Real>(l.direction)), true, l.intensity, Attenuation{}});
            break;
        case LightKind::Rectangle:
        case LightKind::Sphere: {
            const int n = l.samples;
            const double pi = 3.14159265358979323846;
            for (int i = 0; i < n; ++i) {
                const double s = (i + 0.5) / n;
                const double t = radical_inverse_base2(static_cast<std::uint32_t>(i));
                glm::dvec3 p;
                if (l.kind == LightKind::Rectangle) {
                    p = l.position + s * l.edge_u + t * l.edge_v;
                } else {
                    const double z = 1.0 - 2.0 * s;
                    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
                    const double phi = 2.0 * pi * t;
                    p = l.position + l.radius * glm::dvec3(r * std::cos(phi), r * std::sin(phi), z);
                }
                out.push_back({to_real<Real>(p), false, l.intensity / double(n), l.attenuation});
            }
            break;
        }
    }
    return out;
}

template std::vector<LightPoint<float>> sample_light(const Light&);
template std::vector<LightPoint<double>> sample_light(const Light&);

}  // namespace luz::ref
