// Parameter schemas: every kind of problem is reported, all at once, with the
// prefix "FILE: block.key (plugin)" and a "did you mean" where a near name exists.
#include <gtest/gtest.h>

#include <boost/property_tree/ptree.hpp>

#include "rotorflow/sdk/errors.hpp"
#include "rotorflow/sdk/params.hpp"
#include "rotorflow/sdk/strings.hpp"

using namespace rotorflow;

namespace {
ParamSchema roe_like() {
  ParamSchema s;
  s.add_choice("limiter", {"koren", "van_leer", "minmod", "first_order"}, std::string("koren"))
      .with_doc("MUSCL limiter");
  s.add_real("entropy_fix", 0.1).range(0.0, 1.0, true, false).with_unit("-");
  s.add_int("order", 2).range(1, 3);
  s.add_bool("point_vortex", true);
  s.add_real("radius").make_required().at_least(0.0, false).with_unit("m");
  s.add_real_list("stations", std::vector<double>{0.2, 0.5});
  return s;
}

Params apply(const ParamSchema& s, const std::string& info, Diagnostics& diag) {
  return s.apply(parse_info_string(info), "cases/bad.info", "flux", "roe", diag);
}
}  // namespace

TEST(Params, DefaultsAndValuesAreTyped) {
  Diagnostics diag;
  const Params p = apply(roe_like(), "radius 2.5; order 3; stations \"0.1, 0.3 0.9\"", diag);
  ASSERT_TRUE(diag.empty()) << join(diag.problems, "\n");
  EXPECT_EQ(p.text("limiter"), "koren");
  EXPECT_DOUBLE_EQ(p.real("entropy_fix"), 0.1);
  EXPECT_EQ(p.integer("order"), 3);
  EXPECT_TRUE(p.flag("point_vortex"));
  EXPECT_DOUBLE_EQ(p.real("radius"), 2.5);
  EXPECT_EQ(p.reals("stations"), (std::vector<double>{0.1, 0.3, 0.9}));
}

TEST(Params, ReportsEveryProblemAtOnce) {
  Diagnostics diag;
  apply(roe_like(), "entropy_fx 0.2; entropy_fix 1.5; order two; limiter kore; point_vortex maybe", diag);
  ASSERT_EQ(diag.problems.size(), 6u) << join(diag.problems, "\n");
  const std::string all = join(diag.problems, "\n");
  EXPECT_NE(all.find("cases/bad.info: flux.entropy_fx (roe): unknown parameter 'entropy_fx'. Did you mean 'entropy_fix'?"),
            std::string::npos) << all;
  EXPECT_NE(all.find("flux.entropy_fix (roe): parameter 'entropy_fix' = 1.5 violates 0 <= entropy_fix < 1"),
            std::string::npos) << all;
  EXPECT_NE(all.find("flux.order (roe): 'two' is not a valid integer"), std::string::npos) << all;
  EXPECT_NE(all.find("flux.limiter (roe): 'kore' is not allowed; expected one of koren, van_leer, minmod, "
                     "first_order. Did you mean 'koren'?"),
            std::string::npos) << all;
  EXPECT_NE(all.find("flux.point_vortex (roe): 'maybe' is not a valid bool"), std::string::npos) << all;
  EXPECT_NE(all.find("flux.radius (roe): missing required parameter 'radius'"), std::string::npos) << all;
}

TEST(Params, ExclusiveBoundsAndDuplicates) {
  Diagnostics diag;
  apply(roe_like(), "radius 0; order 2; order 3", diag);
  const std::string all = join(diag.problems, "\n");
  EXPECT_NE(all.find("violates radius > 0 (m)"), std::string::npos) << all;
  EXPECT_NE(all.find("given more than once"), std::string::npos) << all;
}

TEST(Params, RealParsingIsStrict) {
  Diagnostics diag;
  apply(roe_like(), "radius 1.0x", diag);
  ASSERT_EQ(diag.problems.size(), 1u);
  EXPECT_NE(diag.problems[0].find("'1.0x' is not a valid real"), std::string::npos);
  Diagnostics nan_diag;
  apply(roe_like(), "radius nan", nan_diag);
  EXPECT_EQ(nan_diag.problems.size(), 1u);
}

TEST(Params, NestedKeysAreDotted) {
  ParamSchema s;
  s.add_real("core.radius", 0.1);
  Diagnostics diag;
  const Params p = s.apply(parse_info_string("core { radius 0.05 }"), "f", "wake", "", diag);
  ASSERT_TRUE(diag.empty()) << join(diag.problems, "\n");
  EXPECT_DOUBLE_EQ(p.real("core.radius"), 0.05);
}

TEST(Params, ParamsFromInfoThrowsConfigError) {
  EXPECT_THROW(params_from_info(roe_like(), "limiter koren"), ConfigError);  // radius missing
  EXPECT_NO_THROW(params_from_info(roe_like(), "radius 1"));
}

TEST(Info, OneLineBlocksAndCommentsAsInDesign) {
  // DESIGN.md §4 writes blocks on one line with ';' separators and ';' comment lines.
  const auto tree = parse_info_string(
      "; NACA 0012, transonic Euler\n"
      "case       { name naca0012_transonic }\n"
      "mesh       { type c_mesh; wrap 257; normal 65; farfield_chords 30 }\n"
      "flow       { mach 0.8; alpha_deg 1.25 }\n"
      "geometry   { file \"a;b.dat\" }\n");
  EXPECT_EQ(tree.get<std::string>("case.name"), "naca0012_transonic");
  EXPECT_EQ(tree.get<int>("mesh.wrap"), 257);
  EXPECT_EQ(tree.get<double>("mesh.farfield_chords"), 30.0);
  EXPECT_EQ(tree.get<double>("flow.alpha_deg"), 1.25);
  EXPECT_EQ(tree.get<std::string>("geometry.file"), "a;b.dat");
}

TEST(Strings, SuggestionsOnlyForPlausibleTypos) {
  EXPECT_EQ(closest_match("reo", {"roe", "hllc"}), "roe");
  EXPECT_EQ(closest_match("spalart", {"none", "baldwin_lomax"}), "");
  EXPECT_EQ(levenshtein("kitten", "sitting"), 3u);
}

// Issue 18, class 3: integers are 64-bit literals, range-checked; without a
// declared bound of their own, limited to the 32-bit range the models use.
TEST(Params, IntegersBeyond32BitsAreRefusedNotTruncated) {
  ParamSchema s;
  s.add_int("iterations", 10).at_least(1);
  s.add_int("seed", 1).range(0, 9.0e18);  // a declared wider range is honoured
  Diagnostics diag;
  apply(s, "iterations 2147483647", diag);
  EXPECT_TRUE(diag.empty()) << join(diag.problems, "\n");
  apply(s, "iterations 2147483648", diag);
  ASSERT_EQ(diag.problems.size(), 1u);
  EXPECT_NE(diag.problems[0].find("'iterations' = 2147483648 violates 1 <= iterations <= 2147483647"),
            std::string::npos)
      << diag.problems[0];
  Diagnostics d2;
  apply(s, "iterations 99999999999999999999", d2);
  ASSERT_EQ(d2.problems.size(), 1u);
  EXPECT_NE(d2.problems[0].find("beyond the 64-bit integer range"), std::string::npos) << d2.problems[0];
  Diagnostics d3;
  const Params p = apply(s, "seed 4294967296", d3);
  EXPECT_TRUE(d3.empty()) << join(d3.problems, "\n");
  EXPECT_EQ(p.integer("seed"), 4294967296LL);
}

// Issue 18, class 4: a key the caller handles (`plugin`) given twice is an error.
TEST(Params, AllowedKeysGivenTwiceAreReported) {
  ParamSchema s = roe_like();
  s.allow_key("plugin");
  Diagnostics diag;
  apply(s, "plugin roe; plugin hllc; radius 1", diag);
  ASSERT_EQ(diag.problems.size(), 1u);
  EXPECT_NE(diag.problems[0].find("flux.plugin (roe): parameter 'plugin' is given more than once"), std::string::npos)
      << diag.problems[0];
}

// Issue 18, class 6: a list of problems is capped, then counted.
TEST(Params, LongProblemListsAreSummarised) {
  Diagnostics diag;
  for (int i = 0; i < 200000; ++i) diag.add("f: b.k" + std::to_string(i), "unknown parameter");
  try {
    diag.throw_if_any();
    FAIL();
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_LT(m.size(), 4000u);
    EXPECT_NE(m.find("... and 199980 more problems (200000 in total; the first 20 are shown)"), std::string::npos);
  }
}
