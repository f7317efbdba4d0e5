// A medium-sized test kernel (a few hundred lines): a brute-force ray caster over spheres and
// triangles with Blinn-Phong shading, shadow rays and a bounded mirror bounce. It is what the
// start-up measurement builds as "medium", and the cache test checks its hit distances against
// the host's, so that a program from a cached binary is shown to compute, not just to load.
//
// Buffers: spheres as float4 (xyz centre, w radius); triangles as three float4 vertices each;
// rays as two float4 (origin xyz + tmin, direction xyz + tmax). Output per ray: the hit record
// (t, primitive id) and a shaded colour.

#include "test/medium_math.h"

#define MEDIUM_MAX_BOUNCES 4
#define MEDIUM_NO_HIT (-1)
#define MEDIUM_KIND_SPHERE 0
#define MEDIUM_KIND_TRIANGLE 1

typedef struct MediumHit {
    float t;
    int prim;  // index * 2 + kind, or MEDIUM_NO_HIT
    float u, v;
} MediumHit;

typedef struct MediumScene {
    __global const float4* spheres;
    int sphere_count;
    __global const float4* triangles;  // three per triangle
    int triangle_count;
    float3 light_position;
    float3 light_colour;
    float3 ambient;
    float3 background;
} MediumScene;

// ---------------------------------------------------------------------------------------------
// Intersection

// The stable quadratic: q = -(b + sign(b)·sqrt(disc))/2, roots q/a and c/q, so that a grazing
// or distant hit keeps its precision.
inline bool medium_sphere_hit(float4 sphere, float3 o, float3 d, float tmin, float tmax, float* t_out) {
    const float3 oc = o - sphere.xyz;
    const float a = dot(d, d);
    const float b = 2.0f * dot(oc, d);
    const float c = dot(oc, oc) - sphere.w * sphere.w;
    const float disc = b * b - 4.0f * a * c;
    if (disc < 0.0f || a == 0.0f) return false;
    const float root = sqrt(disc);
    const float q = -0.5f * (b + (b >= 0.0f ? root : -root));
    float t0 = q / a;
    float t1 = q != 0.0f ? c / q : t0;
    if (t0 > t1) {
        const float s = t0;
        t0 = t1;
        t1 = s;
    }
    if (t0 > tmin && t0 < tmax) {
        *t_out = t0;
        return true;
    }
    if (t1 > tmin && t1 < tmax) {
        *t_out = t1;
        return true;
    }
    return false;
}

// Möller–Trumbore, with u and v the barycentrics of p1 and p2.
inline bool medium_triangle_hit(float3 p0, float3 p1, float3 p2, float3 o, float3 d, float tmin, float tmax,
                                float* t_out, float* u_out, float* v_out) {
    const float3 e1 = p1 - p0;
    const float3 e2 = p2 - p0;
    const float3 pv = cross(d, e2);
    const float det = dot(e1, pv);
    if (fabs(det) < 1e-12f) return false;
    const float inv = 1.0f / det;
    const float3 tv = o - p0;
    const float u = dot(tv, pv) * inv;
    if (u < 0.0f || u > 1.0f) return false;
    const float3 qv = cross(tv, e1);
    const float v = dot(d, qv) * inv;
    if (v < 0.0f || u + v > 1.0f) return false;
    const float t = dot(e2, qv) * inv;
    if (t <= tmin || t >= tmax) return false;
    *t_out = t;
    *u_out = u;
    *v_out = v;
    return true;
}

// The slab test, used to skip the triangle list when the ray misses its bounding box.
inline bool medium_box_hit(float3 lo, float3 hi, float3 o, float3 inv_d, float tmin, float tmax) {
    const float3 t0 = (lo - o) * inv_d;
    const float3 t1 = (hi - o) * inv_d;
    const float3 near = fmin(t0, t1);
    const float3 far = fmax(t0, t1);
    const float enter = fmax(fmax(near.x, near.y), fmax(near.z, tmin));
    const float leave = fmin(fmin(far.x, far.y), fmin(far.z, tmax));
    return enter <= leave;
}

inline void medium_triangle_bounds(const MediumScene* s, float3* lo, float3* hi) {
    *lo = (float3)(INFINITY);
    *hi = (float3)(-INFINITY);
    for (int i = 0; i < 3 * s->triangle_count; ++i) {
        *lo = fmin(*lo, s->triangles[i].xyz);
        *hi = fmax(*hi, s->triangles[i].xyz);
    }
}

// The closest hit in (tmin, tmax).
inline MediumHit medium_closest(const MediumScene* s, float3 o, float3 d, float tmin, float tmax) {
    MediumHit hit = {tmax, MEDIUM_NO_HIT, 0.0f, 0.0f};
    for (int i = 0; i < s->sphere_count; ++i) {
        float t;
        if (medium_sphere_hit(s->spheres[i], o, d, tmin, hit.t, &t)) {
            hit.t = t;
            hit.prim = i * 2 + MEDIUM_KIND_SPHERE;
        }
    }
    if (s->triangle_count > 0) {
        float3 lo, hi;
        medium_triangle_bounds(s, &lo, &hi);
        if (medium_box_hit(lo, hi, o, medium_safe_inverse(d), tmin, hit.t)) {
            for (int i = 0; i < s->triangle_count; ++i) {
                float t, u, v;
                const float3 p0 = s->triangles[3 * i].xyz;
                const float3 p1 = s->triangles[3 * i + 1].xyz;
                const float3 p2 = s->triangles[3 * i + 2].xyz;
                if (medium_triangle_hit(p0, p1, p2, o, d, tmin, hit.t, &t, &u, &v)) {
                    hit.t = t;
                    hit.prim = i * 2 + MEDIUM_KIND_TRIANGLE;
                    hit.u = u;
                    hit.v = v;
                }
            }
        }
    }
    if (hit.prim == MEDIUM_NO_HIT) hit.t = INFINITY;
    return hit;
}

// Any hit in (tmin, tmax): the shadow ray's question.
inline bool medium_occluded(const MediumScene* s, float3 o, float3 d, float tmin, float tmax) {
    for (int i = 0; i < s->sphere_count; ++i) {
        float t;
        if (medium_sphere_hit(s->spheres[i], o, d, tmin, tmax, &t)) return true;
    }
    for (int i = 0; i < s->triangle_count; ++i) {
        float t, u, v;
        if (medium_triangle_hit(s->triangles[3 * i].xyz, s->triangles[3 * i + 1].xyz, s->triangles[3 * i + 2].xyz, o, d,
                                tmin, tmax, &t, &u, &v))
            return true;
    }
    return false;
}

// ---------------------------------------------------------------------------------------------
// Surfaces and shading

inline float3 medium_normal(const MediumScene* s, const MediumHit* h, float3 p) {
    const int index = h->prim / 2;
    if ((h->prim & 1) == MEDIUM_KIND_SPHERE) return normalize(p - s->spheres[index].xyz);
    const float3 p0 = s->triangles[3 * index].xyz;
    const float3 p1 = s->triangles[3 * index + 1].xyz;
    const float3 p2 = s->triangles[3 * index + 2].xyz;
    return normalize(cross(p1 - p0, p2 - p0));
}

// A material from the primitive id: spheres alternate between a diffuse and a shiny one,
// triangles are a matte floor with a checker from the barycentrics.
typedef struct MediumMaterial {
    float3 kd, ks;
    float shininess;
    float mirror;
} MediumMaterial;

inline MediumMaterial medium_material(const MediumHit* h) {
    MediumMaterial m;
    if ((h->prim & 1) == MEDIUM_KIND_SPHERE) {
        const bool shiny = ((h->prim / 2) & 1) != 0;
        m.kd = shiny ? (float3)(0.2f, 0.2f, 0.25f) : (float3)(0.7f, 0.3f, 0.2f);
        m.ks = shiny ? (float3)(0.6f) : (float3)(0.1f);
        m.shininess = shiny ? 80.0f : 10.0f;
        m.mirror = shiny ? 0.5f : 0.0f;
    } else {
        const int checker = ((int)floor(h->u * 8.0f) + (int)floor(h->v * 8.0f)) & 1;
        m.kd = checker ? (float3)(0.8f) : (float3)(0.1f);
        m.ks = (float3)(0.0f);
        m.shininess = 1.0f;
        m.mirror = 0.0f;
    }
    return m;
}

inline float3 medium_local(const MediumScene* s, const MediumMaterial* m, float3 p, float3 n, float3 view) {
    float3 colour = s->ambient * m->kd;
    const float3 to_light = s->light_position - p;
    const float distance = length(to_light);
    const float3 l = to_light / distance;
    const float n_dot_l = dot(n, l);
    if (n_dot_l <= 0.0f) return colour;
    const float3 origin = medium_offset(p, n);
    if (medium_occluded(s, origin, l, 0.0f, distance)) return colour;
    const float3 h = normalize(l + view);
    const float spec = pow(fmax(dot(n, h), 0.0f), m->shininess);
    colour += s->light_colour * (m->kd * n_dot_l + m->ks * spec);
    return colour;
}

// The eye ray and up to MEDIUM_MAX_BOUNCES - 1 mirror bounces, iteratively (no recursion in
// OpenCL C): the weight carries the product of the mirror coefficients.
inline float3 medium_shade(const MediumScene* s, float3 o, float3 d, float tmin, float tmax, MediumHit* first) {
    float3 colour = (float3)(0.0f);
    float3 weight = (float3)(1.0f);
    for (int bounce = 0; bounce < MEDIUM_MAX_BOUNCES; ++bounce) {
        const MediumHit h = medium_closest(s, o, d, tmin, tmax);
        if (bounce == 0) *first = h;
        if (h.prim == MEDIUM_NO_HIT) {
            colour += weight * s->background;
            break;
        }
        const float3 p = o + d * h.t;
        float3 n = medium_normal(s, &h, p);
        const float3 unit_d = normalize(d);
        if (dot(n, unit_d) > 0.0f) n = -n;  // the side the ray came from
        const MediumMaterial m = medium_material(&h);
        colour += weight * (1.0f - m.mirror) * medium_local(s, &m, p, n, -unit_d);
        if (m.mirror <= 0.0f) break;
        weight *= m.mirror;
        if (medium_max3(weight) < 1e-3f) break;
        o = medium_offset(p, n);
        d = medium_reflect(unit_d, n);
        tmin = 0.0f;
        tmax = INFINITY;
    }
    return colour;
}

// ---------------------------------------------------------------------------------------------
// Entry point

__kernel void medium_trace(__global const float4* spheres, int sphere_count, __global const float4* triangles,
                           int triangle_count, __global const float4* rays, int ray_count, float4 light_position,
                           float4 light_colour, __global float4* hits, __global float4* colours) {
    const int i = (int)get_global_id(0);
    if (i >= ray_count) return;
    MediumScene s;
    s.spheres = spheres;
    s.sphere_count = sphere_count;
    s.triangles = triangles;
    s.triangle_count = triangle_count;
    s.light_position = light_position.xyz;
    s.light_colour = light_colour.xyz;
    s.ambient = (float3)(0.05f);
    s.background = (float3)(0.1f, 0.1f, 0.15f);

    const float4 origin = rays[2 * i];
    const float4 direction = rays[2 * i + 1];
    MediumHit first;
    const float3 c = medium_shade(&s, origin.xyz, direction.xyz, origin.w, direction.w, &first);
    hits[i] = (float4)(first.t, (float)first.prim, first.u, first.v);
    colours[i] = (float4)(medium_tonemap(c), 1.0f);
}
