// The marching-cubes case tables, in Lorensen & Cline's formulation with Paul Bourke's corner
// and edge numbering (the numbering most implementations and references share):
//
//        7 ------6-------- 6           corner c sits at cube origin + kCornerOffset[c];
//       /|                /|           edge e joins corners kEdgeCorners[e];
//     7  |              5  |           case index bit c is set when corner c is negative
//     /  11             /  10          (inside, behind the surface: value < iso).
//    4 -------4------- 5   |
//    |   |             |   |           z
//    |   3 ------2-----|-- 2           |  y
//    8  /              9  /            | /
//    | 3               | 1             |/
//    |/                |/              +---- x
//    0 -------0------- 1
#pragma once

#include <array>
#include <cstdint>

namespace slamm::mc {

inline constexpr std::array<std::array<int, 3>, 8> kCornerOffset = {{
    {{0, 0, 0}},
    {{1, 0, 0}},
    {{1, 1, 0}},
    {{0, 1, 0}},
    {{0, 0, 1}},
    {{1, 0, 1}},
    {{1, 1, 1}},
    {{0, 1, 1}},
}};

inline constexpr std::array<std::array<int, 2>, 12> kEdgeCorners = {{
    {{0, 1}},
    {{1, 2}},
    {{2, 3}},
    {{3, 0}},
    {{4, 5}},
    {{5, 6}},
    {{6, 7}},
    {{7, 4}},
    {{0, 4}},
    {{1, 5}},
    {{2, 6}},
    {{3, 7}},
}};

// Bit e of kEdgeTable[case] is set when edge e crosses the surface (its corners differ).
extern const std::array<std::uint16_t, 256> kEdgeTable;

// Up to five triangles per case as edge numbers, three at a time, ended by -1. Each triangle is
// counter-clockwise seen from the positive side, so its right-hand normal points from negative
// (inside) to positive (free space).
extern const std::array<std::array<std::int8_t, 16>, 256> kTriangleTable;

}  // namespace slamm::mc
