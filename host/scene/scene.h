// The scene description shared by the OpenCL host and the reference renderer.
//
// Plain data in double precision, produced by the loaders (JSON, NFF, OBJ) and validated once.
// Both engines consume it; neither writes it. Every convention that both engines must follow
// (camera, UV mapping, texture filtering, area-light sampling, how a material combines its
// rays) is stated here, next to the data it applies to, so that they implement one meaning
// twice, independently.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace luz {

using dvec2 = glm::dvec2;
using dvec3 = glm::dvec3;
using Color = glm::dvec3;  // linear RGB

// ---------------------------------------------------------------------------------------------
// Camera
//
// Convention (both engines):
//   d = normalize(look_at - eye); right = normalize(cross(d, up)); u = cross(right, d)
//   (right-handed, as NFF; `up` is only a hint and need not be perpendicular to d).
//   The image edges span the vertical field of view: at unit distance the frustum is
//   2·tan(fov_y/2) high and aspect·2·tan(fov_y/2) wide, aspect = width/height.
//   A point (sx, sy) of the image plane in pixel units (0..width, 0..height, y down, the centre
//   of pixel (x, y) at (x + 0.5, y + 0.5)) maps to the direction
//     normalize(d + ((2·sx/width − 1)·aspect·tan) · right + ((1 − 2·sy/height)·tan) · u).
//   Centre:      one ray per pixel through (x + 0.5, y + 0.5).
//   SpdCorners:  one ray per pixel corner (i, j), 0 <= i <= width, 0 <= j <= height, traced
//                once each; a pixel is the mean of its four corners (the SPD procedure).
//   Stratified:  N×N rays per pixel through (x + (i + 0.5)/N, y + (j + 0.5)/N), averaged.
// ---------------------------------------------------------------------------------------------
enum class PixelSampling : std::uint8_t { Centre, SpdCorners, Stratified };

struct Camera {
    dvec3 eye{0.0, 0.0, 5.0};
    dvec3 look_at{0.0, 0.0, 0.0};
    dvec3 up{0.0, 1.0, 0.0};
    double fov_y_deg = 45.0;  // full vertical field of view, in (0, 180)
    int width = 512;
    int height = 512;
    PixelSampling sampling = PixelSampling::Centre;
    int samples_per_axis = 1;  // N for Stratified (N×N rays per pixel); 1 otherwise
};

// ---------------------------------------------------------------------------------------------
// Lights
//
// Every light contributes, per sample point S with distance d and direction L to it,
//   f(d) · Il · [Kd·<N,L> + Ks·spec]   with f(d) = min(1, 1/(a0 + a1·d + a2·d²)),
// only where <N,L> > 0 (no shadow ray is cast otherwise) and the shadow ray towards S is not
// blocked. Directional lights have no position and no attenuation (f = 1).
//
// Area (distributed) lights are sampled at `samples` points of their emitter, each a point light
// of intensity Il/samples. The points are the Hammersley set, the same for every shading point:
//   (s_i, t_i) = ((i + 0.5)/N, radical_inverse_base2(i)),  i = 0..N-1
//   Rectangle: S = position + s·edge_u + t·edge_v
//   Sphere:    z = 1 − 2·s, r = sqrt(max(0, 1 − z²)), φ = 2π·t,
//              S = position + radius·(r·cos φ, r·sin φ, z)
// Emitters are not geometry: eye rays do not see them and they cast no shadow themselves.
// ---------------------------------------------------------------------------------------------
enum class LightKind : std::uint8_t { Point, Directional, Rectangle, Sphere };

struct Attenuation {
    double a0 = 1.0;
    double a1 = 0.0;
    double a2 = 0.0;
    bool is_none() const { return a0 == 1.0 && a1 == 0.0 && a2 == 0.0; }
};

struct Light {
    LightKind kind = LightKind::Point;
    Color intensity{1.0};             // Il per channel; for area lights, the whole emitter's
    dvec3 position{0.0};              // Point: position; Rectangle: a corner; Sphere: centre
    dvec3 direction{0.0, -1.0, 0.0};  // Directional: the direction the light travels (unit)
    dvec3 edge_u{0.0};                // Rectangle: the two edges from the corner
    dvec3 edge_v{0.0};
    double radius = 0.0;      // Sphere emitter radius
    Attenuation attenuation;  // ignored for Directional
    int samples = 1;          // area lights: N >= 1; 1 for point and directional lights
};

// ---------------------------------------------------------------------------------------------
// Textures: multiply Ka and Kd by the texel colour at the hit's (u, v).
//   Image:   linear RGB texels, row 0 at the top (v = 1), repeat wrapping in u and v, bilinear
//            filtering between texel centres: x = u·width − 0.5, y = (1 − v)·height − 0.5,
//            x0 = floor(x), fx = x − x0 (likewise y), neighbours taken modulo the size.
//   Checker: colour_a where (floor(u·scale) + floor(v·scale)) is even, colour_b where odd.
// UV per shape: meshes interpolate their vertex UVs (the barycentrics (b1, b2) when they have
// none); spheres u = 0.5 + atan2(n.x, n.z)/(2π), v = 0.5 + asin(n.y)/π with n the unit normal;
// planes u = <P − point, u_axis>, v = <P − point, v_axis>; cones u = 0, v = the fraction of the
// way from base to apex.
// ---------------------------------------------------------------------------------------------
enum class TextureKind : std::uint8_t { Image, Checker };

struct Texture {
    TextureKind kind = TextureKind::Checker;
    std::string path;  // Image: where it was read from (for messages)
    int width = 0;     // Image: size in texels
    int height = 0;
    std::vector<float> texels;  // Image: width·height·3 linear RGB floats, row 0 at the top
    Color colour_a{1.0};        // Checker
    Color colour_b{0.0};
    double scale = 1.0;  // Checker: squares per UV unit
};

// ---------------------------------------------------------------------------------------------
// Materials
//
// Local shading at a hit (the seed's model, per RGB channel):
//   local = Ka·Ia + Σ_lights f(d)·Il·[Kd·<N,L> + Ks·spec],
//   spec  = <R,V>^ns with R = 2N<N,L> − L (Phong) or <N,H>^ns with H = (L+V)/|L+V| (Blinn).
// N is the shading normal turned towards the incoming ray (every surface is two-sided): the
// geometric normal Ng decides the side (where vertex normals shade a triangle, Ng is first turned
// to their side: pbrt's rule, normals over winding) — where <Ng, D> > 0 both Ng and N are negated,
// so N never flips alone at a silhouette — and the same side decides entering or leaving.
// Textures are looked up where the lighting is evaluated: at the hit, or for Gouraud at each of
// the three vertices (with the vertex's uv).
//
// How a hit combines its local colour with its secondary rays (combine = Seed, the native rule):
//   None:         I = local + kr·I_mirror
//   Interpolated: I = (1 − kt)·(local + kr·I_mirror) + kt·I_behind        (straight ray)
//   Filtered:     I = (local + kr·I_mirror) + kt·Ot·I_behind              (straight ray)
//   Refractive:   I = (1 − kt)·(local + kr·I_mirror) + kt·I_refracted      (Snell)
//   Mask:         I = local + kr·I_mirror where the surface is drawn; where the screen-door
//                 pattern drops it the surface is absent from the pixel's rays altogether.
// combine = Spd (NFF materials, the SPD's additive weights; only Refractive transmits):
//   I = local + kr·I_mirror + kt·I_refracted
// On total internal reflection the transmitted share joins the mirror ray: its weight becomes
// (weight of the mirror ray) + (weight the refracted ray would have had), one ray.
//
// Refraction: eta = ior_outside/ior when entering (the ray meets the geometric normal's front),
// ior/ior_outside when leaving; nested media are modelled by their interfaces (a glass ball in
// water has ior 1.5, ior_outside 1.33), as Mitsuba's dielectric does with int_ior/ext_ior.
//
// Mask (screen-door) pattern: pixel (x, y) drops the surface when
//   (bayer4[y mod 4][x mod 4] + 0.5)/16 < kt,   bayer4 = {{0,8,2,10},{12,4,14,6},{3,11,1,9},{15,7,13,5}}
// where (x, y) is the address of the eye sample (the pixel; for SPD corner rays the corner).
//
// Shadows: an opaque occluder blocks a light; a transparent one lets through kt
// (kt·Ot when Filtered) per surface crossed; a Mask surface is absent where it is dropped.
// Scene::opaque_shadows makes every occluder opaque (a dropped Mask surface stays absent: it
// is no occluder).
// ---------------------------------------------------------------------------------------------
enum class SpecularModel : std::uint8_t { Phong, Blinn };
enum class Transparency : std::uint8_t { None, Interpolated, Filtered, Refractive, Mask };
enum class CombineRule : std::uint8_t { Seed, Spd };
enum class MeshShading : std::uint8_t { Flat, Gouraud, Phong };

struct Material {
    std::string name;
    Color ka{0.1};
    Color kd{0.7};
    Color ks{0.0};
    double ns = 32.0;  // >= 0
    SpecularModel specular = SpecularModel::Phong;
    Color kr{0.0};  // mirror reflectance
    Transparency transparency = Transparency::None;
    double kt = 0.0;           // in [0, 1]
    Color ot{1.0};             // Filtered: transparency colour
    double ior = 1.5;          // Refractive: index inside
    double ior_outside = 1.0;  // Refractive: index outside
    CombineRule combine = CombineRule::Seed;
    MeshShading shading = MeshShading::Phong;  // triangles with vertex normals; others flat
    int texture = -1;                          // index into Scene::textures, or -1
};

// ---------------------------------------------------------------------------------------------
// Geometry (already in world space: loaders apply transforms; Prototype and Instance below are
// the one exception, meshes kept in their own space and drawn by a transform)
// ---------------------------------------------------------------------------------------------
struct Sphere {
    dvec3 centre{0.0};
    double radius = 1.0;  // > 0
    int material = 0;
    std::string where{};  // where a loader read it ("scene.nff:12", "scene.json: /objects/3"), for
                          // validation's messages; empty for spheres made in code
};

struct Plane {  // infinite
    dvec3 point{0.0};
    dvec3 normal{0.0, 1.0, 0.0};   // unit
    dvec3 u_axis{1.0, 0.0, 0.0};   // unit, perpendicular to normal: texture coordinates
    dvec3 v_axis{0.0, 0.0, -1.0};  // unit, = cross(normal, u_axis)
    int material = 0;
};

// An open truncated cone (a cylinder when the radii are equal), no caps, as NFF defines it.
struct Cone {
    dvec3 base{0.0};
    double base_radius = 1.0;  // >= 0
    dvec3 apex{0.0, 1.0, 0.0};
    double apex_radius = 1.0;  // >= 0, not both zero; apex != base
    int material = 0;
};

// A triangle mesh. Triangles index positions; normals and uvs are optional per triangle
// (-1 in every slot where absent). Winding is counter-clockwise seen from the front, so the
// geometric normal is normalize(cross(p1 − p0, p2 − p0)). Degenerate triangles never get here.
struct Mesh {
    std::string name;
    std::vector<dvec3> positions;
    std::vector<dvec3> normals;  // unit
    std::vector<dvec2> uvs;
    std::vector<glm::ivec3> triangles;
    std::vector<glm::ivec3> triangle_normals;  // same length as triangles, or empty
    std::vector<glm::ivec3> triangle_uvs;      // same length as triangles, or empty
    int material = 0;
    std::string where{};  // where a loader read it ("scene.json: /objects/3"), for validation's
                          // messages; empty where it does not say (NFF polygons, code, prototypes)
};

// Instancing: a group of meshes stored once in its own (object) space and drawn at the transform
// of each of its instances, as if each instance were a copy of the meshes with the transform
// baked in (positions by to_world, normals by its inverse transpose, windings swapped where it
// mirrors): both engines must give that image and those ray counts. The JSON loader makes one
// prototype per mesh definition (or OBJ file and load settings) and material override.
struct Prototype {
    std::string name;          // for messages
    std::vector<Mesh> meshes;  // in object space
};

struct Instance {
    int prototype = 0;         // index into Scene::prototypes
    glm::dmat4 to_world{1.0};  // object -> world: affine (last row 0 0 0 1), invertible
    std::string where{};       // where a loader read it ("scene.json: /objects/3"), or empty
};

// ---------------------------------------------------------------------------------------------
// The ray tree and its counters (both engines count the same rays the same way)
//
//   eye        camera rays cast (SpdCorners: (width+1)·(height+1), each corner once)
//   eye_hit    eye rays that hit a surface
//   shadow     shadow rays cast: one per light sample point where <N,L> > 0 and the point is
//              not at the surface (d > 0); with transparent occluders each segment traced
//              between two occluders counts as one ray. Gouraud hits shade their three
//              vertices, so they cast the shadow rays of all three.
//   reflected  mirror rays spawned (including those of total internal reflection)
//   refracted  transmitted rays spawned (refracted, or continued straight by Interpolated and
//              Filtered transparency)
// A child ray of depth k+1 is spawned from a ray of depth k only if k+1 <= max_depth, the
// child's accumulated RGB weight (the product of the weights on its path) has a positive
// channel, and, when cutoff > 0, its largest channel is >= cutoff. Rays that are not spawned
// are not counted and contribute black. A ray that misses everything returns the background.
// Secondary rays and shadow rays start at the hit point offset off the surface so that they
// never hit it again at t ~ 0; shadow rays stop just short of the light.
// ---------------------------------------------------------------------------------------------

// ---------------------------------------------------------------------------------------------
// Scene
// ---------------------------------------------------------------------------------------------
struct Scene {
    std::string source;  // file it came from, for messages ("<default>" for the embedded one)
    Camera camera;
    Color background{0.0};
    Color ambient{0.0};  // Ia

    std::vector<Light> lights;
    std::vector<Material> materials;
    std::vector<Texture> textures;

    std::vector<Sphere> spheres;
    std::vector<Plane> planes;
    std::vector<Cone> cones;
    std::vector<Mesh> meshes;  // in world space
    std::vector<Prototype> prototypes;
    std::vector<Instance> instances;

    // The ray tree: depth limit counts the eye ray as 1; a ray past it contributes black.
    int max_depth = 5;
    // Secondary rays whose accumulated weight (max over channels) falls below this are not
    // traced; 0 turns the cut-off off.
    double cutoff = 0.0;
    bool opaque_shadows = false;

    std::vector<std::string> warnings;  // from the loader, one line each

    std::size_t triangle_count() const {
        std::size_t n = 0;
        for (const auto& m : meshes) n += m.triangles.size();
        return n;
    }
    // The triangles the instances draw, as if flattened (each instance counts its prototype's).
    std::size_t instanced_triangle_count() const {
        std::size_t n = 0;
        for (const auto& i : instances)
            for (const auto& m : prototypes[static_cast<std::size_t>(i.prototype)].meshes) n += m.triangles.size();
        return n;
    }
};

}  // namespace luz
