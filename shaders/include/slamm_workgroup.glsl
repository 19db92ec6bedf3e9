// The workgroup size of every slamm kernel, chosen by the host (engine::KernelDesc::local_size)
// through specialization constants 0, 1, 2.
//
// Use kLocalX/Y/Z, never gl_WorkGroupSize: glslang 12 folds gl_WorkGroupSize.x to its default
// (1) in expressions even when local_size_x_id is given, so the host's size would be silently
// ignored there. Declaring the same spec ids as named constants keeps both in step. The build
// rejects shaders that mention gl_WorkGroupSize (cmake/SlammShaders.cmake).
#ifndef SLAMM_WORKGROUP_GLSL
#define SLAMM_WORKGROUP_GLSL

layout(constant_id = 0) const uint kLocalX = 1;
layout(constant_id = 1) const uint kLocalY = 1;
layout(constant_id = 2) const uint kLocalZ = 1;
layout(local_size_x_id = 0, local_size_y_id = 1, local_size_z_id = 2) in;

#endif
