#pragma once
// Airfoil section geometry: NACA 4-digit sections (open and closed trailing
// edge), the NASA TMR sharp-trailing-edge NACA 0012, coordinate files (Selig and
// Lednicer formats), and a smooth parametric surface (periodic-free cubic spline
// in arc length) from which points are redistributed with leading- and
// trailing-edge clustering for the C-mesh generator (thesis Section 2.2.4).
#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace rotorflow::grid {

// A section as one curve in chord units: from the trailing edge along the LOWER
// surface to the leading edge and back along the UPPER surface to the trailing
// edge (clockwise; this is the wrap order of a C-mesh with positive volumes).
// For a sharp (closed) trailing edge the first and last points coincide; for an
// open (blunt) one they differ by the base thickness.
struct AirfoilCoordinates {
  std::string name;
  std::vector<double> x, y;
  std::size_t size() const { return x.size(); }
  bool closed_trailing_edge(double tol = 1e-12) const;
};

// NACA 4-digit half thickness y_t(x) for thickness ratio t (0.12 for "0012").
// closed_te = false: the classic coefficient -0.1015 (open TE, y_t(1) = 0.00126 t/0.12);
// closed_te = true: -0.1036 (zero thickness at x = 1).
double naca4_half_thickness(double x, double t, bool closed_te);

// The TMR sharp-TE NACA 0012: y = 0.594689181 [0.298222773 sqrt(x) - 0.127125232 x
// - 0.357907906 x^2 + 0.291984971 x^3 - 0.105174606 x^4] (/work/shared/data/README.md,
// NASA Turbulence Modeling Resource). Zero at x = 1 to round-off.
double naca0012_sharp_half_thickness(double x);

// NACA 4-digit section "MPTT" (e.g. "0012", "2412") with camber line and thickness
// applied normal to it, sampled with `n_per_side` cosine-spaced points per surface
// (so 2*n_per_side - 1 points in all). Throws ConfigError on a bad code.
AirfoilCoordinates naca4(const std::string& digits, bool closed_te, int n_per_side = 401);

// The TMR sharp NACA 0012, sampled like naca4.
AirfoilCoordinates naca0012_sharp(int n_per_side = 401);

// Largest trailing-edge gap (chords) of a coordinate file: a wider one means
// the contour does not close (a surface missing or out of order).
inline constexpr double kMaxTrailingEdgeGap = 0.05;

// Refuses a contour (unit chord, AirfoilCoordinates order) whose ends are more
// than kMaxTrailingEdgeGap apart ("does not close") or whose segments cross
// (self-intersection; the base segment of a blunt TE included). Throws
// GridError "WHERE:LINE: ..." with `lines` the file line of each point (or point
// numbers when `lines` is empty).
void check_airfoil_contour(const AirfoilCoordinates& a, const std::string& where, const std::vector<int>& lines = {});

// Reads a coordinate file, detecting the format: Selig (name line, then x y from
// the TE over the upper surface to the LE and back over the lower surface) or
// Lednicer (name line, a line "N_upper N_lower", then the upper surface LE->TE
// and the lower surface LE->TE, blank lines between). Returns the section in
// the AirfoilCoordinates order, shifted so min x = 0 and scaled to unit chord
// (max x - min x); no rotation. Throws IoError "FILE:LINE: ..." on malformed input
// and GridError (check_airfoil_contour) on a contour that does not close or
// intersects itself.
AirfoilCoordinates read_airfoil_file(const std::filesystem::path& file);

// Closes a blunt trailing edge (as XFOIL's TGAP does): both surfaces move
// towards the mid point of the base by half the gap times ((x - x_b)/(1 - x_b))^3
// aft of x_b = 1 - blend_chords (C2-continuous at x_b). A simplification of the
// geometry (the thickness changes by at most the gap), used by the C-mesh option
// te_treatment close; the default meshes the base. Sharp sections are returned unchanged.
AirfoilCoordinates close_trailing_edge(const AirfoilCoordinates& a, double blend_chords = 0.2);

// Smooth parametric surface: natural cubic splines x(s), y(s) through the points
// in cumulative chord-length parameter s, normalised to [0, 1] (0 = lower TE,
// 1 = upper TE).
class AirfoilSurface {
 public:
  explicit AirfoilSurface(const AirfoilCoordinates& points);
  std::array<double, 2> point(double s) const;
  std::array<double, 2> tangent(double s) const;  // d(x, y)/ds, not normalised
  double length() const { return length_; }      // total arc length (chords)
  double s_leading_edge() const { return s_le_; }  // parameter of min x
  std::array<double, 2> trailing_edge_lower() const { return point(0.0); }
  std::array<double, 2> trailing_edge_upper() const { return point(1.0); }
  const std::string& name() const { return name_; }
  // The points the spline interpolates (duplicates removed).
  AirfoilCoordinates coordinates() const;
  bool sharp_trailing_edge() const;

  // `n` points from lower TE to upper TE (n odd puts one node on the LE): arc-
  // length spacing ds_te at both trailing edges and ds_le at the leading edge
  // (chords), smooth (tanh-type Vinokur) stretching in between.
  AirfoilCoordinates redistribute(int n, double ds_le, double ds_te) const;

  double arc_length(double s) const;    // arc length from the lower TE to s
  double parameter_at(double arc) const;  // inverse of arc_length

 private:
  std::string name_;
  std::vector<double> s_, x_, y_, mx_, my_;  // knots, values, second derivatives
  std::vector<double> table_s_, table_l_;    // parameter -> arc length table
  double length_ = 0.0, s_le_ = 0.5;
};

// One-sided / two-sided Vinokur (1983) stretching: n points on [0, 1] with first
// spacing d0 (and last spacing d1 for the two-sided version), fractions of the length.
std::vector<double> vinokur_one_sided(int n, double d0);
std::vector<double> vinokur_two_sided(int n, double d0, double d1);

}  // namespace rotorflow::grid
