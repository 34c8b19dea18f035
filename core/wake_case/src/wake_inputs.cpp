// Geometry, core and targets of a `wake` case, from the validated blocks.
#include <cmath>
#include <fstream>
#include <sstream>

#include "rotorflow/sdk/errors.hpp"
#include "rotorflow/sdk/wake/velocity_error.hpp"
#include "rotorflow/wake_case/wake_case.hpp"
#include "rotorflow/sdk/input_file.hpp"

namespace rotorflow::wake {
namespace {

// CSV with columns x0,y0,z0,x1,y1,z1,gamma[,core_radius]; '#' comment lines
// and one header line (non-numeric first field) are skipped.
void read_segment_file(const Case& c, const std::string& path, double rc, SegmentArrays& s) {
  const auto file = c.resolve_path(path);
  // Not a regular file (a FIFO, a directory, /dev/zero): refused before opening.
  require_regular_file(file, "segment file");
  std::ifstream in(file);
  if (!in)
    throw IoError(c.file + ": geometry.path: cannot open '" + file.string() +
                  "' (expected a CSV of x0,y0,z0,x1,y1,z1,gamma[,core_radius])");
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    std::stringstream ss(line);
    std::vector<double> vals;
    std::string cell;
    bool numeric = true;
    while (std::getline(ss, cell, ',')) {
      try {
        std::size_t used = 0;
        vals.push_back(std::stod(cell, &used));
      } catch (const std::exception&) {
        numeric = false;
        break;
      }
    }
    if (!numeric && s.size() == 0 && line_no <= 2) continue;  // header
    if (!numeric || (vals.size() != 7 && vals.size() != 8))
      throw IoError(file.string() + ":" + std::to_string(line_no) +
                    ": expected 7 or 8 numbers x0,y0,z0,x1,y1,z1,gamma[,core_radius]");
    s.add(vals[0], vals[1], vals[2], vals[3], vals[4], vals[5], vals[6],
          vals.size() == 8 ? vals[7] : rc);
  }
  if (s.size() == 0) throw IoError(file.string() + ": no segments found");
}

}  // namespace

SegmentArrays segments_from_case(const Case& c) {
  const Params& g = c.params("geometry");
  const Params& core = c.params("core");
  SegmentArrays s;
  s.core = vortex_core_from_string(core.text("model"));
  const double rc = core.real("radius");
  const std::string type = g.text("type");
  if (type == "vortex_ring") {
    add_vortex_ring(s, g.real("radius"), static_cast<int>(g.integer("segments")),
                    g.real("circulation"), rc);
  } else if (type == "helix") {
    add_helical_wake(s, static_cast<int>(g.integer("blades")), g.real("turns"), g.real("radius"),
                     g.real("pitch"), static_cast<int>(g.integer("segments_per_turn")),
                     g.real("circulation"), rc);
  } else if (type == "random") {
    add_random_segments(s, static_cast<std::size_t>(g.integer("count")),
                        static_cast<std::uint64_t>(g.integer("seed")), g.real("half_width"),
                        g.real("length"), g.real("circulation"), rc);
  } else if (type == "file") {
    read_segment_file(c, g.text("path"), rc, s);
  } else {
    throw ConfigError(c.file + ": geometry.type: '" + type +
                      "' is not one of vortex_ring, helix, random, file");
  }
  return s;
}

PointArrays targets_from_case(const Case& c) {
  const Params& t = c.params("targets");
  PointArrays p;
  const std::string type = t.text("type");
  const auto count = static_cast<std::size_t>(t.integer("count"));
  if (type == "random_box") {
    const auto& ctr = t.reals("center");
    if (ctr.size() != 3)
      throw ConfigError(c.file + ": targets.center: expected 3 numbers x y z, got " +
                        std::to_string(ctr.size()));
    const double h = t.real("half_width");
    const double hz = t.has("half_height") ? t.real("half_height") : h;
    add_random_points(p, count, static_cast<std::uint64_t>(t.integer("seed")), ctr[0], ctr[1],
                      ctr[2], h, h, hz);
  } else if (type == "axis") {
    // Points along the z axis in [-extent, extent] (the ring's and rotor's axis).
    const double e = t.real("extent");
    for (std::size_t i = 0; i < count; ++i)
      p.add(0.0, 0.0, count == 1 ? 0.0 : -e + 2.0 * e * double(i) / double(count - 1));
  } else {
    throw ConfigError(c.file + ": targets.type: '" + type + "' is not one of random_box, axis");
  }
  return p;
}

ErrorNorms error_norms(const VelocityArrays& v, const VelocityArrays& ref) {
  const VelocityErrors d = velocity_errors(v, ref);
  ErrorNorms e;
  e.max_abs = d.max_error;
  e.max_reference_speed = d.max_speed;
  e.rms = d.count ? std::sqrt(d.error_sq / double(d.count)) : 0.0;
  e.max_rel = d.max_speed > 0.0 ? d.max_rel() : 0.0;
  return e;
}

}  // namespace rotorflow::wake
