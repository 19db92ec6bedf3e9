// The simulated head camera (shaders/sim/render.comp, shaders/sim/depth_noise.comp): the scene
// as a flat list of analytic primitives, the lights, and the push constants of both passes.
// Built on the host by host/sim/sim_primitives.cpp.
#ifndef SLAMM_SIM_RENDER_H
#define SLAMM_SIM_RENDER_H

#include "slamm_shared.h"

SLAMM_GPU_BEGIN

// Primitive kinds. Every solid is centred on its local origin; cylinders and capsules run along
// local z. A plane is the half-space z <= 0 of its frame (the floor). A decal is never hit: it
// recolours the top face of a primitive flagged SLAMM_SIM_DECAL_TARGET (the table top).
#define SLAMM_SIM_BOX 0u
#define SLAMM_SIM_CYLINDER 1u
#define SLAMM_SIM_SPHERE 2u
#define SLAMM_SIM_CAPSULE 3u
#define SLAMM_SIM_PLANE 4u
#define SLAMM_SIM_DECAL 5u

// Surface patterns (robot/sim/scene.h ProceduralTexture), evaluated in the primitive's frame.
#define SLAMM_SIM_PLAIN 0u
#define SLAMM_SIM_CHECKER 1u
#define SLAMM_SIM_STRIPES 2u
#define SLAMM_SIM_NOISE 3u

// SimPrimitive.flags
#define SLAMM_SIM_DECAL_TARGET 1u

// Instance mask ids: 0 is the static world (floor, table) and misses; scene objects are 1..N in
// the scene's order (every part of a compound carries its object's id); decals (the paper sheet)
// are SLAMM_SIM_DECAL_ID_BASE + their index in the scene's decal list, where they show on the
// table top (a decal is flat: appearance alone cannot tell it from an object); robot links are
// SLAMM_SIM_ROBOT_ID_BASE + their index in the robot description's link list. Everything fits
// 16 bits, so masks can be stored as 16-bit PNGs.
#define SLAMM_SIM_DECAL_ID_BASE 500u
#define SLAMM_SIM_ROBOT_ID_BASE 1000u

struct SimPrimitive {
  vec4 local_from_world[3];  // rows of the 3x4 rigid transform world -> primitive frame
  // box: half edge lengths; cylinder: radius, half height; sphere: radius; capsule: radius,
  // half length of its axis segment; decal: half sizes x, y.
  vec4 size;
  vec4 colour0;  // linear RGB (the plain colour, or the pattern's first); w: pattern scale (m)
  vec4 colour1;  // linear RGB of the pattern's second colour; w: pattern angle (radians)
  vec4 bounds;   // bounding sphere in the world frame: centre xyz, radius w (< 0: unbounded)
  uint kind;     // SLAMM_SIM_BOX ...
  uint id;       // instance mask id
  uint texture;  // SLAMM_SIM_PLAIN ...
  uint flags;    // SLAMM_SIM_DECAL_TARGET
};
SLAMM_CHECK_OFFSET(SimPrimitive, local_from_world, 0);
SLAMM_CHECK_OFFSET(SimPrimitive, size, 48);
SLAMM_CHECK_OFFSET(SimPrimitive, colour0, 64);
SLAMM_CHECK_OFFSET(SimPrimitive, colour1, 80);
SLAMM_CHECK_OFFSET(SimPrimitive, bounds, 96);
SLAMM_CHECK_OFFSET(SimPrimitive, kind, 112);
SLAMM_CHECK_OFFSET(SimPrimitive, id, 116);
SLAMM_CHECK_OFFSET(SimPrimitive, texture, 120);
SLAMM_CHECK_OFFSET(SimPrimitive, flags, 124);
SLAMM_CHECK_SIZE(SimPrimitive, 128);

// The render pass culls primitives per 8 x 8 tile by their bounding spheres into a bit set in
// shared memory; scenes with more primitives than this skip the culling (and stay correct).
#define SLAMM_SIM_CULL_CAPACITY 2048u

// A directional or point light in homogeneous form: the direction towards the light at a surface
// point p is normalize(position.xyz - position.w * p), so w = 0 is a directional light (xyz
// points towards it) and w = 1 a point light at xyz. Ambient light is summed into the push.
struct SimLight {
  vec4 colour;    // linear intensity per channel; w unused
  vec4 position;  // world frame
};
SLAMM_CHECK_OFFSET(SimLight, colour, 0);
SLAMM_CHECK_OFFSET(SimLight, position, 16);
SLAMM_CHECK_SIZE(SimLight, 32);

struct SimRenderPush {
  vec4 world_from_camera[3];  // rows of T_world_camera (OpenCV axes)
  vec4 intrinsics;            // fx, fy, cx, cy
  vec4 ambient;               // summed ambient light, linear RGB
  uvec2 image_size;           // width, height
  uint primitive_count;       // primitives that are intersected, first in the buffer
  uint decal_count;           // decals, after them
  uint light_count;
  uint texture_seed;  // 32-bit hash of the scene seed (noise textures)
  uint reserved0;
  uint reserved1;
};
SLAMM_CHECK_OFFSET(SimRenderPush, world_from_camera, 0);
SLAMM_CHECK_OFFSET(SimRenderPush, intrinsics, 48);
SLAMM_CHECK_OFFSET(SimRenderPush, ambient, 64);
SLAMM_CHECK_OFFSET(SimRenderPush, image_size, 80);
SLAMM_CHECK_OFFSET(SimRenderPush, primitive_count, 88);
SLAMM_CHECK_OFFSET(SimRenderPush, decal_count, 92);
SLAMM_CHECK_OFFSET(SimRenderPush, light_count, 96);
SLAMM_CHECK_OFFSET(SimRenderPush, texture_seed, 100);
SLAMM_CHECK_OFFSET(SimRenderPush, reserved0, 104);
SLAMM_CHECK_OFFSET(SimRenderPush, reserved1, 108);
SLAMM_CHECK_SIZE(SimRenderPush, 112);

// SimNoisePush.effects: which parts of the depth noise model run (robot/sim/scene.h DepthNoise).
#define SLAMM_SIM_NOISE_QUANTIZATION 1u
#define SLAMM_SIM_NOISE_AXIAL 2u
#define SLAMM_SIM_NOISE_GRAZING 4u
#define SLAMM_SIM_NOISE_EDGES 8u

struct SimNoisePush {
  uvec2 image_size;  // width, height
  uvec2 seed;        // the scene seed, low and high 32 bits
  uint frame_index;  // with the seed and the pixel, picks every random number
  uint effects;      // SLAMM_SIM_NOISE_* bits
  float step_at_1m;  // quantisation: depth step at 1 m (disparity step), step(z) = k z^2
  float sigma_min;   // axial: sigma(z) = sigma_min + sigma_z2 (z - z_min)^2
  float sigma_z2;
  float z_min;
  float grazing_start_deg;  // drop probability 0 here ...
  float grazing_end_deg;    // ... ramping to 1 here (angle between normal and view ray)
  float edge_jump;          // metres: a neighbour this much nearer or farther is an edge
  int edge_width;           // pixels (Chebyshev radius)
  float edge_probability;
  float min_depth;  // metres: the sensor's range; outside it depth reads 0
  float max_depth;
  uint reserved0;
  uint reserved1;
  uint reserved2;
};
SLAMM_CHECK_OFFSET(SimNoisePush, image_size, 0);
SLAMM_CHECK_OFFSET(SimNoisePush, seed, 8);
SLAMM_CHECK_OFFSET(SimNoisePush, frame_index, 16);
SLAMM_CHECK_OFFSET(SimNoisePush, effects, 20);
SLAMM_CHECK_OFFSET(SimNoisePush, step_at_1m, 24);
SLAMM_CHECK_OFFSET(SimNoisePush, sigma_min, 28);
SLAMM_CHECK_OFFSET(SimNoisePush, sigma_z2, 32);
SLAMM_CHECK_OFFSET(SimNoisePush, z_min, 36);
SLAMM_CHECK_OFFSET(SimNoisePush, grazing_start_deg, 40);
SLAMM_CHECK_OFFSET(SimNoisePush, grazing_end_deg, 44);
SLAMM_CHECK_OFFSET(SimNoisePush, edge_jump, 48);
SLAMM_CHECK_OFFSET(SimNoisePush, edge_width, 52);
SLAMM_CHECK_OFFSET(SimNoisePush, edge_probability, 56);
SLAMM_CHECK_OFFSET(SimNoisePush, min_depth, 60);
SLAMM_CHECK_OFFSET(SimNoisePush, max_depth, 64);
SLAMM_CHECK_OFFSET(SimNoisePush, reserved0, 68);
SLAMM_CHECK_OFFSET(SimNoisePush, reserved1, 72);
SLAMM_CHECK_OFFSET(SimNoisePush, reserved2, 76);
SLAMM_CHECK_SIZE(SimNoisePush, 80);

SLAMM_GPU_END

#endif  // SLAMM_SIM_RENDER_H
