// Packet traversal for CPU devices: the 16 rays of a 4×4 block of samples go through the BVH
// together, one lane of a float16 each, so that a node's four boxes are loaded once for sixteen
// rays and tested sixteen wide (PoCL maps float16 to two AVX2 or one AVX-512 register), the way
// Embree's packet API traces coherent rays (Wald et al., "Interactive Rendering with Coherent
// Ray Tracing", 2001; Embree's rtcIntersect16).
//
// Every lane computes exactly what the single-ray code computes for it: the box test is
// node_intersect's arithmetic lane by lane (the near plane chosen by the lane's own direction
// sign, the parallel-axis rule, the robust far bound), the triangle and sphere tests are
// triangle4_intersect's and sphere4_intersect's per lane, and a leaf's hits are reduced with
// nearest_lane's order and the tie rule of leaf_intersect. A lane visits every node whose box
// it would visit alone (its current tmax only shrinks), so each lane ends with the same closest
// hit, hence the same image and ray counts as the per-pixel kernel (tests/crosscheck checks
// both, bit for bit). Where a node is reached by too few lanes to share its tests, those lanes
// finish that subtree alone (subtree_closest / subtree_any in stages/traverse.h).
//
// Only the float kernels without screen-door masks or brute force use it (LUZ_PACKET_TRAVERSAL):
// the mask's per-pixel pattern and the brute-force loop stay in the single-ray code.
#pragma once

#include "stages/traverse.h"

// Every packet function is inlined (LUZ_INLINE), so the x86 calling convention of 16-wide
// vectors without AVX-512, which clang warns about for each signature, never applies.
#ifdef __clang__
#pragma clang diagnostic ignored "-Wpsabi"
#endif

#define LUZ_LANES 16
// A node reached by at most this many lanes is finished lane by lane (measured: 2 is the best
// of 1..4 on balls, teapot and the bunny; below it the packet's setup is not repaid).
#define LUZ_PACKET_SINGLE_LANES 2

typedef float16 lanef;
typedef int16 lanei;

// One lane of a packet vector, read or written (private vectors are addressable).
#define LUZ_LANE_OF(v, l) (((LUZ_PRIVATE float*)&(v))[l])
#define LUZ_ILANE_OF(v, l) (((LUZ_PRIVATE int*)&(v))[l])

// The lanes of a 16-wide comparison (each -1 or 0) as 16 bits. On x86 with AVX, two
// vmovmskps (the sign bits of each half); elsewhere an OR tree (PoCL expands any() and a
// per-lane loop into long scalar chains).
#if !defined(__OPENCL_VERSION__)
// Compiled as C++ (the host tests): the same bits from shared/host_lanes.h.
LUZ_INLINE int packet_bits(lanei m) { return lane_mask_bits(m); }
#elif defined(__AVX__)
typedef float luz_v8sf __attribute__((vector_size(32)));
LUZ_INLINE int packet_bits(lanei m) {
    const int lo = __builtin_ia32_movmskps256((luz_v8sf)as_float8(m.lo));
    const int hi = __builtin_ia32_movmskps256((luz_v8sf)as_float8(m.hi));
    return lo | (hi << 8);
}
#else
LUZ_INLINE int packet_bits(lanei m) {
    const lanei w = make_int16(1, 2, 4, 8, 16, 32, 64, 128, 256, 512, 1024, 2048, 4096, 8192, 16384, 32768);
    const lanei b = m & w;
    const int8 b8 = b.lo | b.hi;
    const int4 b4 = b8.lo | b8.hi;
    const int2 b2 = b4.lo | b4.hi;
    return b2.x | b2.y;
}
#endif

// The mask of the lanes in `bits`.
LUZ_INLINE lanei packet_mask(int bits) {
    const lanei w = make_int16(1, 2, 4, 8, 16, 32, 64, 128, 256, 512, 1024, 2048, 4096, 8192, 16384, 32768);
    return ((lanei)(bits)&w) != (lanei)(0);
}

#ifdef __OPENCL_VERSION__
LUZ_INLINE real packet_min(lanef v) {
    const float8 m8 = fmin(v.lo, v.hi);
    const float4 m4 = fmin(m8.lo, m8.hi);
    const float2 m2 = fmin(m4.lo, m4.hi);
    return fmin(m2.x, m2.y);
}
#else
LUZ_INLINE real packet_min(lanef v) { return lane_min_tree(v); }  // the same pairwise order
#endif

// The rays of a packet, structure of arrays, with node_intersect's and the leaf tests' per-ray
// set-up done per lane. Every kernel has every member (a kernel without spheres never sets or
// reads dd), so that the shapes' code compiles in all and is gated by `if (LUZ_HAS_X && ...)`,
// folded away where the shape is absent.
typedef struct PacketRays {
    lanef ox, oy, oz, dx, dy, dz;
    lanef idx, idy, idz;     // safe_inverse of the direction
    lanei negx, negy, negz;  // the lanes whose inverse is negative: near plane = hi
    lanei parx, pary, parz;  // the lanes with a zero direction component (parallel_slab)
    int parallel;            // bit k: some lane is parallel to axis k
    int sign;                // bit k: every lane's inverse on axis k is negative; bit 3: all lanes
                             // share their signs (the near planes are the same for the packet)
    lanef tmin;
    lanei leaves;      // Ray::leaves per lane: the triangle each lane skips (triangles)
    lanef dd, inv_dd;  // dot(d, d) and its inverse (spheres)
    int lanes;         // the lanes set up (the others copy one of them)
    lanei kx, ky, kz;  // triangle4_ray_setup per lane, made at the first triangle leaf
    lanef sx, sy, sz, tox, toy, toz;
    bool tri_ready;
    bool k_same;  // every lane has lane 0's kx, ky, kz (kx0, ky0, kz0): coherent rays
    int kx0, ky0, kz0;
    // The packet's frustum (packet_frustum), when every lane shares its direction signs and no
    // lane is parallel to an axis: the least and greatest origin and inverse direction per axis
    // over the lanes, the least tmin.
    bool frustum;
    real o_lo[3], o_hi[3], i_lo[3], i_hi[3], tmin_lo;
} PacketRays;

// The rays of `lanes` into p's origin, direction, tmin and (with triangles) leaves. Every lane's
// record is read without a branch (an idle lane's may be stale: it is replaced below), then the
// idle lanes take a copy of the lowest active lane: finite, and their results are never read.
LUZ_INLINE void packet_load(PacketRays* p, const Ray* rays, int lanes) {
    float ox[LUZ_LANES], oy[LUZ_LANES], oz[LUZ_LANES], dx[LUZ_LANES], dy[LUZ_LANES], dz[LUZ_LANES], tmin[LUZ_LANES];
    for (int l = 0; l < LUZ_LANES; ++l) {
        ox[l] = rays[l].o.x;
        oy[l] = rays[l].o.y;
        oz[l] = rays[l].o.z;
        dx[l] = rays[l].d.x;
        dy[l] = rays[l].d.y;
        dz[l] = rays[l].d.z;
        tmin[l] = rays[l].tmin;
    }
    int leaves[LUZ_LANES];
    if (LUZ_HAS_TRIANGLES)
        for (int l = 0; l < LUZ_LANES; ++l) leaves[l] = rays[l].leaves;
    const lanei active = packet_mask(lanes);
    const Ray* first = &rays[lowest_bit(lanes)];
    p->ox = select((lanef)(first->o.x), vload16(0, ox), active);
    p->oy = select((lanef)(first->o.y), vload16(0, oy), active);
    p->oz = select((lanef)(first->o.z), vload16(0, oz), active);
    p->dx = select((lanef)(first->d.x), vload16(0, dx), active);
    p->dy = select((lanef)(first->d.y), vload16(0, dy), active);
    p->dz = select((lanef)(first->d.z), vload16(0, dz), active);
    p->tmin = select((lanef)(first->tmin), vload16(0, tmin), active);
    if (LUZ_HAS_TRIANGLES) p->leaves = select((lanei)(first->leaves), vload16(0, leaves), active);
}

LUZ_INLINE real packet_max(lanef v) { return -packet_min(-v); }  // negation is exact

// The bounds packet_frustum reads: every lane's (the idle ones copy an active one).
LUZ_INLINE void packet_frustum_setup(PacketRays* p) {
    p->o_lo[0] = packet_min(p->ox), p->o_hi[0] = packet_max(p->ox);
    p->o_lo[1] = packet_min(p->oy), p->o_hi[1] = packet_max(p->oy);
    p->o_lo[2] = packet_min(p->oz), p->o_hi[2] = packet_max(p->oz);
    p->i_lo[0] = packet_min(p->idx), p->i_hi[0] = packet_max(p->idx);
    p->i_lo[1] = packet_min(p->idy), p->i_hi[1] = packet_max(p->idy);
    p->i_lo[2] = packet_min(p->idz), p->i_hi[2] = packet_max(p->idz);
    p->tmin_lo = packet_min(p->tmin);
}

// node_intersect's per-ray set-up per lane: the safe inverse direction, the near planes' signs,
// the parallel axes; and whether the packet shares its signs (packet_box picks planes once).
LUZ_INLINE void packet_box_setup(PacketRays* p) {
    const lanef tiny = (lanef)(1e-30f);
    p->idx = (lanef)(1.0f) / select(copysign(tiny, p->dx), p->dx, fabs(p->dx) > tiny);
    p->idy = (lanef)(1.0f) / select(copysign(tiny, p->dy), p->dy, fabs(p->dy) > tiny);
    p->idz = (lanef)(1.0f) / select(copysign(tiny, p->dz), p->dz, fabs(p->dz) > tiny);
    p->negx = p->idx < (lanef)(0.0f);
    p->negy = p->idy < (lanef)(0.0f);
    p->negz = p->idz < (lanef)(0.0f);
    p->parx = p->dx == (lanef)(0.0f);
    p->pary = p->dy == (lanef)(0.0f);
    p->parz = p->dz == (lanef)(0.0f);
    p->parallel = (packet_bits(p->parx) ? 1 : 0) | (packet_bits(p->pary) ? 2 : 0) | (packet_bits(p->parz) ? 4 : 0);
    const int nx = packet_bits(p->negx), ny = packet_bits(p->negy), nz = packet_bits(p->negz);
    const bool same = (nx == 0 || nx == 0xffff) && (ny == 0 || ny == 0xffff) && (nz == 0 || nz == 0xffff);
    p->sign = (nx ? 1 : 0) | (ny ? 2 : 0) | (nz ? 4 : 0) | (same ? 8 : 0);
    p->frustum = same && p->parallel == 0;
    if (p->frustum) packet_frustum_setup(p);
}

// The spheres' set-up: a division of 16 lanes, for every packet of a sphere scene.
LUZ_INLINE void packet_sphere_setup(PacketRays* p) {
    p->dd = p->dx * p->dx + p->dy * p->dy + p->dz * p->dz;  // dot3's order
    p->inv_dd = (lanef)(1.0f) / p->dd;
}

// The packet of the rays of `lanes`, set up for the box tests and the spheres; the triangles'
// set-up waits for the first triangle leaf (packet_triangle_setup).
LUZ_INLINE PacketRays packet_setup(const Ray* rays, int lanes) {
    PacketRays p;
    packet_load(&p, rays, lanes);
    packet_box_setup(&p);
    if (LUZ_HAS_SPHERES) packet_sphere_setup(&p);
    p.lanes = lanes;
    p.tri_ready = false;
    return p;
}

// Coordinate k (per lane) of a vector given by its three lane vectors.
LUZ_INLINE lanef packet_pick_lanes(lanei k, lanef x, lanef y, lanef z) {
    return select(select(x, y, k == (lanei)(1)), z, k == (lanei)(2));
}

// triangle4_ray_setup for every lane at once, done at the first triangle leaf (most packets of
// a sphere scene never reach one): the same comparisons, the same swap and the same divisions
// per lane (IEEE division rounds correctly in every lane, vector or scalar), so every lane gets
// the values the single-ray set-up gives its ray. The idle lanes hold a copy of an active one
// (packet_setup).
LUZ_INLINE void packet_triangle_setup(PacketRays* p) {
    const lanef ax = fabs(p->dx), ay = fabs(p->dy), az = fabs(p->dz);
    const lanei zero = (lanei)(0), one = (lanei)(1), two = (lanei)(2);
    // kz = (ax > ay) ? (ax > az ? 0 : 2) : (ay > az ? 1 : 2)
    const lanei kz = select(select(two, one, ay > az), select(two, zero, ax > az), ax > ay);
    lanei kx = select(kz + one, zero, kz == two);
    lanei ky = select(kx + one, zero, kx == two);
    const lanef dz = packet_pick_lanes(kz, p->dx, p->dy, p->dz);
    const lanei swap = dz < (lanef)(0.0f);  // keep the winding: swap kx and ky
    const lanei kx0 = kx;
    kx = select(kx, ky, swap);
    ky = select(ky, kx0, swap);
    p->kx = kx;
    p->ky = ky;
    p->kz = kz;
    p->sx = packet_pick_lanes(kx, p->dx, p->dy, p->dz) / dz;
    p->sy = packet_pick_lanes(ky, p->dx, p->dy, p->dz) / dz;
    p->sz = (lanef)(1.0f) / dz;
    p->tox = packet_pick_lanes(kx, p->ox, p->oy, p->oz);
    p->toy = packet_pick_lanes(ky, p->ox, p->oy, p->oz);
    p->toz = packet_pick_lanes(kz, p->ox, p->oy, p->oz);
    p->kx0 = kx.s0;
    p->ky0 = ky.s0;
    p->kz0 = kz.s0;
    p->k_same = packet_bits((kx == (lanei)(p->kx0)) & (ky == (lanei)(p->ky0)) & (kz == (lanei)(p->kz0))) == 0xffff;
    p->tri_ready = true;
}

// Coordinate k (per lane) of a vertex.
LUZ_INLINE lanef packet_pick(lanei k, real x, real y, real z) {
    return select(select((lanef)(x), (lanef)(y), k == (lanei)(1)), (lanef)(z), k == (lanei)(2));
}

// A vertex in each lane's axes (kx, ky, kz): chosen once for the packet when its lanes share
// them, as coherent rays do: the same values as the lane-by-lane choice, without its 36 blends a
// triangle on AVX2 (measured: 3 % of the kernel time of a 512² 3dbenchy render).
LUZ_INLINE void packet_vertex_axes(const PacketRays* r, real3 v, lanef* x, lanef* y, lanef* z) {
    if (r->k_same) {
        *x = (lanef)(component(v, r->kx0)), *y = (lanef)(component(v, r->ky0)), *z = (lanef)(component(v, r->kz0));
    } else {
        *x = packet_pick(r->kx, v.x, v.y, v.z), *y = packet_pick(r->ky, v.x, v.y, v.z),
        *z = packet_pick(r->kz, v.x, v.y, v.z);
    }
}

// The edge functions u, v, w of each lane's sheared triangle (a, b, c in the ray's frame).
LUZ_INLINE void packet_edge_functions(lanef ax, lanef ay, lanef bx, lanef by, lanef cx, lanef cy, lanef* u, lanef* v,
                                      lanef* w) {
    *u = cx * by - cy * bx;
    *v = ax * cy - ay * cx;
    *w = bx * ay - by * ax;
}

// The lanes of `active` whose edge functions do not mix signs: the ray passes inside the
// triangle or on an edge.
LUZ_INLINE lanei packet_inside(lanef u, lanef v, lanef w, lanei active) {
    const lanef zero = (lanef)(0.0f);
    const lanei mixed = ((u < zero) | (v < zero) | (w < zero)) & ((u > zero) | (v > zero) | (w > zero));
    return ~mixed & active;
}

// packet_edge_functions, and the lanes of `active` inside (packet_inside). With double on the
// device, the exact-zero edge fallback in double, lane by lane, as triangle4_intersect does it.
#if defined(LUZ_DEVICE_HAS_FP64) && !defined(LUZ_REAL_IS_DOUBLE)
LUZ_INLINE lanei packet_edges(lanef ax, lanef ay, lanef bx, lanef by, lanef cx, lanef cy, lanei active, lanef* u,
                              lanef* v, lanef* w) {
    packet_edge_functions(ax, ay, bx, by, cx, cy, u, v, w);
    const lanef zero = (lanef)(0.0f);
    const int zero_lanes = packet_bits(((*u == zero) | (*v == zero) | (*w == zero)) & active);
    if (zero_lanes != 0) {
        for (int l = 0; l < LUZ_LANES; ++l) {
            if (!(zero_lanes & (1 << l))) continue;
            const double dax = LUZ_LANE_OF(ax, l), day = LUZ_LANE_OF(ay, l), dbx = LUZ_LANE_OF(bx, l);
            const double dby = LUZ_LANE_OF(by, l), dcx = LUZ_LANE_OF(cx, l), dcy = LUZ_LANE_OF(cy, l);
            LUZ_LANE_OF(*u, l) = (float)(dcx * dby - dcy * dbx);
            LUZ_LANE_OF(*v, l) = (float)(dax * dcy - day * dcx);
            LUZ_LANE_OF(*w, l) = (float)(dbx * day - dby * dax);
        }
    }
    return packet_inside(*u, *v, *w, active);
}
#else
LUZ_INLINE lanei packet_edges(lanef ax, lanef ay, lanef bx, lanef by, lanef cx, lanef cy, lanei active, lanef* u,
                              lanef* v, lanef* w) {
    packet_edge_functions(ax, ay, bx, by, cx, cy, u, v, w);
    return packet_inside(*u, *v, *w, active);
}
#endif

// triangle4_intersect, one triangle against the packet's lanes; returns the lanes hit in
// (tmin, tmax] with t and the barycentrics of p1 and p2.
#if LUZ_TRIANGLE_FP64 && !defined(LUZ_REAL_IS_DOUBLE)
// Lane by lane in double, as triangle4_intersect does for these scenes (geom/triangle_fp64.h),
// from the same permuted values the single-ray set-up gives each lane.
LUZ_INLINE lanei packet_triangle(const PacketRays* r, real3 p0, real3 p1, real3 p2, lanef tmax, lanei active,
                                 lanef* t_out, lanef* b1_out, lanef* b2_out) {
    lanef t = (lanef)(0.0f), b1 = (lanef)(0.0f), b2 = (lanef)(0.0f);
    lanei hit = (lanei)(0);
    const PacketRays q = *r;
    const lanef tm = tmax;
    const int on = packet_bits(active);
    for (int l = 0; l < LUZ_LANES; ++l) {
        if (!(on & (1 << l))) continue;
        const int kx = LUZ_ILANE_OF(q.kx, l), ky = LUZ_ILANE_OF(q.ky, l), kz = LUZ_ILANE_OF(q.kz, l);
        const float3 dl = make_float3(LUZ_LANE_OF(q.dx, l), LUZ_LANE_OF(q.dy, l), LUZ_LANE_OF(q.dz, l));
        const float3 o = make_float3(LUZ_LANE_OF(q.tox, l), LUZ_LANE_OF(q.toy, l), LUZ_LANE_OF(q.toz, l));
        const float3 d = make_float3(component(dl, kx), component(dl, ky), component(dl, kz));
        const float3 a = make_float3(component(p0, kx), component(p0, ky), component(p0, kz));
        const float3 b = make_float3(component(p1, kx), component(p1, ky), component(p1, kz));
        const float3 c = make_float3(component(p2, kx), component(p2, ky), component(p2, kz));
        if (triangle_hit_fp64(a, b, c, o, d, LUZ_LANE_OF(q.tmin, l), LUZ_LANE_OF(tm, l), &LUZ_LANE_OF(t, l),
                              &LUZ_LANE_OF(b1, l), &LUZ_LANE_OF(b2, l)))
            LUZ_ILANE_OF(hit, l) = -1;
    }
    *t_out = t;
    *b1_out = b1;
    *b2_out = b2;
    return hit;
}
#else
LUZ_INLINE lanei packet_triangle(const PacketRays* r, real3 p0, real3 p1, real3 p2, lanef tmax, lanei active,
                                 lanef* t_out, lanef* b1_out, lanef* b2_out) {
    lanef p0x, p0y, p0z, p1x, p1y, p1z, p2x, p2y, p2z;
    packet_vertex_axes(r, p0, &p0x, &p0y, &p0z);
    packet_vertex_axes(r, p1, &p1x, &p1y, &p1z);
    packet_vertex_axes(r, p2, &p2x, &p2y, &p2z);
    const lanef az_ = p0z - r->toz;
    const lanef bz_ = p1z - r->toz;
    const lanef cz_ = p2z - r->toz;
    const lanef ax = (p0x - r->tox) - az_ * r->sx;
    const lanef ay = (p0y - r->toy) - az_ * r->sy;
    const lanef bx = (p1x - r->tox) - bz_ * r->sx;
    const lanef by = (p1y - r->toy) - bz_ * r->sy;
    const lanef cx = (p2x - r->tox) - cz_ * r->sx;
    const lanef cy = (p2y - r->toy) - cz_ * r->sy;
    lanef u, v, w;
    const lanei inside = packet_edges(ax, ay, bx, by, cx, cy, active, &u, &v, &w);
    const lanef zero = (lanef)(0.0f);
    const lanef det = u + v + w;
    const lanef tt = u * (az_ * r->sz) + v * (bz_ * r->sz) + w * (cz_ * r->sz);
    const lanei pos = det > zero, neg = det < zero;
    const lanef lo = det * r->tmin, hi = det * (tmax * LUZ_TRIANGLE_TMAX_SLACK);
    const lanei in_range = (pos & (tt > lo) & (tt <= hi)) | (neg & (tt < lo) & (tt >= hi));
    lanei hit = inside & in_range;
    if (packet_bits(hit) == 0) return hit;
    const lanef inv = (lanef)(1.0f) / det;
    *t_out = tt * inv;
    hit &= *t_out <= tmax;
    *b1_out = v * inv;
    *b2_out = w * inv;
    return hit;
}
#endif

// sphere4_intersect, one sphere against the packet's lanes: the lanes hit in (tmin, tmax), with
// the nearest root.
#if LUZ_SPHERE_FP64 && !defined(LUZ_REAL_IS_DOUBLE)
// Lane by lane in double, as sphere4_intersect does for these scenes (geom/sphere_fp64.h).
LUZ_INLINE lanei packet_sphere(const PacketRays* p, real cx, real cy, real cz, real radius, lanef tmax, lanei active,
                               lanef* t_out) {
    lanef t = (lanef)(0.0f);
    lanei hit = (lanei)(0);
    const PacketRays q = *p;
    const lanef tm = tmax;
    const int on = packet_bits(active);
    for (int l = 0; l < LUZ_LANES; ++l) {
        if (!(on & (1 << l))) continue;
        const float3 o = make_float3(LUZ_LANE_OF(q.ox, l), LUZ_LANE_OF(q.oy, l), LUZ_LANE_OF(q.oz, l));
        const float3 d = make_float3(LUZ_LANE_OF(q.dx, l), LUZ_LANE_OF(q.dy, l), LUZ_LANE_OF(q.dz, l));
        if (sphere_root_fp64(cx, cy, cz, radius, o, d, LUZ_LANE_OF(q.tmin, l), LUZ_LANE_OF(tm, l), &LUZ_LANE_OF(t, l)))
            LUZ_ILANE_OF(hit, l) = -1;
    }
    *t_out = t;
    return hit;
}
#else
LUZ_INLINE lanei packet_sphere(const PacketRays* p, real cx, real cy, real cz, real radius, lanef tmax, lanei active,
                               lanef* t_out) {
    const lanef fx = p->ox - (lanef)(cx), fy = p->oy - (lanef)(cy), fz = p->oz - (lanef)(cz);
    const lanef b = (fx * p->dx + fy * p->dy) + fz * p->dz;
    const lanef k = b * p->inv_dd;
    const lanef lx = fx - k * p->dx, ly = fy - k * p->dy, lz = fz - k * p->dz;
    const lanef r = (lanef)(radius);
    const lanef disc = r * r - ((lx * lx + ly * ly) + lz * lz);
    const lanei ok = (disc >= (lanef)(0.0f)) & active;
    if (packet_bits(ok) == 0) return ok;
    const lanef ff = (fx * fx + fy * fy) + fz * fz, rr = r * r;
    const lanef c = ff - rr;
    const lanef q = -(b + copysign(sqrt(fmax(disc, (lanef)(0.0f)) * p->dd), b));
    const lanef t0 = c / q, t1 = q * p->inv_dd;
    const lanef tn = fmin(t0, t1), tf = fmax(t0, t1);
    const lanef dt = LUZ_GAMMA(8) * (ff + rr) / fabs(q);
    const lanef lo = fmax(p->tmin, dt);
    const lanei near_ok = ok & (tn > lo) & (tn < tmax);
    const lanei far_ok = ok & (tf > lo) & (tf < tmax);
    *t_out = select(tf, tn, near_ok);
    return near_ok | far_ok;
}
#endif

// One axis of packet_frustum: the least near distance and the greatest far distance any lane
// can have for the four children, from the bounds alone. Every lane computes (plane - o)·(1/d)
// in float; rounding is monotone, so the same two operations on the extreme o and 1/d bound
// every lane's result (which extreme depends on the sign of plane - o, and 1/d has one sign
// in every lane here).
LUZ_INLINE void frustum_axis(real4 lo, real4 hi, bool negative, real o_lo, real o_hi, real i_lo, real i_hi,
                             real4* near_lo, real4* far_hi) {
    const real4 near = negative ? hi : lo, far = negative ? lo : hi;
    const real4 dn = near - make_real4_s(negative ? o_lo : o_hi);
    const real4 df = far - make_real4_s(negative ? o_hi : o_lo);
    const real4 il = make_real4_s(i_lo), ih = make_real4_s(i_hi);
    *near_lo = select(dn * ih, dn * il, dn >= make_real4_s(0.0f));
    *far_hi = select(df * il, df * ih, df >= make_real4_s(0.0f));
}

// The children of node n that some lane of the packet may hit before tmax_hi (the greatest tmax
// of its lanes), as 4 bits: a child outside them is missed by every lane's own packet_box
// (node_intersect per lane), so skipping it changes nothing; a child inside them still gets the
// per-lane test. All 15 when the packet has no frustum (mixed signs or a parallel lane).
LUZ_INLINE int packet_frustum(LUZ_GLOBAL const LuzBvhNode* n, const PacketRays* p, real tmax_hi) {
    if (!p->frustum) return 15;
    real4 lx, fx, ly, fy, lz, fz;
    frustum_axis(R4(n->lo_x), R4(n->hi_x), p->sign & 1, p->o_lo[0], p->o_hi[0], p->i_lo[0], p->i_hi[0], &lx, &fx);
    frustum_axis(R4(n->lo_y), R4(n->hi_y), p->sign & 2, p->o_lo[1], p->o_hi[1], p->i_lo[1], p->i_hi[1], &ly, &fy);
    frustum_axis(R4(n->lo_z), R4(n->hi_z), p->sign & 4, p->o_lo[2], p->o_hi[2], p->i_lo[2], p->i_hi[2], &lz, &fz);
    // No operand is NaN (finite bounds and inverses, ±inf planes give ±inf): min/max, single
    // instructions, as in node_intersect.
    const real4 tnear = max(max(lx, ly), max(lz, make_real4_s(p->tmin_lo)));
    const real4 tfar = min(min(fx, fy), min(fz, make_real4_s(tmax_hi))) * LUZ_BOX_ROBUST;
    const real_mask4 hit = tnear <= tfar;
    return (hit.x & 1) | (hit.y & 2) | (hit.z & 4) | (hit.w & 8);
}

// node_intersect for child `c` of a node, all lanes: near distances, hit lanes in *hit.
LUZ_INLINE lanef packet_box(LUZ_GLOBAL const LuzBvhNode* n, int c, const PacketRays* p, lanef tmax, lanei* hit) {
    LUZ_GLOBAL const float* planes = (LUZ_GLOBAL const float*)n;  // 6 float4: lo xyz, hi xyz
    const real lox = planes[c], loy = planes[4 + c], loz = planes[8 + c];
    const real hix = planes[12 + c], hiy = planes[16 + c], hiz = planes[20 + c];
    lanef nx, fx, ny, fy, nz, fz;
    if (p->sign & 8) {  // coherent rays: the planes picked once for the packet, not per lane
        const int sg = p->sign;
        nx = (lanef)((sg & 1) ? hix : lox), fx = (lanef)((sg & 1) ? lox : hix);
        ny = (lanef)((sg & 2) ? hiy : loy), fy = (lanef)((sg & 2) ? loy : hiy);
        nz = (lanef)((sg & 4) ? hiz : loz), fz = (lanef)((sg & 4) ? loz : hiz);
    } else {
        nx = select((lanef)(lox), (lanef)(hix), p->negx), fx = select((lanef)(hix), (lanef)(lox), p->negx);
        ny = select((lanef)(loy), (lanef)(hiy), p->negy), fy = select((lanef)(hiy), (lanef)(loy), p->negy);
        nz = select((lanef)(loz), (lanef)(hiz), p->negz), fz = select((lanef)(hiz), (lanef)(loz), p->negz);
    }
    lanef tnx = (nx - p->ox) * p->idx, tfx = (fx - p->ox) * p->idx;
    lanef tny = (ny - p->oy) * p->idy, tfy = (fy - p->oy) * p->idy;
    lanef tnz = (nz - p->oz) * p->idz, tfz = (fz - p->oz) * p->idz;
    if (p->parallel != 0) {
        const lanef inf = (lanef)(INFINITY);
        if (p->parallel & 1) {
            tnx = select(tnx, select(inf, -inf, (lanef)(lox) <= p->ox), p->parx);
            tfx = select(tfx, select(-inf, inf, p->ox <= (lanef)(hix)), p->parx);
        }
        if (p->parallel & 2) {
            tny = select(tny, select(inf, -inf, (lanef)(loy) <= p->oy), p->pary);
            tfy = select(tfy, select(-inf, inf, p->oy <= (lanef)(hiy)), p->pary);
        }
        if (p->parallel & 4) {
            tnz = select(tnz, select(inf, -inf, (lanef)(loz) <= p->oz), p->parz);
            tfz = select(tfz, select(-inf, inf, p->oz <= (lanef)(hiz)), p->parz);
        }
    }
    const lanef tnear = fmax(fmax(tnx, tny), fmax(tnz, p->tmin));
    const lanef tfar = fmin(fmin(tfx, tfy), fmin(tfz, tmax)) * LUZ_BOX_ROBUST;
    *hit = tnear <= tfar;
    return tnear;
}

// packet_box for the eight lanes of one half of the packet (high: lanes 8..15, a 4×4 block's two
// bottom rows), as lane bits of the whole packet: node_intersect's arithmetic per lane, as in
// packet_box, on one float8 instead of a float16, so half the vector instructions, for the
// nodes that only lanes of one half reach (the any-hit walk; measured: -1.3 % kernel
// instructions on 3dbenchy, -1.5 % teapot_s12, -2.9 % balls_s4).
#if defined(__OPENCL_VERSION__)
// The lanes of an 8-wide comparison as 8 bits: packet_bits' way for one half.
#if defined(__AVX__)
LUZ_INLINE int half_bits(int8 m) { return __builtin_ia32_movmskps256((luz_v8sf)as_float8(m)); }
#else
LUZ_INLINE int half_bits(int8 m) {
    const int8 b8 = m & (int8)(1, 2, 4, 8, 16, 32, 64, 128);
    const int4 b4 = b8.lo | b8.hi;
    const int2 b2 = b4.lo | b4.hi;
    return b2.x | b2.y;
}
#endif

#define LUZ_HALF_OF(v) (high ? (v).hi : (v).lo)
LUZ_INLINE int packet_box_half(LUZ_GLOBAL const LuzBvhNode* n, int c, const PacketRays* p, bool high, lanef tmax16) {
    LUZ_GLOBAL const float* planes = (LUZ_GLOBAL const float*)n;
    const real lox = planes[c], loy = planes[4 + c], loz = planes[8 + c];
    const real hix = planes[12 + c], hiy = planes[16 + c], hiz = planes[20 + c];
    const float8 ox = LUZ_HALF_OF(p->ox), oy = LUZ_HALF_OF(p->oy), oz = LUZ_HALF_OF(p->oz);
    const float8 idx = LUZ_HALF_OF(p->idx), idy = LUZ_HALF_OF(p->idy), idz = LUZ_HALF_OF(p->idz);
    float8 nx, fx, ny, fy, nz, fz;
    if (p->sign & 8) {
        const int sg = p->sign;
        nx = (float8)((sg & 1) ? hix : lox), fx = (float8)((sg & 1) ? lox : hix);
        ny = (float8)((sg & 2) ? hiy : loy), fy = (float8)((sg & 2) ? loy : hiy);
        nz = (float8)((sg & 4) ? hiz : loz), fz = (float8)((sg & 4) ? loz : hiz);
    } else {
        const int8 negx = LUZ_HALF_OF(p->negx), negy = LUZ_HALF_OF(p->negy), negz = LUZ_HALF_OF(p->negz);
        nx = select((float8)(lox), (float8)(hix), negx), fx = select((float8)(hix), (float8)(lox), negx);
        ny = select((float8)(loy), (float8)(hiy), negy), fy = select((float8)(hiy), (float8)(loy), negy);
        nz = select((float8)(loz), (float8)(hiz), negz), fz = select((float8)(hiz), (float8)(loz), negz);
    }
    float8 tnx = (nx - ox) * idx, tfx = (fx - ox) * idx;
    float8 tny = (ny - oy) * idy, tfy = (fy - oy) * idy;
    float8 tnz = (nz - oz) * idz, tfz = (fz - oz) * idz;
    if (p->parallel != 0) {
        const float8 inf = (float8)(INFINITY);
        if (p->parallel & 1) {
            const int8 par = LUZ_HALF_OF(p->parx);
            tnx = select(tnx, select(inf, -inf, (float8)(lox) <= ox), par);
            tfx = select(tfx, select(-inf, inf, ox <= (float8)(hix)), par);
        }
        if (p->parallel & 2) {
            const int8 par = LUZ_HALF_OF(p->pary);
            tny = select(tny, select(inf, -inf, (float8)(loy) <= oy), par);
            tfy = select(tfy, select(-inf, inf, oy <= (float8)(hiy)), par);
        }
        if (p->parallel & 4) {
            const int8 par = LUZ_HALF_OF(p->parz);
            tnz = select(tnz, select(inf, -inf, (float8)(loz) <= oz), par);
            tfz = select(tfz, select(-inf, inf, oz <= (float8)(hiz)), par);
        }
    }
    const float8 tnear = fmax(fmax(tnx, tny), fmax(tnz, LUZ_HALF_OF(p->tmin)));
    const float8 tfar = fmin(fmin(tfx, tfy), fmin(tfz, LUZ_HALF_OF(tmax16))) * LUZ_BOX_ROBUST;
    const int bits = half_bits(tnear <= tfar);
    return high ? bits << 8 : bits;
}
#undef LUZ_HALF_OF
#else
// Compiled as C++ (the host tests, which have no float8): the whole packet's test, masked.
LUZ_INLINE int packet_box_half(LUZ_GLOBAL const LuzBvhNode* n, int c, const PacketRays* p, bool high, lanef tmax) {
    lanei hit;
    packet_box(n, c, p, tmax, &hit);
    return packet_bits(hit) & (high ? 0xff00 : 0x00ff);
}
#endif

// A triangle leaf's four vertex triples: triangle k's p0, p1, p2.
LUZ_INLINE void leaf_triangle(LUZ_GLOBAL const LuzTriangle4* b, int k, real3* p0, real3* p1, real3* p2) {
    *p0 = make_real3(LUZ_LANE(b->p0[0], k), LUZ_LANE(b->p0[1], k), LUZ_LANE(b->p0[2], k));
    *p1 = make_real3(LUZ_LANE(b->p1[0], k), LUZ_LANE(b->p1[1], k), LUZ_LANE(b->p1[2], k));
    *p2 = make_real3(LUZ_LANE(b->p2[0], k), LUZ_LANE(b->p2[1], k), LUZ_LANE(b->p2[2], k));
}

// The nearest sphere of leaf `first` (count of them) per lane of `active`, into hits and tmax.
LUZ_INLINE void packet_spheres_closest(const SceneData* s, const PacketRays* p, int first, int count, lanei active,
                                       lanef* tmax, Hit* hits) {
    LUZ_GLOBAL const LuzSphere4* b = &s->spheres[first];
    lanei found = (lanei)(0), best_k = (lanei)(0);
    lanef best_t = (lanef)(0.0f);
    for (int k = 0; k < count; ++k) {
        lanef t;
        const lanei hit = packet_sphere(p, LUZ_LANE(b->x, k), LUZ_LANE(b->y, k), LUZ_LANE(b->z, k), LUZ_LANE(b->r, k),
                                        *tmax, active, &t);
        const lanei better = hit & (~found | (t < best_t));  // ties: the lower slot (nearest_lane)
        best_t = select(best_t, t, better);
        best_k = select(best_k, (lanei)(k), better);
        found |= hit;
    }
    const int bits = packet_bits(found);
    for (int l = 0; l < LUZ_LANES; ++l) {
        if (!(bits & (1 << l))) continue;
        hits[l].t = LUZ_LANE_OF(best_t, l);
        hits[l].u = 0.0f;
        hits[l].v = 0.0f;
        hits[l].prim = (4 * first + LUZ_ILANE_OF(best_k, l)) * 4 + LUZ_KIND_SPHERE;
    }
    *tmax = select(*tmax, best_t, found);
}

// The nearest triangle of a leaf per lane, before the tie with the lane's current hit: the
// slot in the leaf (k), t and barycentrics, among the lanes `found`.
typedef struct PacketNearest {
    lanei found, k, source;
    lanef t, u, v;
} PacketNearest;

// The nearest of the count triangles of leaf `first` for each lane of `active` (nearest_lane's
// order: nearer, or as near with the smaller scene index), each lane skipping the triangle it
// leaves (Ray::leaves).
LUZ_INLINE PacketNearest packet_nearest_triangle(const SceneData* s, const PacketRays* p, int first, int count,
                                                 lanei active, lanef tmax) {
    LUZ_GLOBAL const LuzTriangle4* b = &s->triangles[first];
    PacketNearest n;
    n.found = n.k = n.source = (lanei)(0);
    n.t = n.u = n.v = (lanef)(0.0f);
    for (int k = 0; k < count; ++k) {
        real3 p0, p1, p2;
        leaf_triangle(b, k, &p0, &p1, &p2);
        lanef t, u, v;
        lanei hit = packet_triangle(p, p0, p1, p2, tmax, active, &t, &u, &v);
        if (packet_bits(hit) == 0) continue;
        hit &= p->leaves != (lanei)(4 * first + k);  // not for the lanes leaving it (Ray::leaves)
        const int source = s->triangle_shading[4 * first + k].source;
        const lanei better = hit & (~n.found | (t < n.t) | ((t == n.t) & ((lanei)(source) < n.source)));
        n.t = select(n.t, t, better);
        n.u = select(n.u, u, better);
        n.v = select(n.v, v, better);
        n.k = select(n.k, (lanei)(k), better);
        n.source = select(n.source, (lanei)(source), better);
        n.found |= hit;
    }
    return n;
}

// The nearest triangle of leaf `first` per lane of `active`, into hits and tmax.
LUZ_INLINE void packet_triangles_closest(const SceneData* s, PacketRays* p, int first, int count, lanei active,
                                         lanef* tmax, Hit* hits) {
    if (!p->tri_ready) packet_triangle_setup(p);
    const PacketNearest n = packet_nearest_triangle(s, p, first, count, active, *tmax);
    const int bits = packet_bits(n.found);
    for (int l = 0; l < LUZ_LANES; ++l) {
        if (!(bits & (1 << l))) continue;
        const real t = LUZ_LANE_OF(n.t, l);
        const int slot = 4 * first + LUZ_ILANE_OF(n.k, l);
        // A t equal to the lane's tmax ties with its current hit (leaf_intersect's rule).
        if (t == LUZ_LANE_OF(*tmax, l) && !triangle_wins_tie(s, slot, &hits[l])) continue;
        LUZ_LANE_OF(*tmax, l) = t;
        hits[l].t = t;
        hits[l].u = LUZ_LANE_OF(n.u, l);
        hits[l].v = LUZ_LANE_OF(n.v, l);
        hits[l].prim = slot * 4 + LUZ_KIND_TRIANGLE;
    }
}

// The closest hit of each lane of `lanes` in one leaf (leaf_intersect per lane): spheres and
// triangles sixteen wide, cones by the single-ray leaf test per lane.
LUZ_INLINE void packet_leaf_closest(const SceneData* s, const Ray* rays, PacketRays* p, int payload, int lanes,
                                    lanef* tmax, Hit* hits) {
    const int kind = (payload >> 2) & 3;
    const int count = (payload & 3) + 1;
    const int first = payload >> 4;
    if (LUZ_HAS_SPHERES && kind == LUZ_KIND_SPHERE) {
        packet_spheres_closest(s, p, first, count, packet_mask(lanes), tmax, hits);
        return;
    }
    if (LUZ_HAS_TRIANGLES && kind == LUZ_KIND_TRIANGLE) {
        packet_triangles_closest(s, p, first, count, packet_mask(lanes), tmax, hits);
        return;
    }
    for (int l = 0; l < LUZ_LANES; ++l) {
        if (!(lanes & (1 << l))) continue;
        TraversalRay tr = traversal_setup(&rays[l]);
        leaf_intersect(s, &rays[l], &tr, payload, false, &LUZ_LANE_OF(*tmax, l), &hits[l]);
    }
}

// The lanes of `active` that a sphere of leaf `first` blocks before their tmax, as bits.
LUZ_INLINE int packet_spheres_any(const SceneData* s, const PacketRays* p, int first, int count, lanei active,
                                  lanef tmax) {
    LUZ_GLOBAL const LuzSphere4* b = &s->spheres[first];
    lanei blocked = (lanei)(0);
    for (int k = 0; k < count; ++k) {
        lanef t;
        blocked |= packet_sphere(p, LUZ_LANE(b->x, k), LUZ_LANE(b->y, k), LUZ_LANE(b->z, k), LUZ_LANE(b->r, k), tmax,
                                 active & ~blocked, &t);
    }
    return packet_bits(blocked);
}

// The lanes of `active` that a triangle of leaf `first` blocks before their tmax, as bits.
LUZ_INLINE int packet_triangles_any(const SceneData* s, PacketRays* p, int first, int count, lanei active, lanef tmax) {
    if (!p->tri_ready) packet_triangle_setup(p);
    LUZ_GLOBAL const LuzTriangle4* b = &s->triangles[first];
    lanei blocked = (lanei)(0);
    for (int k = 0; k < count; ++k) {
        real3 p0, p1, p2;
        leaf_triangle(b, k, &p0, &p1, &p2);
        lanef t, u, v;
        const lanei hit = packet_triangle(p, p0, p1, p2, tmax, active & ~blocked, &t, &u, &v);
        // With no hit yet a t equal to tmax ties with the ray's end and loses (leaf_intersect).
        blocked |= hit & (t < tmax) & (p->leaves != (lanei)(4 * first + k));  // Ray::leaves
    }
    return packet_bits(blocked);
}

// The lanes of `lanes` that something in one leaf blocks before their tmax.
LUZ_INLINE int packet_leaf_any(const SceneData* s, const Ray* rays, PacketRays* p, int payload, int lanes, lanef tmax) {
    const int kind = (payload >> 2) & 3;
    const int count = (payload & 3) + 1;
    const int first = payload >> 4;
    if (LUZ_HAS_SPHERES && kind == LUZ_KIND_SPHERE)
        return packet_spheres_any(s, p, first, count, packet_mask(lanes), tmax);
    if (LUZ_HAS_TRIANGLES && kind == LUZ_KIND_TRIANGLE)
        return packet_triangles_any(s, p, first, count, packet_mask(lanes), tmax);
    int bits = 0;
    for (int l = 0; l < LUZ_LANES; ++l) {
        if (!(lanes & (1 << l))) continue;
        TraversalRay tr = traversal_setup(&rays[l]);
        real t = LUZ_LANE_OF(tmax, l);
        Hit h;
        h.prim = LUZ_NO_HIT;
        if (leaf_intersect(s, &rays[l], &tr, payload, false, &t, &h)) bits |= 1 << l;
    }
    return bits;
}

// The packet walks start from any node where lanes go alone (subtree_closest/_any), which the
// brute-force kernels do not have: they keep the single-ray queries (packet_trace.h).
#ifndef LUZ_BRUTE_FORCE
// The lanes of `bits` finish the subtree under `cur` alone (subtree_closest), each with its
// single-ray set-up, made once per walk at the lane's first time alone (measured: -3.2 % kernel
// instructions on 3dbenchy, -0.6 to -1.1 % on the SPD scenes): lone[l] once bit l of *lone_ready.
LUZ_INLINE void lanes_alone_closest(const SceneData* s, const Ray* rays, int cur, int bits, TraversalRay* lone,
                                    int* lone_ready, lanef* tmax, Hit* hits) {
    for (int l = 0; l < LUZ_LANES; ++l) {
        if (!(bits & (1 << l))) continue;
        if (!(*lone_ready & (1 << l))) {
            lone[l] = traversal_setup(&rays[l]);
            *lone_ready |= 1 << l;
        }
        subtree_closest(s, &rays[l], &lone[l], cur, false, &LUZ_LANE_OF(*tmax, l), &hits[l]);
    }
}

// The children of node n that lanes of `active` reach: their lanes (child_bits), their near
// distances (tn, NaN in the lanes that miss, so that those never pass a pop) and their slots in
// order[], nearest first by their nearest lane. Returns how many.
LUZ_INLINE int packet_children_by_distance(LUZ_GLOBAL const LuzBvhNode* n, const PacketRays* p, lanef tmax,
                                           lanei active, lanef* tn, int* child_bits, int* order) {
    real key[4];
    int hit_count = 0;
    const int maybe = packet_frustum(n, p, packet_max(select((lanef)(-INFINITY), tmax, active)));
    for (int c = 0; c < 4; ++c) {
        child_bits[c] = 0;
        if (!(maybe & (1 << c))) continue;
        lanei hit;
        tn[c] = packet_box(n, c, p, tmax, &hit);
        hit &= active;
        child_bits[c] = packet_bits(hit);
        if (child_bits[c] == 0) continue;
        tn[c] = select((lanef)(NAN), tn[c], hit);  // idle lanes never pass a pop
        key[c] = packet_min(select((lanef)(INFINITY), tn[c], hit));
        // Insertion by key, nearest first.
        int j = hit_count++;
        while (j > 0 && key[order[j - 1]] > key[c]) {
            order[j] = order[j - 1];
            --j;
        }
        order[j] = c;
    }
    return hit_count;
}

// The closest hit of each lane of `lanes` (finite rays; the planes already tested: *tmax and
// hits hold their result) in the BVH. Ordered like subtree_closest: the children a node's
// boxes pass are visited nearest first by their nearest lane; a popped entry keeps only the
// lanes whose box distance is still within their hit.
LUZ_INLINE void packet_closest(const SceneData* s, const Ray* rays, int lanes, real* tmax_lanes, Hit* hits) {
    PacketRays p = packet_setup(rays, lanes);
    lanef tmax = vload16(0, tmax_lanes);
    int stack_id[LUZ_BVH_STACK];
    lanef stack_t[LUZ_BVH_STACK];
    int sp = 0;
    int cur = s->g.root;
    int bits = lanes;
    TraversalRay lone[LUZ_LANES];  // a lane's single-ray set-up (lanes_alone_closest)
    int lone_ready = 0;
    for (;;) {
        if (popcount(bits) <= LUZ_PACKET_SINGLE_LANES) {
            lanes_alone_closest(s, rays, cur, bits, lone, &lone_ready, &tmax, hits);
        } else if (cur >= 0) {
            LUZ_GLOBAL const LuzBvhNode* n = &s->nodes[cur];
            lanef tn[4];
            int child_bits[4], order[4];
            const int hit_count = packet_children_by_distance(n, &p, tmax, packet_mask(bits), tn, child_bits, order);
            if (hit_count > 0) {
                for (int j = hit_count - 1; j > 0; --j) {  // far ones wait, nearest taken now
                    stack_id[sp] = n->child[order[j]];
                    stack_t[sp] = tn[order[j]];
                    ++sp;
                }
                cur = n->child[order[0]];
                bits = child_bits[order[0]];
                continue;
            }
        } else {
            packet_leaf_closest(s, rays, &p, ~cur, bits, &tmax, hits);
        }
        // Pop the next entry with a lane whose box distance is still within its hit.
        for (;;) {
            if (sp == 0) {
                vstore16(tmax, 0, tmax_lanes);
                return;
            }
            --sp;
            bits = packet_bits(stack_t[sp] <= tmax);
            if (bits != 0) break;
        }
        cur = stack_id[sp];
    }
}

// The lanes of `bits` that something in the subtree under `cur` blocks, each lane alone
// (subtree_any), with its single-ray set-up made once per walk as in lanes_alone_closest.
LUZ_INLINE int lanes_alone_any(const SceneData* s, const Ray* rays, int cur, int bits, TraversalRay* lone,
                               int* lone_ready, const real* tmax_lanes) {
    int blocked = 0;
    for (int l = 0; l < LUZ_LANES; ++l) {
        if (!(bits & (1 << l))) continue;
        if (!(*lone_ready & (1 << l))) {
            lone[l] = traversal_setup(&rays[l]);
            *lone_ready |= 1 << l;
        }
        Hit h;
        h.prim = LUZ_NO_HIT;
        if (subtree_any(s, &rays[l], &lone[l], cur, false, tmax_lanes[l], &h)) blocked |= 1 << l;
    }
    return blocked;
}

// The lanes of `bits` whose box of child c of node n they reach, as bits. Lanes of one half only
// (side 1: the low, 2: the high; after a split, often a 4×4 block's top or bottom rows) are
// tested eight wide.
LUZ_INLINE int packet_child_lanes(LUZ_GLOBAL const LuzBvhNode* n, int c, const PacketRays* p, int side, int bits,
                                  lanef tmax) {
    if (side == 1) return packet_box_half(n, c, p, false, tmax) & bits;
    if (side == 2) return packet_box_half(n, c, p, true, tmax) & bits;
    lanei hit;
    packet_box(n, c, p, tmax, &hit);
    return packet_bits(hit) & bits;
}

// The lanes of `lanes` (finite rays, planes already tested) that something in the BVH blocks
// before their tmax.
LUZ_INLINE int packet_any(const SceneData* s, const Ray* rays, int lanes, const real* tmax_lanes) {
    PacketRays p = packet_setup(rays, lanes);
    const lanef tmax = vload16(0, tmax_lanes);
    const real tmax_hi = packet_max(select((lanef)(-INFINITY), tmax, packet_mask(lanes)));
    int stack_id[LUZ_BVH_STACK], stack_bits[LUZ_BVH_STACK];
    int sp = 0;
    int cur = s->g.root;
    int bits = lanes;
    int blocked = 0;
    TraversalRay lone[LUZ_LANES];  // as in packet_closest: set up once per walk
    int lone_ready = 0;
    for (;;) {
        bits &= ~blocked;
        if (bits == 0) {
            // nothing to do here
        } else if (popcount(bits) <= LUZ_PACKET_SINGLE_LANES) {
            blocked |= lanes_alone_any(s, rays, cur, bits, lone, &lone_ready, tmax_lanes);
        } else if (cur >= 0) {
            LUZ_GLOBAL const LuzBvhNode* n = &s->nodes[cur];
            const int side = (bits & 0xff00) == 0 ? 1 : ((bits & 0x00ff) == 0 ? 2 : 0);
            int next = 0, next_bits = 0;  // a child id (a leaf's is negative) and its lanes
            const int maybe = packet_frustum(n, &p, tmax_hi);
            for (int c = 3; c >= 0; --c) {  // the lowest slot is taken now, the others pushed
                if (!(maybe & (1 << c))) continue;
                const int b = packet_child_lanes(n, c, &p, side, bits, tmax);
                if (b == 0) continue;
                if (next_bits != 0) {
                    stack_id[sp] = next;
                    stack_bits[sp] = next_bits;
                    ++sp;
                }
                next = n->child[c];
                next_bits = b;
            }
            if (next_bits != 0) {
                cur = next;
                bits = next_bits;
                continue;
            }
        } else {
            blocked |= packet_leaf_any(s, rays, &p, ~cur, bits, tmax);
            if ((lanes & ~blocked) == 0) return blocked;
        }
        for (;;) {
            if (sp == 0) return blocked;
            --sp;
            bits = stack_bits[sp] & ~blocked;
            if (bits != 0) break;
        }
        cur = stack_id[sp];
    }
}
#endif  // !LUZ_BRUTE_FORCE
