#include "rotorflow/motion/rotating_frame.hpp"

#include <tbb/parallel_for.h>

namespace rotorflow::motion {
namespace {

Vec3 node_at(const grid::Block& b, const std::array<int, 3>& n) {
  const std::size_t id = b.node(n[0], n[1], n[2]);
  return {b.x[id], b.y[id], b.z[id]};
}

// Flux of omega x (x - origin) through the plane triangle (a, b, c) with area
// vector (b - a) x (c - a) / 2: exact for a linear field at the centroid.
double triangle_flux(const RotatingFrame& f, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 centroid = (1.0 / 3.0) * (a + b + c);
  return 0.5 * dot(f.velocity_at(centroid), cross(b - a, c - a));
}

}  // namespace

FaceArrays rotating_grid_flux(const grid::Block& b, const RotatingFrame& frame) {
  const FaceLayout L(b);
  FaceArrays gf;
  for (int dir = 0; dir < 3; ++dir) {
    gf[dir].assign(L.face_count(dir), 0.0);
    const int nf = L.cells(dir) + 1;
    const int da = (dir + 1) % 3, db = (dir + 2) % 3;  // e_a x e_b = +e_dir (face_geometry.cpp)
    tbb::parallel_for(0, L.line_count(dir), [&](int line) {
      for (int m = 0; m < nf; ++m) {
        const std::array<int, 3> o = L.face_node(dir, line, m);
        std::array<int, 3> oa = o, ob = o, oab = o;
        oa[da] += 1;
        ob[db] += 1;
        oab[da] += 1;
        oab[db] += 1;
        const Vec3 c0 = node_at(b, o), c1 = node_at(b, oa), c2 = node_at(b, oab), c3 = node_at(b, ob);
        gf[dir][static_cast<std::size_t>(m) + static_cast<std::size_t>(nf) * line] =
            triangle_flux(frame, c0, c1, c2) + triangle_flux(frame, c0, c2, c3);
      }
    });
  }
  return gf;
}

}  // namespace rotorflow::motion
