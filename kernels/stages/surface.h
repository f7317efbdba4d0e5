// From a hit record to the surface the shading needs: the point, the normals (turned towards
// the incoming ray), the texture coordinates and the material.
#pragma once

#include "geom/cone.h"
#include "geom/instance.h"
#include "geom/offset.h"
#include "geom/sphere_fp64.h"
#include "stages/features.h"
#include "stages/ray.h"
#include "stages/scene_data.h"

typedef struct Surface {
    real3 p;        // hit point
    real3 ng;       // geometric normal, unit, facing the incoming ray
    real3 ns;       // shading normal, unit, facing the incoming ray
    real3 err;      // the bound on p's rounding error, per coordinate (geom/offset.h: spawned rays)
    real2 uv;       // texture coordinates
    int material;
    bool entering;   // the ray met the geometric normal's front side (refraction: entering)
    int kind, index; // the primitive
    real b1, b2;    // triangle barycentrics of p1 and p2
} Surface;

LUZ_INLINE Surface surface_at(const SceneData* s, const Ray* r, const Hit* h) {
    Surface sf;
    sf.kind = h->prim & 3;
    sf.index = h->prim >> 2;
    sf.b1 = h->u;
    sf.b2 = h->v;
    sf.uv = make_real2(0.0f, 0.0f);
    real3 n = make_real3(0.0f, 0.0f, 1.0f);
    real3 ns;
    switch (sf.kind) {
#if LUZ_HAS_SPHERES
    case LUZ_KIND_SPHERE: {
        const real4 sp = sphere_at(s, sf.index);
        const real3 c = sp.xyz;
        // Re-project the hit onto the sphere (pbrt does the same): o + t·d carries the error of t
        // times |d| plus that of o; the projection leaves only the error of the sphere itself.
#if defined(__OPENCL_VERSION__) && LUZ_SPHERE_FP64 && !defined(LUZ_DOUBLE)
        sf.p = sphere_point_fp64(sp, r->o, r->d, h->t, &n);  // in double: scenes float cannot place
        sf.err = sphere_fp64_point_error(sf.p, n, sp.w);
#else
        n = safe_normalize3(r->o + r->d * h->t - c);
        sf.p = c + n * sp.w;
        sf.err = sphere_point_error(sf.p, n, sp.w);
#endif
        ns = n;
        sf.material = s->sphere_material[sf.index];
#if LUZ_HAS_TEXTURES
        sf.uv = make_real2(0.5f + atan2(n.x, n.z) * (0.5f / LUZ_PI), 0.5f + asin(clamp(n.y, (real)-1, (real)1)) * (1.0f / LUZ_PI));
#endif
        break;
    }
#endif
#if LUZ_HAS_TRIANGLES
    case LUZ_KIND_TRIANGLE: {
        __global const LuzTriangleShading* sh = &s->triangle_shading[sf.index];
        const real b0 = 1.0f - h->u - h->v;
        // From the barycentrics rather than o + t·d: the error is then relative to the vertices.
        real3 p0, p1, p2;
        triangle_at(s, sf.index, &p0, &p1, &p2);
#if LUZ_HAS_INSTANCES
        // An instance's triangle: its vertices in world space, as the flattened copy has them.
        __global const LuzInstance* inst = h->instance >= 0 ? &s->instances[h->instance] : 0;
        if (inst) instance_triangle_to_world(inst, &p0, &p1, &p2);
#endif
        sf.p = p0 * b0 + p1 * h->u + p2 * h->v;
        // Relative to the vertices' largest coordinate, in every direction (geom/offset.h: the
        // triangle test keeps no t-error margin, so the re-test's error is what must be cleared).
        sf.err = triangle_point_error(p0, p1, p2);
        n = safe_normalize3(cross3(p1 - p0, p2 - p0));
#if LUZ_HAS_INSTANCES
        if (inst) {
            sf.err += instance_point_error(inst, sf.p);
            if (inst->mirrors) n = -n;  // the flattened copy's winding is swapped
        }
#endif
        ns = n;
        sf.material = sh->material;
#if LUZ_HAS_SMOOTH_NORMALS || LUZ_HAS_GOURAUD
        if (sh->normal[0] >= 0 && s->materials[sf.material].shading != LUZ_SHADE_FLAT) {
            real3 n0 = R3(s->normals[sh->normal[0]].xyz), n1 = R3(s->normals[sh->normal[1]].xyz),
                  n2 = R3(s->normals[sh->normal[2]].xyz);
#if LUZ_HAS_INSTANCES
            if (inst) instance_normals_to_world(inst, &n0, &n1, &n2);  // each as the flattened copy's
#endif
            const real3 interpolated = safe_normalize3(n0 * b0 + n1 * h->u + n2 * h->v);
            if (dot3(interpolated, interpolated) > 0.0f) ns = interpolated;
            // The normals are trusted over the winding (pbrt's rule): the face normal is turned to
            // the shading normal's side before the two-sided flip below, so a clockwise face with
            // outward normals (or a counter-clockwise one with inward normals) is lit, not turned
            // away from the light with its shading normal.
            if (dot3(n, ns) < 0.0f) n = -n;
        }
#endif
#if LUZ_HAS_TEXTURES
        if (sh->uv[0] >= 0) {
            const real2 t0 = R2(s->uvs[sh->uv[0]]), t1 = R2(s->uvs[sh->uv[1]]), t2 = R2(s->uvs[sh->uv[2]]);
            sf.uv = t0 * b0 + t1 * h->u + t2 * h->v;
        } else {
            sf.uv = make_real2(h->u, h->v);
        }
#endif
        break;
    }
#endif
#if LUZ_HAS_CONES
    case LUZ_KIND_CONE: {
        const real4 base = R4(s->cones[sf.index].base), apex = R4(s->cones[sf.index].apex);
        sf.p = cone_surface(base, apex, r->o + r->d * h->t, &n);
        sf.err = cone_point_error(base.xyz, apex.xyz, base.w, apex.w);
        ns = n;
        sf.material = s->cone_material[sf.index];
        sf.uv = make_real2(0.0f, h->v);
        break;
    }
#endif
#if LUZ_HAS_PLANES
    case LUZ_KIND_PLANE: {
        __global const LuzPlane* pl = &s->planes[sf.index];
        n = R3(pl->normal.xyz);
        const real3 p = r->o + r->d * h->t;
        sf.p = p - n * (dot3(n, p) - pl->normal.w);  // onto the plane
        sf.err = plane_point_error(sf.p);  // the projection leaves the error of <n, p> − w
        ns = n;
        sf.material = pl->material;
#if LUZ_HAS_TEXTURES
        sf.uv = make_real2(dot3(sf.p, R3(pl->u_axis.xyz)) + pl->u_axis.w, dot3(sf.p, R3(pl->v_axis.xyz)) + pl->v_axis.w);
#endif
        break;
    }
#endif
    default:
        sf.p = r->o + r->d * h->t;
        sf.err = (fabs(r->o) + fabs(sf.p)) * LUZ_GAMMA(8);
        ns = n;
        sf.material = 0;
        break;
    }
    // Every surface is two-sided: the geometric side the ray came from turns both normals
    // towards it (scene.h), so an interpolated normal never flips on its own at a silhouette
    // (on smooth triangles n is already on the shading normal's side, above).
    sf.entering = dot3(n, r->d) < 0.0f;
    sf.ng = sf.entering ? n : -n;
    sf.ns = sf.entering ? ns : -ns;
    return sf;
}
