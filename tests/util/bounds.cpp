#include "util/bounds.h"

#include <algorithm>
#include <cmath>

namespace luz::test::bounds {

namespace {

double sum_abs_products(const V3& a, const V3& b) {
    return std::fabs(a.x * b.x) + std::fabs(a.y * b.y) + std::fabs(a.z * b.z);
}

// |x − edge| within e of an interval end (both ends, when finite).
void check_range(const Ray& r, double t, double dt, Exact& out) {
    for (const double end : {r.tmin, r.tmax}) {
        if (!(std::fabs(end) < 1e299)) continue;
        const double gap = std::fabs(t - end);
        if (gap <= dt) out.in_band = true;
        out.margin = std::min(out.margin, dt > 0 ? gap / dt : 1e300);
    }
}

}  // namespace

// kernels/geom/sphere4.h (each lane), operation by operation (the bounds follow the same order):
//   f = o − c; b = <f, d>; l = f − d·(b·inv_a); disc = r·r − <l, l>; c' = <f, f> − r·r;
//   q = −(b + copysign(sqrt(a·disc), b)); t0 = c'/q; t1 = q·inv_a.
Exact sphere(const Ray& r, const V3& centre, double radius) {
    Exact out;
    out.margin = 1e300;
    const V3& d = r.d;
    const V3 f = r.o - centre;
    const V3 df = u * glm::abs(f);  // f's rounding
    const double a = glm::dot(d, d);
    const double a_rel = gamma(3);         // dot of positive terms
    const double inv_rel = a_rel + 5 * u;  // 1/a: 2.5 ulps
    const double b = glm::dot(f, d);
    const double db = gamma(3) * sum_abs_products(f, d) + sum_abs_products(df, d);
    const double s = b / a;
    const double ds = db / a + std::fabs(s) * (inv_rel + u);
    const V3 l = f - d * s;
    const V3 dl = df + glm::abs(d) * ds + u * glm::abs(d * s) + u * glm::abs(l);
    const double r2 = radius * radius;
    const double ll = glm::dot(l, l);
    const double disc = r2 - ll;
    const double ddisc = u * r2 + 2 * sum_abs_products(l, dl) + gamma(3) * ll + u * std::fabs(disc);
    out.margin = ddisc > 0 ? std::fabs(disc) / ddisc : 1e300;
    if (std::fabs(disc) <= ddisc) out.in_band = true;  // the silhouette
    if (!(disc >= 0)) return out;
    const double c = glm::dot(f, f) - r2;
    const double dc = 2 * sum_abs_products(f, df) + gamma(3) * glm::dot(f, f) + u * r2 + u * std::fabs(c);
    const double ad = a * disc;
    const double dad = std::fabs(disc) * a_rel * a + a * ddisc + u * ad;
    const double sq = std::sqrt(ad);
    const double dsq = std::min(sq > 0 ? dad / (2 * sq) : 1e300, std::sqrt(dad)) + 6 * u * sq;
    const double q = -(b + std::copysign(sq, b));
    const double dq = db + dsq + u * std::fabs(q);
    if (q == 0) return out;
    double t0 = c / q, t1 = q / a;
    double e0 = std::fabs(t0) * ((c != 0 ? dc / std::fabs(c) : 1e300) + dq / std::fabs(q) + 5 * u);
    double e1 = std::fabs(t1) * (dq / std::fabs(q) + inv_rel + u);
    if (c == 0) e0 = dc / std::fabs(q);
    if (t0 > t1) {
        std::swap(t0, t1);
        std::swap(e0, e1);
    }
    // The kernels take the nearer root inside (tmin, tmax), else the farther.
    check_range(r, t0, e0, out);
    check_range(r, t1, e1, out);
    if (t0 > r.tmin && t0 < r.tmax) {
        out.hit = true;
        out.t = t0;
        out.t_error = e0;
    } else if (t1 > r.tmin && t1 < r.tmax) {
        out.hit = true;
        out.t = t1;
        out.t_error = e1;
    }
    return out;
}

// kernels/geom/triangle4.h (each lane): the ray's dominant axis kz (x and y swapped when d_kz < 0), Sx = dx/dz,
// Sy = dy/dz, Sz = 1/dz; per vertex a = p − o, x' = a_kx − Sx·a_kz, y' = a_ky − Sy·a_kz,
// z' = Sz·a_kz; edge functions u = cx·by − cy·bx (p0's weight), v = ax·cy − ay·cx, w = bx·ay − by·ax;
// det = u + v + w; t = (u·az + v·bz + w·cz)/det.
Exact triangle(const Ray& r, const V3& p0, const V3& p1, const V3& p2) {
    Exact out;
    out.margin = 1e300;
    const V3 ad = glm::abs(r.d);
    const int kz = (ad.x > ad.y) ? (ad.x > ad.z ? 0 : 2) : (ad.y > ad.z ? 1 : 2);
    int kx = kz == 2 ? 0 : kz + 1;
    int ky = kx == 2 ? 0 : kx + 1;
    if (r.d[kz] < 0) std::swap(kx, ky);
    const double sx = r.d[kx] / r.d[kz], sy = r.d[ky] / r.d[kz], sz = 1.0 / r.d[kz];
    struct P {
        double x, y, z, dx, dy, dz;
    };
    auto shear = [&](const V3& p) {
        const V3 a = p - r.o;
        P s;
        s.x = a[kx] - sx * a[kz];
        s.y = a[ky] - sy * a[kz];
        s.z = sz * a[kz];
        // a: 1 rounding; S: 2.5 ulps; the product and the sum: 1 each.
        s.dx = u * std::fabs(a[kx]) + std::fabs(sx * a[kz]) * (u + 5 * u + u) + u * std::fabs(s.x);
        s.dy = u * std::fabs(a[ky]) + std::fabs(sy * a[kz]) * (u + 5 * u + u) + u * std::fabs(s.y);
        s.dz = std::fabs(s.z) * (u + 5 * u + u);
        return s;
    };
    const P A = shear(p0), B = shear(p1), C = shear(p2);
    auto edge = [](const P& m, const P& n, double* err) {  // m.x·n.y − m.y·n.x
        const double e = m.x * n.y - m.y * n.x;
        *err = gamma(2) * (std::fabs(m.x * n.y) + std::fabs(m.y * n.x)) + std::fabs(n.y) * m.dx +
               std::fabs(m.x) * n.dy + std::fabs(n.x) * m.dy + std::fabs(m.y) * n.dx;
        return e;
    };
    double du, dv, dw;
    const double eu = edge(C, B, &du);  // cx·by − cy·bx
    const double ev = edge(A, C, &dv);  // ax·cy − ay·cx
    const double ew = edge(B, A, &dw);  // bx·ay − by·ax
    const double e[3] = {eu, ev, ew}, de[3] = {du, dv, dw};
    const double det = eu + ev + ew;
    const double ddet = du + dv + dw + gamma(2) * (std::fabs(eu) + std::fabs(ev) + std::fabs(ew));
    // Inside with a consistent sign; within the band of an edge where the others agree or are
    // themselves within their band.
    const double sign = det >= 0 ? 1.0 : -1.0;
    bool inside_expanded = true;
    for (int i = 0; i < 3; ++i)
        if (sign * e[i] < -de[i]) inside_expanded = false;
    if (inside_expanded)
        for (int i = 0; i < 3; ++i) {
            if (std::fabs(e[i]) <= de[i]) out.in_band = true;
            out.margin = std::min(out.margin, de[i] > 0 ? std::fabs(e[i]) / de[i] : 1e300);
        }
    if (std::fabs(det) <= ddet) out.in_band = true;  // edge-on
    const bool inside = (eu >= 0 && ev >= 0 && ew >= 0) || (eu <= 0 && ev <= 0 && ew <= 0);
    if (!inside || det == 0) return out;
    const double tt = eu * A.z + ev * B.z + ew * C.z;
    const double dtt = std::fabs(eu) * A.dz + std::fabs(ev) * B.dz + std::fabs(ew) * C.dz + du * std::fabs(A.z) +
                       dv * std::fabs(B.z) + dw * std::fabs(C.z) +
                       gamma(3) * (std::fabs(eu * A.z) + std::fabs(ev * B.z) + std::fabs(ew * C.z));
    const double t = tt / det;
    const double dt = (dtt + std::fabs(t) * ddet) / std::fabs(det) + std::fabs(t) * (5 * u + u);
    check_range(r, t, dt, out);
    out.b1 = ev / det;
    out.b2 = ew / det;
    out.b_error = (std::max(dv, dw) + std::max(std::fabs(out.b1), std::fabs(out.b2)) * ddet) / std::fabs(det) +
                  6 * u * std::max(std::fabs(out.b1), std::fabs(out.b2));
    if (t > r.tmin && t < r.tmax) {
        out.hit = true;
        out.t = t;
        out.t_error = dt;
    }
    return out;
}

// kernels/geom/plane.h: denom = <n, d>; t = (w − <n, o>)/denom.
Exact plane(const Ray& r, const V3& n, double w) {
    Exact out;
    out.margin = 1e300;
    const double den = glm::dot(n, r.d);
    const double dden = gamma(3) * sum_abs_products(n, r.d);
    if (std::fabs(den) <= dden) out.in_band = true;  // parallel within rounding
    if (den == 0) return out;
    const double no = glm::dot(n, r.o);
    const double num = w - no;
    const double dnum = gamma(3) * sum_abs_products(n, r.o) + u * std::fabs(num);
    const double t = num / den;
    const double dt = std::fabs(t) * ((num != 0 ? dnum / std::fabs(num) : 0.0) + dden / std::fabs(den) + 5 * u) +
                      (num == 0 ? dnum / std::fabs(den) : 0.0);
    check_range(r, t, dt, out);
    if (t > r.tmin && t < r.tmax) {
        out.hit = true;
        out.t = t;
        out.t_error = dt;
    }
    return out;
}

// kernels/geom/cone.h: the frame (axis = (apex − base)/|apex − base|, height H, slope k), then
//   w = o − base, wa = <w, axis>, da = <d, axis>, wp = w − axis·wa, dp = d − axis·da,
//   rw = r0 + k·wa, qa = <dp, dp> − k²da², qb = <wp, dp> − k·rw·da, qc = <wp, wp> − rw²,
// the roots of qa·t² + 2qb·t + qc by the stable form, kept where 0 <= s = wa + t·da <= H.
// The frame alone is about a dozen roundings (a length, a division by it); each coefficient a
// dozen more on top: γ(32) of the magnitudes of each coefficient's terms bounds them.
Exact cone(const Ray& r, const V3& base, double r0, const V3& apex, double r1) {
    Exact out;
    out.margin = 1e300;
    const V3 h = apex - base;
    const double height = glm::length(h);
    const V3 axis = h / height;
    const double k = (r1 - r0) / height;
    const V3 w = r.o - base;
    const double wa = glm::dot(w, axis), da = glm::dot(r.d, axis);
    const V3 wp = w - axis * wa, dp = r.d - axis * da;
    const double rw = r0 + k * wa;
    const double qa = glm::dot(dp, dp) - k * k * da * da;
    const double qb = glm::dot(wp, dp) - k * rw * da;
    const double qc = glm::dot(wp, wp) - rw * rw;
    const double g = gamma(32);
    const double W = glm::length(w), D = glm::length(r.d);
    const double dqa = g * (D * D + k * k * da * da);
    const double dqb = g * (W * D + std::fabs(k) * (std::fabs(r0) + std::fabs(k) * W) * D);
    const double dqc = g * (W * W + (std::fabs(r0) + std::fabs(k) * W) * (std::fabs(r0) + std::fabs(k) * W));
    const double disc = qb * qb - qa * qc;
    const double ddisc =
        2 * std::fabs(qb) * dqb + std::fabs(qa) * dqc + std::fabs(qc) * dqa + gamma(3) * (qb * qb + std::fabs(qa * qc));
    if (std::fabs(disc) <= ddisc) out.in_band = true;  // the silhouette (or the apex)
    out.margin = ddisc > 0 ? std::fabs(disc) / ddisc : 1e300;
    if (!(disc >= 0) || qa == 0) return out;
    const double sq = std::sqrt(disc);
    const double q = -(qb + std::copysign(sq, qb));
    double roots[2] = {qc / q, q / qa};
    if (roots[0] > roots[1]) std::swap(roots[0], roots[1]);
    for (const double t : roots) {
        // A root moves by the coefficients' errors over the quadratic's slope there, 2·sqrt(disc),
        // and never more than sqrt(N/|qa|) (a double root).
        const double n = dqa * t * t + 2 * dqb * std::fabs(t) + dqc;
        const double dt = std::min(sq > 0 ? n / (2 * sq) : 1e300, std::sqrt(n / std::fabs(qa))) + 6 * u * std::fabs(t);
        const double s = wa + t * da;
        const double ds = g * (std::fabs(wa) + std::fabs(t * da)) + std::fabs(da) * dt;
        const bool in_range = t > r.tmin && t < r.tmax;
        check_range(r, t, dt, out);
        if (in_range && (std::fabs(s) <= ds || std::fabs(s - height) <= ds)) out.in_band = true;  // the rims
        if (in_range && s >= 0 && s <= height && !out.hit) {
            out.hit = true;
            out.t = t;
            out.t_error = dt;
        }
    }
    return out;
}

}  // namespace luz::test::bounds
