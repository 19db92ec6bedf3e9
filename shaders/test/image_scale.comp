#version 460
// Engine self-test for storage images: dst = 2 * src, texel by texel (R32F).
layout(local_size_x_id = 0, local_size_y_id = 1, local_size_z_id = 2) in;
layout(binding = 0, r32f) uniform readonly image2D src;
layout(binding = 1, r32f) uniform writeonly image2D dst;

void main() {
  const ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(p, imageSize(src)))) return;
  imageStore(dst, p, 2.0 * imageLoad(src, p));
}
