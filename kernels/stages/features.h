// The build options that specialise the kernels to a scene (host/render/build_options.cpp sets
// them from the feature analysis; `luz render --verbose` prints them). A feature that is not
// defined is compiled out. The sizes are always given by the host: they bound private arrays.
#pragma once

// Shapes
#ifndef LUZ_HAS_SPHERES
#define LUZ_HAS_SPHERES 0
#endif
#ifndef LUZ_HAS_TRIANGLES
#define LUZ_HAS_TRIANGLES 0
#endif
#ifndef LUZ_HAS_CONES
#define LUZ_HAS_CONES 0
#endif
#ifndef LUZ_HAS_PLANES
#define LUZ_HAS_PLANES 0
#endif
// Meshes stored once and drawn by instances (a two-level BVH: stages/instances.h)
#ifndef LUZ_HAS_INSTANCES
#define LUZ_HAS_INSTANCES 0
#endif
// Lights (LUZ_LIGHT_COUNT, when defined, makes the light loop's bound a constant). Point lights
// are the path every light takes unless a flag below sends it elsewhere: they have no flag.
#ifndef LUZ_HAS_DIRECTIONAL_LIGHTS
#define LUZ_HAS_DIRECTIONAL_LIGHTS 0
#endif
#ifndef LUZ_HAS_RECTANGLE_LIGHTS
#define LUZ_HAS_RECTANGLE_LIGHTS 0
#endif
// Rectangle or sphere lights: light_sample_point's sphere case is the area lights' default, so
// sphere lights have no flag of their own.
#ifndef LUZ_HAS_AREA_LIGHTS
#define LUZ_HAS_AREA_LIGHTS 0
#endif
#ifndef LUZ_HAS_ATTENUATION
#define LUZ_HAS_ATTENUATION 0
#endif
// Specular models
#ifndef LUZ_HAS_PHONG
#define LUZ_HAS_PHONG 0
#endif
#ifndef LUZ_HAS_BLINN
#define LUZ_HAS_BLINN 0
#endif
// Secondary rays and transparency
#ifndef LUZ_HAS_REFLECTION
#define LUZ_HAS_REFLECTION 0
#endif
#ifndef LUZ_HAS_REFRACTION
#define LUZ_HAS_REFRACTION 0
#endif
#ifndef LUZ_HAS_STRAIGHT_TRANSMISSION
#define LUZ_HAS_STRAIGHT_TRANSMISSION 0
#endif
#ifndef LUZ_HAS_MASK
#define LUZ_HAS_MASK 0
#endif
#ifndef LUZ_HAS_TRANSPARENT_SHADOWS
#define LUZ_HAS_TRANSPARENT_SHADOWS 0
#endif
#ifndef LUZ_HAS_CUTOFF
#define LUZ_HAS_CUTOFF 0
#endif
// Surfaces
#ifndef LUZ_HAS_GOURAUD
#define LUZ_HAS_GOURAUD 0
#endif
#ifndef LUZ_HAS_SMOOTH_NORMALS
#define LUZ_HAS_SMOOTH_NORMALS 0
#endif
// Image or checker textures (texture_lookup tells the two apart at run time).
#ifndef LUZ_HAS_TEXTURES
#define LUZ_HAS_TEXTURES 0
#endif
#define LUZ_HAS_SECONDARY_RAYS (LUZ_HAS_REFLECTION || LUZ_HAS_REFRACTION || LUZ_HAS_STRAIGHT_TRANSMISSION)

// Benchmarking: eye rays only (KernelConfig::primary_only)
#ifndef LUZ_PRIMARY_ONLY
#define LUZ_PRIMARY_ONLY 0
#endif
#ifndef LUZ_PACKETS
#define LUZ_PACKETS 0
#endif

// Sizes (required)
#ifndef LUZ_RAY_STACK
#error "LUZ_RAY_STACK (entries of the explicit ray stack) must be set by the host"
#endif
#ifndef LUZ_BVH_STACK
#error "LUZ_BVH_STACK (entries of the BVH traversal stack) must be set by the host"
#endif
