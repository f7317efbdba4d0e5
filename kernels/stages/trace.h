// The seed's ray tracer for one eye ray, without recursion: an explicit private stack of rays
// with their accumulated RGB weights. Each popped ray is intersected and shaded; its mirror and
// transmitted children are pushed while the depth limit allows (eye ray = depth 1) and their
// weight is worth it. The colour is Σ weight·w_local·local over the tree — the recursion
// I = w_local·local + w_mirror·I_mirror + w_trans·I_trans unrolled.
#pragma once

#include "shade/directions.h"
#include "stages/shade.h"

typedef struct StackRay {
    real3 o, d, weight;
    int depth;
    int leaves, leaves_instance;  // what the ray leaves (stages/ray.h, Ray::leaves), -1: nothing
} StackRay;

// Stack entry e is a ray spawned off sf, leaving it.
LUZ_INLINE void stack_ray_leaves(StackRay* e, const Surface* sf) {
    e->leaves = leaves_of(sf);
    e->leaves_instance = leaves_instance_of(sf);
}

typedef struct RayCounters {
    uint eye, eye_hit, shadow, reflected, refracted;
} RayCounters;

LUZ_INLINE bool worth_tracing(const SceneData* s, real3 weight) {
    const real w = max3(weight);
    if (LUZ_HAS_CUTOFF && !(w >= s->g.cutoff)) return false;
    return w > 0.0f;
}

// The origin of a child ray leaving sf in direction dir: spawn_origin, or where the caller has
// already offset sf's point to both sides of ng (sides[0] along ng, sides[1] against it: the
// packet kernel's shadow-ray origins, stages/packet_trace.h), the one of them spawn_origin
// would compute, the same bits.
LUZ_INLINE real3 child_origin(const Surface* sf, real3 dir, const real3* sides) {
    if (sides) return dot3(dir, sf->ng) >= 0.0f ? sides[0] : sides[1];
    return spawn_origin(sf->p, sf->ng, sf->err, dir);
}

// Pushes the mirror and transmitted children of a shaded hit (ray r, surface sf, material m,
// the ray's weight and depth) while the depth limit allows and their weight is worth it; sides
// as child_origin's (0: none; spawn_children below).
LUZ_INLINE void spawn_children_from(const SceneData* s, const Ray* r, const Surface* sf,
                                    LUZ_GLOBAL const LuzMaterial* m, real3 weight, int depth, StackRay* stack,
                                    int* sp_io, RayCounters* counts, const real3* sides) {
    if (!LUZ_HAS_SECONDARY_RAYS || depth >= s->g.max_depth) return;
    int sp = *sp_io;
    real3 mirror_weight = R3(f4_xyz(m->w_mirror));
    if ((LUZ_HAS_REFRACTION || LUZ_HAS_STRAIGHT_TRANSMISSION) && m->transmission != LUZ_TRANS_NONE) {
        real3 dir = r->d;
        bool transmitted = true;
        if (LUZ_HAS_REFRACTION && m->transmission == LUZ_TRANS_REFRACT) {
            // ks.w holds ior/ior_outside; η = ηi/ηr.
            const real eta = sf->entering ? 1.0f / m->ks.w : m->ks.w;
            transmitted = refract_direction(r->d, sf->ns, eta, &dir);
            dir = safe_normalize3(dir);                                 // unit again (rounding), as V = −D assumes
            if (!transmitted) mirror_weight += R3(f4_xyz(m->w_trans));  // total internal reflection
        }
        const real3 w = weight * R3(f4_xyz(m->w_trans));
        if (transmitted && worth_tracing(s, w) && sp < LUZ_RAY_STACK) {
            stack[sp].o = child_origin(sf, dir, sides);
            stack[sp].d = dir;
            stack[sp].weight = w;
            stack[sp].depth = depth + 1;
            stack_ray_leaves(&stack[sp], sf);
            ++sp;
            ++counts->refracted;
        }
    }
    if (LUZ_HAS_REFLECTION) {
        const real3 w = weight * mirror_weight;
        if (worth_tracing(s, w) && sp < LUZ_RAY_STACK) {  // the host sizes the stack: never false
            const real3 dir = safe_normalize3(reflect_direction(r->d, sf->ns));
            stack[sp].o = child_origin(sf, dir, sides);
            stack[sp].d = dir;
            stack[sp].weight = w;
            stack[sp].depth = depth + 1;
            stack_ray_leaves(&stack[sp], sf);
            ++sp;
            ++counts->reflected;
        }
    }
    *sp_io = sp;
}
LUZ_INLINE void spawn_children(const SceneData* s, const Ray* r, const Surface* sf, LUZ_GLOBAL const LuzMaterial* m,
                               real3 weight, int depth, StackRay* stack, int* sp_io, RayCounters* counts) {
    spawn_children_from(s, r, sf, m, weight, depth, stack, sp_io, counts, 0);
}

// The ray on top of a stack, for the pixel of `eye`.
LUZ_INLINE Ray stack_ray(const StackRay* e, const Ray* eye) {
    Ray r;
    r.o = e->o;
    r.d = e->d;
    r.tmin = 0.0f;
    r.tmax = INFINITY;
    r.px = eye->px;
    r.py = eye->py;
    set_ray_leaves(&r, e->leaves, e->leaves_instance);
    return r;
}

// KernelConfig::primary_only (luz render --primary-only, a benchmark of the eye rays alone):
// a hit shows its material's diffuse colour, a miss the background.
LUZ_INLINE real3 primary_colour(const SceneData* s, const Hit* h) {
    if (h->prim == LUZ_NO_HIT) return R3(f4_xyz(s->g.background));
    return R3(f4_xyz(s->materials[primitive_material(s, h->prim & 3, h->prim >> 2)].kd));
}

LUZ_INLINE real3 trace_eye_ray(const SceneData* s, const Ray* eye, RayCounters* counts) {
    ++counts->eye;
    if (LUZ_PRIMARY_ONLY) {
        Hit eye_hit;
        if (intersect_closest(s, eye, LUZ_HAS_MASK, &eye_hit)) ++counts->eye_hit;
        return primary_colour(s, &eye_hit);
    }
    StackRay stack[LUZ_RAY_STACK];
    int sp = 0;
    stack[sp].o = eye->o;
    stack[sp].d = eye->d;
    stack[sp].weight = make_real3_s(1.0f);
    stack[sp].depth = 1;
    stack[sp].leaves = stack[sp].leaves_instance = -1;
    ++sp;
    real3 colour = make_real3_s(0.0f);
    while (sp > 0) {
        --sp;
        const Ray r = stack_ray(&stack[sp], eye);
        const real3 weight = stack[sp].weight;
        const int depth = stack[sp].depth;

        Hit h;
        if (!intersect_closest(s, &r, LUZ_HAS_MASK, &h)) {
            colour += weight * R3(f4_xyz(s->g.background));
            continue;
        }
        if (depth == 1) ++counts->eye_hit;
        const Surface sf = surface_at(s, &r, &h);
        LUZ_GLOBAL const LuzMaterial* m = &s->materials[sf.material];
        colour += weight * R3(f4_xyz(m->w_local)) * shade_local(s, &sf, &r, &counts->shadow);
        spawn_children(s, &r, &sf, m, weight, depth, stack, &sp, counts);
    }
    return colour;
}
