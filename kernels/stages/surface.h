// From a hit record to the surface the shading needs: the point, the normals (turned towards
// the incoming ray), the texture coordinates and the material.
#pragma once

#include "geom/cone.h"
#include "geom/instance.h"
#include "geom/offset.h"
#include "geom/sphere_fp64.h"
#include "geom/triangle_fp64.h"
#include "stages/features.h"
#include "stages/ray.h"
#include "stages/scene_data.h"

typedef struct Surface {
    real3 p;    // hit point
    real3 ng;   // geometric normal, unit, facing the incoming ray
    real3 ns;   // shading normal, unit, facing the incoming ray
    real3 err;  // the bound on p's rounding error, per coordinate (geom/offset.h: spawned rays)
    real2 uv;   // texture coordinates
    int material;
    bool entering;    // the ray met the geometric normal's front side (refraction: entering)
    int kind, index;  // the primitive
    real b1, b2;      // triangle barycentrics of p1 and p2
#if LUZ_HAS_INSTANCES
    int instance;  // the instance it was met in (Hit::instance), -1: world geometry
#endif
} Surface;

// The instance of a surface, as hit_instance is the hit's (no member without instances).
#if LUZ_HAS_INSTANCES
LUZ_INLINE int surface_instance(const Surface* sf) { return sf->instance; }
LUZ_INLINE void set_surface_instance(Surface* sf, int instance) { sf->instance = instance; }
#else
LUZ_INLINE int surface_instance(const Surface* sf) { return (void)sf, -1; }
LUZ_INLINE void set_surface_instance(Surface* sf, int instance) { (void)sf, (void)instance; }
#endif

// What a ray spawned off sf leaves (stages/ray.h, Ray::leaves): its triangle, as ~slot with the
// instance for an instance's. Other kinds are left by the offset alone (a sphere's far side is a
// real hit for a ray inside it, a cone's other wall too).
LUZ_INLINE int leaves_instance_of(const Surface* sf) {
    return LUZ_HAS_TRIANGLES && sf->kind == LUZ_KIND_TRIANGLE ? surface_instance(sf) : -1;
}
LUZ_INLINE int leaves_of(const Surface* sf) {
    const int slot = LUZ_HAS_TRIANGLES && sf->kind == LUZ_KIND_TRIANGLE ? sf->index : -1;
    return leaves_instance_of(sf) >= 0 ? ~slot : slot;
}
LUZ_INLINE void ray_leaves(Ray* r, const Surface* sf) { set_ray_leaves(r, leaves_of(sf), leaves_instance_of(sf)); }

// The point on a sphere hit at t, its outward normal in *n and its error bound in *err.
// Re-projected onto the sphere (pbrt does the same): o + t·d carries the error of t times |d|
// plus that of o; the projection leaves only the error of the sphere itself.
#if defined(__OPENCL_VERSION__) && LUZ_SPHERE_FP64 && !defined(LUZ_REAL_IS_DOUBLE)
LUZ_INLINE real3 sphere_hit_point(real4 sp, const Ray* r, real t, real3* n, real3* err) {
    const real3 p = sphere_point_fp64(sp, r->o, r->d, t, n);  // in double: scenes float cannot place
    *err = sphere_fp64_point_error(p, *n, sp.w);
    return p;
}
#else
LUZ_INLINE real3 sphere_hit_point(real4 sp, const Ray* r, real t, real3* n, real3* err) {
    *n = safe_normalize3(r->o + r->d * t - r4_xyz(sp));
    const real3 p = r4_xyz(sp) + *n * sp.w;
    *err = sphere_point_error(p, *n, sp.w);
    return p;
}
#endif

// Each shape's part of surface_at, one function per kind (as reference/ and pbrt-v4 split them):
// the point, its error bound, the material and the texture coordinates into *sf, the geometric
// normal (outward, not yet turned towards the ray) into *n; returns the shading normal.

LUZ_INLINE real3 sphere_surface_at(const SceneData* s, const Ray* r, const Hit* h, Surface* sf, real3* n) {
    const real4 sp = sphere_at(s, sf->index);
    sf->p = sphere_hit_point(sp, r, h->t, n, &sf->err);
    sf->material = s->sphere_material[sf->index];
    if (LUZ_HAS_TEXTURES) {
        const real3 d = *n;
        sf->uv = make_real2(0.5f + atan2(d.x, d.z) * (0.5f / LUZ_PI),
                            0.5f + asin(clamp(d.y, (real)-1, (real)1)) * (1.0f / LUZ_PI));
    }
    return *n;
}

// The interpolated vertex normal of a smooth triangle (its vertices' normals, taken to world
// space for an instance's triangle), or the face normal n where it has none or it vanishes. The
// normals are trusted over the winding (pbrt's rule): the face normal *n is turned to the shading
// normal's side before the two-sided flip in surface_at, so a clockwise face with outward normals
// (or a counter-clockwise one with inward normals) is lit, not turned away from the light with
// its shading normal.
LUZ_INLINE real3 triangle_shading_normal(const SceneData* s, LUZ_GLOBAL const LuzTriangleShading* sh,
                                         LUZ_GLOBAL const LuzInstance* inst, int material, real b0, const Hit* h,
                                         real3* n) {
    if (!(LUZ_HAS_SMOOTH_NORMALS || LUZ_HAS_GOURAUD) || sh->normal[0] < 0 ||
        s->materials[material].shading == LUZ_SHADE_FLAT)
        return *n;
    real3 n0 = R3(f4_xyz(s->normals[sh->normal[0]])), n1 = R3(f4_xyz(s->normals[sh->normal[1]])),
          n2 = R3(f4_xyz(s->normals[sh->normal[2]]));
    if (inst) instance_normals_to_world(inst, &n0, &n1, &n2);  // each as the flattened copy's
    const real3 interpolated = safe_normalize3(n0 * b0 + n1 * h->u + n2 * h->v);
    const real3 ns = dot3(interpolated, interpolated) > 0.0f ? interpolated : *n;
    if (dot3(*n, ns) < 0.0f) *n = -*n;
    return ns;
}

// A triangle's texture coordinates: its vertices' interpolated, or the barycentrics themselves.
LUZ_INLINE real2 triangle_uv(const SceneData* s, LUZ_GLOBAL const LuzTriangleShading* sh, real b0, const Hit* h) {
    if (sh->uv[0] < 0) return make_real2(h->u, h->v);
    const real2 t0 = R2(s->uvs[sh->uv[0]]), t1 = R2(s->uvs[sh->uv[1]]), t2 = R2(s->uvs[sh->uv[2]]);
    return t0 * b0 + t1 * h->u + t2 * h->v;
}

// A triangle's unit face normal: in double in the kernels whose triangles are tested in double
// (geom/triangle_fp64.h: the float cross product's squared length overflows at their sizes).
#if LUZ_TRIANGLES_IN_DOUBLE
LUZ_INLINE real3 triangle_face_normal(real3 p0, real3 p1, real3 p2) { return triangle_normal_fp64(p0, p1, p2); }
#else
LUZ_INLINE real3 triangle_face_normal(real3 p0, real3 p1, real3 p2) {
    return safe_normalize3(cross3(p1 - p0, p2 - p0));
}
#endif

LUZ_INLINE real3 triangle_surface_at(const SceneData* s, const Hit* h, Surface* sf, real3* n) {
    LUZ_GLOBAL const LuzTriangleShading* sh = &s->triangle_shading[sf->index];
    const real b0 = 1.0f - h->u - h->v;
    // From the barycentrics rather than o + t·d: the error is then relative to the vertices.
    real3 p0, p1, p2;
    triangle_at(s, sf->index, &p0, &p1, &p2);
    // An instance's triangle: its vertices in world space, as the flattened copy has them.
    LUZ_GLOBAL const LuzInstance* inst = LUZ_HAS_INSTANCES && hit_instance(h) >= 0 ? &s->instances[hit_instance(h)] : 0;
    real3 object = make_real3_s(0.0f);  // Σ|b_i·p_i| in object space (an instance's vertex roundings)
    if (inst) {
        object = fabs(p0 * b0) + fabs(p1 * h->u) + fabs(p2 * h->v);
        instance_triangle_to_world(inst, &p0, &p1, &p2);
    }
    sf->p = p0 * b0 + p1 * h->u + p2 * h->v;
    // The point's own error (geom/offset.h): rays spawned here skip this triangle (Ray::leaves).
    sf->err = triangle_own_point_error(p0, p1, p2, b0, h->u, h->v);
    *n = triangle_face_normal(p0, p1, p2);
    if (inst) {
        sf->err += instance_point_error(inst, sf->p) + instance_vertices_error(inst, object);
        if (inst->mirrors) *n = -*n;  // the flattened copy's winding is swapped
    }
    sf->material = sh->material;
    const real3 ns = triangle_shading_normal(s, sh, inst, sf->material, b0, h, n);
    if (LUZ_HAS_TEXTURES) sf->uv = triangle_uv(s, sh, b0, h);
    return ns;
}

LUZ_INLINE real3 cone_surface_at(const SceneData* s, const Ray* r, const Hit* h, Surface* sf, real3* n) {
    const real4 base = R4(s->cones[sf->index].base), apex = R4(s->cones[sf->index].apex);
    sf->p = cone_surface(base, apex, r->o + r->d * h->t, n);
    sf->err = cone_point_error(r4_xyz(base), r4_xyz(apex), base.w, apex.w);
    sf->material = s->cone_material[sf->index];
    sf->uv = make_real2(0.0f, h->v);
    return *n;
}

LUZ_INLINE real3 plane_surface_at(const SceneData* s, const Ray* r, const Hit* h, Surface* sf, real3* n) {
    LUZ_GLOBAL const LuzPlane* pl = &s->planes[sf->index];
    *n = R3(f4_xyz(pl->normal));
    const real3 p = r->o + r->d * h->t;
    sf->p = p - *n * (dot3(*n, p) - pl->normal.w);  // onto the plane
    sf->err = plane_point_error(sf->p);             // the projection leaves the error of <n, p> − w
    sf->material = pl->material;
    if (LUZ_HAS_TEXTURES)
        sf->uv = make_real2(dot3(sf->p, R3(f4_xyz(pl->u_axis))) + pl->u_axis.w,
                            dot3(sf->p, R3(f4_xyz(pl->v_axis))) + pl->v_axis.w);
    return *n;
}

// A kind the kernel has no code for (never met: its primitives are not in the kernel's scene).
LUZ_INLINE real3 unknown_surface_at(const Ray* r, const Hit* h, Surface* sf, real3* n) {
    sf->p = r->o + r->d * h->t;
    sf->err = (fabs(r->o) + fabs(sf->p)) * LUZ_GAMMA(8);
    sf->material = 0;
    return *n;
}

LUZ_INLINE Surface surface_at(const SceneData* s, const Ray* r, const Hit* h) {
    Surface sf;
    sf.kind = h->prim & 3;
    sf.index = h->prim >> 2;
    set_surface_instance(&sf, hit_instance(h));
    sf.b1 = h->u;
    sf.b2 = h->v;
    sf.uv = make_real2(0.0f, 0.0f);
    real3 n = make_real3(0.0f, 0.0f, 1.0f);
    real3 ns;
    if (LUZ_HAS_SPHERES && sf.kind == LUZ_KIND_SPHERE)
        ns = sphere_surface_at(s, r, h, &sf, &n);
    else if (LUZ_HAS_TRIANGLES && sf.kind == LUZ_KIND_TRIANGLE)
        ns = triangle_surface_at(s, h, &sf, &n);
    else if (LUZ_HAS_CONES && sf.kind == LUZ_KIND_CONE)
        ns = cone_surface_at(s, r, h, &sf, &n);
    else if (LUZ_HAS_PLANES && sf.kind == LUZ_KIND_PLANE)
        ns = plane_surface_at(s, r, h, &sf, &n);
    else
        ns = unknown_surface_at(r, h, &sf, &n);
    // Triangles float cannot place (geom/triangle_fp64.h): t came from the test in double, and
    // the point along the ray is within ulps of |o| + |t·d|, where the float barycentrics times
    // vertices at 1e8 slide it units along the plane. An instance's t is the world ray's (its
    // object-space ray keeps the parameter), met by that ray carried into the mesh's space.
    if (LUZ_TRIANGLES_IN_DOUBLE && LUZ_HAS_TRIANGLES && sf.kind == LUZ_KIND_TRIANGLE) {
        sf.p = r->o + r->d * h->t;
        sf.err = triangle_ray_point_error(r->o, r->d, h->t);
        if (LUZ_HAS_INSTANCES && hit_instance(h) >= 0)
            sf.err += instance_ray_point_error(&s->instances[hit_instance(h)], r->o, r->d, h->t);
    }
    // Every surface is two-sided: the geometric side the ray came from turns both normals
    // towards it (scene.h), so an interpolated normal never flips on its own at a silhouette
    // (on smooth triangles n is already on the shading normal's side, above).
    sf.entering = dot3(n, r->d) < 0.0f;
    sf.ng = sf.entering ? n : -n;
    sf.ns = sf.entering ? ns : -ns;
    return sf;
}
