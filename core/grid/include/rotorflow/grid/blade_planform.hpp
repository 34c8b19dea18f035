#pragma once
// Rotor blade planform: radius, root cut-out, spanwise tables of chord, twist
// and quarter-chord line offsets, and the airfoil section by radius with linear
// blending between stations of different airfoils (thesis Section 2.2.4: "swept
// tips and non-linear twist and chord distributions defined as a function of
// span"). The blade mesh generator (blade_mesh.hpp) reads everything from here.
//
// Lengths are in the planform's own unit (`length_unit`, metres for the
// constructors and the UH-60A reader below); angles in degrees.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "rotorflow/grid/airfoil.hpp"

namespace rotorflow::grid {

// A piecewise-linear table value(r), r non-decreasing (a repeated radius is a
// step: the inboard value ends and the outboard one starts there). `source`
// names where it came from ("FILE" or "caradonna_tung") for messages.
struct RadialTable {
  std::vector<double> r, value;
  std::string source;
  // Linear interpolation; r outside [r.front(), r.back()] takes the end value.
  double at(double radius) const;
};

// An airfoil station: the section named `airfoil` holds at radius r; between two
// stations of different airfoils the normalised coordinates blend linearly.
struct AirfoilStation {
  double r = 0;
  std::string airfoil;
};

// Which sections make the section at one radius: (1 - weight) a + weight b.
struct SectionBlend {
  std::string a, b;
  double weight = 0;  // 0: a alone
};

struct BladePlanform {
  std::string name;
  std::string length_unit = "m";
  double radius = 0;       // R, hub centre to tip
  double root_cutout = 0;  // r_root, where the meshed blade starts
  RadialTable chord;       // > 0
  RadialTable twist_deg;   // nose-up positive (leading edge towards +y)
  RadialTable sweep;       // chordwise offset of the quarter-chord line, positive aft (+x)
  RadialTable droop;       // normal offset of the quarter-chord line, positive up (+y)
  std::vector<AirfoilStation> airfoil_stations;  // sorted by r
  // Every airfoil named by a station, resampled (resample_section) so sections
  // blend point by point.
  std::map<std::string, AirfoilCoordinates> airfoils;

  // The section at radius r in chord units, resampled (lower TE -> LE -> upper
  // TE, LE at x = 0), blended between neighbouring stations of different airfoils.
  SectionBlend blend_at(double r) const;
  AirfoilCoordinates section(double r) const;
  // Reference chord: the chord at 0.75 R (used for far-field distances in chords).
  double reference_chord() const { return chord.at(0.75 * radius); }
};

// Resamples a section to a fixed surface distribution: `n_per_side` points on
// each of the lower and upper surfaces (LE = the point of min x of the spline
// fit), at the same cosine-clustered arc-length fractions of each side, so two
// resampled sections blend point by point (lower TE -> LE -> upper TE order,
// 2 n_per_side - 1 points).
AirfoilCoordinates resample_section(const AirfoilCoordinates& a, int n_per_side = 201);

// (1 - w) a + w b, point by point; a and b resampled alike. Throws GridError on
// a size mismatch.
AirfoilCoordinates blend_sections(const AirfoilCoordinates& a, const AirfoilCoordinates& b, double w);

// The section a planform airfoil name stands for: naca<4 digits> (open TE),
// naca<4 digits>_sharp (closed TE), naca0012_sharp (TMR), else the coordinate
// file `airfoil_dir`/NAME.dat (or NAME itself if it has an extension). Throws
// ConfigError "WHERE: unknown airfoil 'NAME' (...)" when neither; the file reader's
// IoError/GridError for a bad file. `where` prefixes messages ("airfoil.dat:3").
AirfoilCoordinates planform_airfoil(const std::string& name, const std::filesystem::path& airfoil_dir,
                                    const std::string& where = "");

// Checks the planform (tables cover [root_cutout, radius], sorted, chord > 0,
// 0 <= root_cutout < radius, every station's airfoil loaded) and throws
// ConfigError naming the table and the problem.
void check_planform(const BladePlanform& p);

// Rectangular, untwisted, unswept blade of one airfoil.
BladePlanform rectangular_planform(double radius, double chord, double root_cutout,
                                   const std::string& airfoil = "naca0012",
                                   const std::filesystem::path& airfoil_dir = {});

// Caradonna & Tung (NASA TM-81232): R = 1.143 m, c = 0.1905 m, NACA 0012,
// untwisted; the root cut-out is not in our data and is a parameter (metres).
BladePlanform caradonna_tung_planform(double root_cutout);

// Options of the UH-60A-style table reader.
struct PlanformTableOptions {
  // Table length unit -> planform unit: the tables are in mm, the planform in
  // metres by default (1e-3); 1 keeps mm.
  double length_scale = 1e-3;
  std::string length_unit = "m";
  double radius = 0;       // table units (mm); 0: the last chord station (8178 mm)
  double root_cutout = 0;  // table units (mm); 0: the first chord station (1220 mm)
};

// Reads the four planform tables of `dir` (the layout of shared/data/uh60a):
//   chord.dat        "r chord"              (mm, mm)
//   twist.dat        "r twist"              (mm, deg, nose-up positive)
//   quarter_line.dat "r y z"                (mm; y: chordwise offset of the
//                    quarter chord, positive FORWARD (towards the LE) - the tip
//                    row -195.79 mm is the 20 deg swept-back tip - so sweep = -y;
//                    z: normal offset, positive up, = droop)
//   airfoil.dat      "r name"               (mm, airfoil name: sc1095, ...)
// '#' lines are comments. Airfoil names resolve through planform_airfoil with
// `airfoil_dir`. Throws ConfigError "FILE:LINE: problem" for an unsorted table,
// a non-number, a negative or zero chord, an unknown airfoil, a table starting
// after the root cut-out or ending before the tip.
BladePlanform read_planform_tables(const std::filesystem::path& dir, const std::filesystem::path& airfoil_dir,
                                   const PlanformTableOptions& options = {});

}  // namespace rotorflow::grid
