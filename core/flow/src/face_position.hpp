#pragma once
// Where a face of a block's face arrays (BlockLayout::face_index order) is:
// its position f along its line and the line's two tangential indices (a, b)
// ((j, k) for i faces, (i, k) for j faces, (i, j) for k faces), and the nodes
// of its corners.
#include <array>
#include <cstddef>

#include "rotorflow/flow/block_layout.hpp"

namespace rotorflow::flow::detail {

struct FacePosition {
  int f = 0, a = 0, b = 0;
};

inline FacePosition face_position(const BlockLayout& L, int dir, std::size_t face) {
  const int nf = L.cells(dir) + 1;
  const int line = static_cast<int>(face / nf), na = dir == 0 ? L.cj : L.ci;
  return {static_cast<int>(face % nf), line % na, line / na};
}

// Node (i, j, k) of the corner (t1, t2) in {0,1}^2 of face f of line (a, b) in direction d.
inline std::array<int, 3> face_node(int d, int f, int a, int b, int t1 = 0, int t2 = 0) {
  if (d == 0) return {f, a + t1, b + t2};
  if (d == 1) return {a + t1, f, b + t2};
  return {a + t1, b + t2, f};
}

}  // namespace rotorflow::flow::detail
