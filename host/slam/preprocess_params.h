// Parameters of depth preprocessing (DESIGN.md section 5) and their translation into the
// shaders' push constants.
#pragma once

#include "host/core/intrinsics.h"
#include "preprocess_push.h"

namespace slamm {

struct PreprocessParams {
  float depth_scale = 0.001f;       // metres per raw unit: millimetres
  float min_depth = 0.1f;           // metres
  float max_depth = 8.0f;           // metres; Kinect-class sensors are unreliable beyond
  float sigma_space = 4.0f;         // pixels
  float sigma_range = 0.03f;        // metres
  int radius = 6;                   // pixels (13x13: objects' normals, see SceneSlamConfig)
  float depth_jump = 0.1f;          // metres, pyramid: children beyond this from the nearest drop out
  float normal_jump_ratio = 0.05f;  // a 5 % depth step between neighbours breaks a normal
  int levels = 3;
  // Most pixels hold no depth (an object's frames: its masked pixels in a window): the bilateral
  // filter then walks its window so as to skip runs without depth (bilateral.comp).
  bool sparse = false;
};

// Throws std::invalid_argument naming the bad field.
void validate(const PreprocessParams& params);

// Push constants for an output of size k.width x k.height (input_size: the finer level's).
gpu::PreprocessPush make_push(const PreprocessParams& params, const Intrinsics& k,
                              int input_width = 0, int input_height = 0);

}  // namespace slamm
