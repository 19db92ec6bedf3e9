// Pinhole intrinsics K of a depth camera with its image size.
#pragma once

namespace slamm {

struct Intrinsics {
  float fx = 0, fy = 0, cx = 0, cy = 0;
  int width = 0, height = 0;

  // K of pyramid level `level` made by 2x2 block averaging: coarse pixel centre u' covers fine
  // pixels 2u' and 2u'+1, i.e. fine coordinate 2u' + 0.5, so c' = (c + 0.5) / 2 - 0.5.
  Intrinsics level(int level) const {
    Intrinsics k = *this;
    for (int i = 0; i < level; ++i) {
      k.fx *= 0.5f;
      k.fy *= 0.5f;
      k.cx = (k.cx + 0.5f) * 0.5f - 0.5f;
      k.cy = (k.cy + 0.5f) * 0.5f - 0.5f;
      k.width /= 2;
      k.height /= 2;
    }
    return k;
  }
};

}  // namespace slamm
