// Writes the exact synthetic RGB-D sequence of tests/support/synthetic_sequence.h to a folder,
// so tracking and fusion problems can be reproduced with `slamm fuse` outside the tests:
//   slamm_write_synthetic FOLDER FRAMES [STEP_M STEP_DEG WIDTH HEIGHT]
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "tests/support/synthetic_sequence.h"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s FOLDER FRAMES [STEP_M STEP_DEG WIDTH HEIGHT]\n", argv[0]);
    return 2;
  }
  try {
    const double step = argc > 3 ? std::stod(argv[3]) : 0.01;
    const double step_deg = argc > 4 ? std::stod(argv[4]) : 0.5;
    const int width = argc > 5 ? std::stoi(argv[5]) : 640;
    const int height = argc > 6 ? std::stoi(argv[6]) : 480;
    slamm::test::write_synthetic_sequence(argv[1], std::stoi(argv[2]), step, step_deg, width, height);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
