// The packet stages (kernels/stages/packet.h, packet_trace.h) compiled as C++ on the host, over
// shared/host_lanes.h's float16 and int16, and held lane by lane to the single-ray stages they
// claim to reproduce bit for bit (docs/packets.md): each lane's closest hit (the same primitive,
// t and barycentrics to the bit) and any-hit answer over a BVH that host/bvh builds, for
// coherent packets (one origin, nearby directions: the planes picked once for the packet),
// incoherent ones, partial packets, axis-parallel lanes, short segments and non-finite lanes;
// the packet's camera rays; and a whole ray tree per lane (colour to the bit and ray counts).
#include "child_box.h"
#include "render/device_scene.h"
#include "scene/load.h"

#include <cmath>
#include <cstring>
#include <limits>

namespace stages_packet {
#define LUZ_HAS_SPHERES 1
#define LUZ_HAS_TRIANGLES 1
#define LUZ_HAS_CONES 1
#define LUZ_HAS_PLANES 1
#define LUZ_HAS_REFLECTION 1
#define LUZ_HAS_REFRACTION 1
#define LUZ_HAS_ATTENUATION 1
#define LUZ_HAS_PHONG 1
#define LUZ_RAY_STACK 8
#define LUZ_BVH_STACK 64
#include "stages/generate.h"
#include "stages/packet_trace.h"

// after the stages, whose types it uses (a blank line keeps clang-format from sorting it first)
#include "engine/stage_basics.h"
}  // namespace stages_packet

#include <gtest/gtest.h>

#include <random>
#include <sstream>
#include <string>

namespace {

using namespace stages_packet;

static_assert(LUZ_PACKET_TRAVERSAL, "the packet walk, not the single-ray fallback, is under test");

bool same_bits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Spheres, triangles and a few open cylinders (a cone leaf goes lane by lane) in a box, and a
// ground plane (closest_hits and occluded_lanes test the planes before the walk); mirrors and
// glass among the materials for the ray trees.
luz::DeviceScene packet_scene(unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> pos(-5, 5), size(0.2, 1.2);
    const auto point = [&](double dx, double dy, double dz) {
        std::ostringstream p;
        p << '[' << pos(rng) + dx << ", " << pos(rng) + dy << ", " << pos(rng) + dz << ']';
        return p.str();
    };
    std::ostringstream j;
    j << R"({"camera": {"eye": [0, 1, 14], "look_at": [0, 0, 0], "fov": 45, "width": 16, "height": 16},
  "background": [0.1, 0.2, 0.3], "max_depth": 5,
  "materials": {"matte": {"kd": 0.7, "ks": 0.3, "ns": 20},
                "mirror": {"kd": 0.3, "ks": 0.6, "ns": 40, "kr": 0.5},
                "glass": {"kd": 0.1, "ks": 0.3, "ns": 60, "transparency": "refractive", "kt": 0.6, "ior": 1.5}},
  "lights": [{"type": "point", "position": [0, 10, 10], "intensity": 0.8},
             {"type": "point", "position": [-6, 8, 2], "intensity": 0.5}],
  "objects": [{"type": "plane", "point": [0, -5.5, 0], "normal": [0, 1, 0], "material": "matte"})";
    const char* materials[] = {"matte", "mirror", "glass"};
    for (int i = 0; i < 60; ++i) {
        j << ",\n    {\"material\": \"" << materials[i % 3] << "\", ";
        if (i % 2 == 0) {
            j << "\"type\": \"sphere\", \"centre\": " << point(0, 0, 0) << ", \"radius\": " << size(rng) << '}';
        } else if (i % 15 == 1) {
            const std::string base = point(0, 0, 0);
            j << "\"type\": \"cylinder\", \"base\": " << base << ", \"apex\": " << point(0, 0, 0)
              << ", \"radius\": " << 0.3 * size(rng) << '}';
        } else {
            const double cx = pos(rng), cy = pos(rng), cz = pos(rng);
            j << "\"type\": \"triangle\", \"vertices\": [";
            for (int k = 0; k < 3; ++k)
                j << (k ? ", " : "") << '[' << cx + size(rng) << ", " << cy + size(rng) << ", " << cz + size(rng)
                  << ']';
            j << "]}";
        }
    }
    j << "]}";
    return luz::make_device_scene(luz::parse_json_scene(j.str(), "packet.json", "."));
}

// Packet `i` of a mix: coherent (one origin, directions within a few degrees), incoherent,
// axis-parallel lanes, short segments, the odd NaN lane; `lanes` the active ones.
void make_packet(int i, std::mt19937& rng, Ray* rays, int* lanes) {
    std::uniform_real_distribution<float> u(-1, 1);
    const bool coherent = i % 2 == 0;
    const float3 origin = make_float3(9 * u(rng), 9 * u(rng), 9 * u(rng));
    const float3 aim = make_float3(4 * u(rng), 4 * u(rng), 4 * u(rng));
    for (int l = 0; l < LUZ_LANES; ++l) {
        const float3 o = coherent ? origin : make_float3(9 * u(rng), 9 * u(rng), 9 * u(rng));
        const float spread = coherent ? 0.6f : 4.0f;
        const float3 target = aim + make_float3(spread * u(rng), spread * u(rng), spread * u(rng));
        float3 d = safe_normalize3(target - o);
        if (i % 7 == 3 && l % 5 == 0) d.y = 0.0f;  // parallel to a slab (parallel_slab)
        rays[l] = ray(o, d, i % 4 == 1 ? 4.0f + 8.0f * (u(rng) + 1.0f) : INFINITY);
    }
    if (i % 11 == 5) rays[i % LUZ_LANES].d.x = NAN;                   // a non-finite lane is skipped
    *lanes = i % 3 == 2 ? static_cast<int>(rng() & 0xffff) : 0xffff;  // partial packets too
}

TEST(StagePacket, ClosestAndAnyHitOfEveryLaneAreTheSingleRayOnes) {
    const luz::DeviceScene d = packet_scene(3);
    ASSERT_GT(d.nodes.size(), 4u);
    ASSERT_FALSE(d.planes.empty());
    const SceneData s = scene_data(d);
    std::mt19937 rng(29);
    int hits = 0, misses = 0, blocked_lanes = 0, coherent_packets = 0, kinds_hit = 0;
    for (int i = 0; i < 1500; ++i) {
        Ray rays[LUZ_LANES];
        int lanes = 0;
        make_packet(i, rng, rays, &lanes);
        coherent_packets += packet_setup(rays, lanes ? lanes : 1).sign >> 3 & 1;
        Hit packet[LUZ_LANES];
        closest_hits(&s, rays, lanes, packet);
        const int blocked = occluded_lanes(&s, rays, lanes);
        for (int l = 0; l < LUZ_LANES; ++l) {
            if (!(lanes & (1 << l))) continue;
            Hit single;
            const bool found = intersect_closest(&s, &rays[l], false, &single);
            Hit any;
            EXPECT_EQ((blocked >> l) & 1, intersect_any(&s, &rays[l], false, &any) ? 1 : 0)
                << "packet " << i << " lane " << l;
            ASSERT_EQ(packet[l].prim, single.prim) << "packet " << i << " lane " << l;
            blocked_lanes += (blocked >> l) & 1;
            if (!found) {
                ++misses;
                continue;
            }
            ++hits;
            kinds_hit |= 1 << (single.prim & 3);
            EXPECT_TRUE(same_bits(packet[l].t, single.t)) << "packet " << i << " lane " << l;
            EXPECT_TRUE(same_bits(packet[l].u, single.u)) << "packet " << i << " lane " << l;
            EXPECT_TRUE(same_bits(packet[l].v, single.v)) << "packet " << i << " lane " << l;
        }
    }
    EXPECT_GT(hits, 4000);
    EXPECT_GT(misses, 2000);
    EXPECT_GT(blocked_lanes, 3000);
    EXPECT_GT(coherent_packets, 300);  // the packet-wide plane choice of packet_box exercised
    // Spheres, triangles, cones (lane by lane in a leaf) and the plane, each met.
    EXPECT_EQ(kinds_hit,
              (1 << LUZ_KIND_SPHERE) | (1 << LUZ_KIND_TRIANGLE) | (1 << LUZ_KIND_CONE) | (1 << LUZ_KIND_PLANE));
}

// A packet of shadow rays: origins spread over a small patch, every lane towards one point (a
// light), so they share their direction signs and have a frustum unless a lane is parallel.
void shadow_packet(std::mt19937& rng, Ray* rays) {
    std::uniform_real_distribution<float> u(-1, 1);
    const float3 patch = make_float3(6 * u(rng), 6 * u(rng), 6 * u(rng));
    const float3 light = make_float3(10 * u(rng), 10 * u(rng), 10 * u(rng));
    const float size = 0.05f + 0.5f * (u(rng) + 1.0f);
    for (int l = 0; l < LUZ_LANES; ++l) {
        const float3 o = patch + make_float3(size * u(rng), size * u(rng), size * u(rng));
        const float3 to = light - o;
        const float dist = std::sqrt(dot3(to, to));
        rays[l] = ray(o, to / dist, dist);
    }
}

// packet_frustum only skips children that no lane's own packet_box would hit: over every node
// of the BVH, for coherent eye-like packets, shadow packets, partial ones and lanes aimed at a
// child box's corner exactly (the rounding that bounds decide), each child a lane hits is kept;
// and the frustum does skip children (it would pass trivially by keeping all of them).
TEST(StagePacket, TheFrustumKeepsEveryChildALaneHits) {
    const luz::DeviceScene d = packet_scene(5);
    std::mt19937 rng(41);
    long kept = 0, skipped = 0, frustum_packets = 0;
    for (int i = 0; i < 1500; ++i) {
        Ray rays[LUZ_LANES];
        int lanes = 0xffff;
        if (i % 2 == 0)
            make_packet(i, rng, rays, &lanes);  // coherent for an even i
        else
            shadow_packet(rng, rays);
        if (i % 5 == 1 || i % 3 == 0) {  // lane 0 aimed at a corner of some child box
            const LuzBvhNode& n = d.nodes[rng() % d.nodes.size()];
            const ChildBox b = child_box(n, static_cast<int>(rng() % 4));
            if (b.lo[0] <= b.hi[0]) {  // not an empty slot
                const float3 corner = make_float3(rng() & 1 ? b.lo[0] : b.hi[0], rng() & 1 ? b.lo[1] : b.hi[1],
                                                  rng() & 1 ? b.lo[2] : b.hi[2]);
                rays[0].d = safe_normalize3(corner - rays[0].o);
            }
            // every lane that ray: the bounds are then its own values, and only the robust far
            // bound keeps the boxes its rounding just touches
            if (i % 3 == 0)
                for (int l = 1; l < LUZ_LANES; ++l) rays[l] = rays[0];
        }
        if (i % 7 == 3) lanes = static_cast<int>(rng() & 0xffff) | 1;
        for (int l = 0; l < LUZ_LANES; ++l)  // the walks see finite rays only (lanes_past_planes)
            if (!ray_is_finite(&rays[l])) lanes &= ~(1 << l);
        if (lanes == 0) continue;
        float tmax_lanes[LUZ_LANES];
        for (int l = 0; l < LUZ_LANES; ++l) tmax_lanes[l] = rays[l].tmax;
        const PacketRays p = packet_setup(rays, lanes);
        frustum_packets += p.frustum ? 1 : 0;
        const lanef tmax = vload16(0, tmax_lanes);
        const lanei active = packet_mask(lanes);
        const real tmax_hi = packet_max(select((lanef)(-INFINITY), tmax, active));
        for (std::size_t k = 0; k < d.nodes.size(); ++k) {
            const int maybe = packet_frustum(&d.nodes[k], &p, tmax_hi);
            for (int c = 0; c < 4; ++c) {
                lanei hit;
                packet_box(&d.nodes[k], c, &p, tmax, &hit);
                const bool lane_hits = packet_bits(hit & active) != 0;
                const bool in = (maybe >> c) & 1;
                if (lane_hits) {
                    EXPECT_TRUE(in) << "packet " << i << " node " << k << " child " << c;
                }
                if (p.frustum) (in ? kept : skipped) += 1;
            }
        }
    }
    EXPECT_GT(frustum_packets, 400);
    EXPECT_GT(skipped, kept);  // most children of most nodes are outside a coherent packet
}

TEST(StagePacket, CameraRaysAreCameraRayBitForBit) {
    const luz::DeviceScene d = packet_scene(3);
    const float offsets[] = {0.5f, 0.125f, 0.875f};
    for (int by = 0; by < 16; by += 4) {
        for (int bx = 0; bx < 16; bx += 4) {
            for (float ox : offsets) {
                const float oy = offsets[(bx / 4 + by / 4) % 3];
                Ray eyes[LUZ_LANES];
                camera_packet(&d.globals, bx, by, ox, oy, eyes);
                for (int l = 0; l < LUZ_LANES; ++l) {
                    const int x = bx + (l & 3), y = by + (l >> 2);
                    const Ray r = camera_ray(&d.globals, (real)x + ox, (real)y + oy, x, y);
                    EXPECT_EQ(std::memcmp(&eyes[l].o, &r.o, 12), 0);
                    EXPECT_EQ(std::memcmp(&eyes[l].d, &r.d, 12), 0) << bx << ',' << by << " lane " << l;
                    EXPECT_EQ(eyes[l].px, x);
                    EXPECT_EQ(eyes[l].py, y);
                }
            }
        }
    }
}

TEST(StagePacket, RayTreesAreTraceEyeRaysBitForBit) {
    luz::DeviceScene d = packet_scene(8);
    d.globals.max_depth = 5;
    const SceneData s = scene_data(d);
    RayCounters total = {0, 0, 0, 0, 0};
    for (int by = 0; by < 16; by += 4) {
        for (int bx = 0; bx < 16; bx += 4) {
            Ray eyes[LUZ_LANES];
            camera_packet(&s.g, bx, by, 0.5f, 0.5f, eyes);
            real3 colour[LUZ_LANES];
            RayCounters counts[LUZ_LANES] = {};
            const int lanes = bx == 4 ? 0x7bde : 0xffff;  // a partial block too
            trace_eye_packet(&s, eyes, lanes, colour, counts);
            for (int l = 0; l < LUZ_LANES; ++l) {
                if (!(lanes & (1 << l))) continue;
                RayCounters c = {0, 0, 0, 0, 0};
                const real3 single = trace_eye_ray(&s, &eyes[l], &c);
                EXPECT_EQ(std::memcmp(&colour[l], &single, 12), 0) << bx << ',' << by << " lane " << l;
                EXPECT_EQ(counts[l].eye, c.eye);
                EXPECT_EQ(counts[l].eye_hit, c.eye_hit);
                EXPECT_EQ(counts[l].shadow, c.shadow);
                EXPECT_EQ(counts[l].reflected, c.reflected);
                EXPECT_EQ(counts[l].refracted, c.refracted);
                total.eye_hit += c.eye_hit;
                total.reflected += c.reflected;
                total.refracted += c.refracted;
            }
        }
    }
    // Trees worth the name: hits, mirrors and glass.
    EXPECT_GT(total.eye_hit, 50u);
    EXPECT_GT(total.reflected, 20u);
    EXPECT_GT(total.refracted, 10u);
}

}  // namespace
