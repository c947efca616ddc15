// Trigger advice of the design checks (docs/design-checks.md rule 6) and the wall list that
// names the walls it refers to: dents on one set of the lobe pattern, as deep as the walls
// they go on are thick.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "macrocrash/section/analysis.hpp"
#include "macrocrash/section/section_report.hpp"
#include "test_materials.hpp"
#include "test_sections.hpp"

namespace macrocrash {
namespace {

section::SectionSpec square_walls(double t_bottom_top, double t_sides) {
  section::SectionSpec s;
  s.shape = section::Shape::walls;
  s.polylines = {{{{-27, -27}, {27, -27}, {27, 27}, {-27, 27}},
                  true,
                  {t_bottom_top, t_sides, t_bottom_top, t_sides}}};
  return s;
}

std::string trigger_fix(const section::SectionResult& r) {
  for (const auto& f : r.findings)
    if (f.fix.rfind("trigger it", 0) == 0) return f.fix;
  return "";
}

// The wall numbers named after "walls " in the advice: "walls 1 and 4", "walls 1, 2 and 3".
std::vector<int> named_walls(const std::string& fix) {
  std::vector<int> ids;
  std::size_t at = fix.find("walls ");
  if (at == std::string::npos) return ids;
  at += 6;
  while (at < fix.size()) {
    std::size_t used = 0;
    ids.push_back(std::stoi(fix.substr(at), &used));
    at += used;
    if (fix.compare(at, 2, ", ") == 0)
      at += 2;
    else if (fix.compare(at, 5, " and ") == 0)
      at += 5;
    else
      break;
  }
  return ids;
}

TEST(TriggerAdvice, WallsSectionDentDepthIsHalfToOneWallThickness) {
  // rw.yaml of issue 9: a walls square of 1.4 mm: 0.7-1.4 mm deep, from the walls' own
  // thickness (it used a fixed 1 mm).
  const auto r = section::analyse(square_walls(1.4, 1.4), testing::mild_steel_250(), {});
  const std::string fix = trigger_fix(r);
  EXPECT_NE(fix.find("depth 0.7-1.4 mm"), std::string::npos) << fix;
}

TEST(TriggerAdvice, SquareTubeDentsTwoOppositeWalls) {
  section::SectionSpec s;
  s.shape = section::Shape::rectangle;
  s.width = s.height = 54;
  s.thickness = 1.4;
  const auto r = section::analyse(s, testing::mild_steel_250(), {});
  const std::vector<int> ids = named_walls(trigger_fix(r));
  ASSERT_EQ(ids.size(), 2u) << trigger_fix(r);
  ASSERT_EQ(r.walls.size(), 4u);
  const auto& a = r.walls[std::size_t(ids[0] - 1)];
  const auto& b = r.walls[std::size_t(ids[1] - 1)];
  EXPECT_EQ(a.id, ids[0]);
  // Opposite faces: parallel, 54 mm apart (midpoints), so one set of the alternating pattern.
  const double ax = a.y1 - a.y0, az = a.z1 - a.z0, bx = b.y1 - b.y0, bz = b.z1 - b.z0;
  EXPECT_NEAR(std::abs(ax * bz - az * bx), 0, 1e-9);
  EXPECT_NEAR(std::hypot((a.y0 + a.y1 - b.y0 - b.y1) / 2, (a.z0 + a.z1 - b.z0 - b.z1) / 2), 54,
              1e-9);
  EXPECT_EQ(a.first_lobe, "in");
  EXPECT_EQ(b.first_lobe, "in");
  EXPECT_NE(trigger_fix(r).find("depth 0.7-1.4 mm"), std::string::npos) << trigger_fix(r);
}

TEST(TriggerAdvice, DentDepthFollowsTheDentedWallsThickness) {
  // Bottom and top 2 mm, sides 1 mm: whichever pair is dented, 0.5-1 of its own thickness.
  const auto r = section::analyse(square_walls(2.0, 1.0), testing::mild_steel_250(), {});
  const std::string fix = trigger_fix(r);
  const std::vector<int> ids = named_walls(fix);
  ASSERT_EQ(ids.size(), 2u) << fix;
  const double t = r.walls[std::size_t(ids[0] - 1)].thickness;
  EXPECT_EQ(t, r.walls[std::size_t(ids[1] - 1)].thickness);
  EXPECT_TRUE(t == 2.0 || t == 1.0);
  const std::string depth = t == 2.0 ? "depth 1.0-2.0 mm" : "depth 0.5-1.0 mm";
  EXPECT_NE(fix.find(depth), std::string::npos) << fix;
}

TEST(TriggerAdvice, DentsTheWidestFacesHoweverTheWallsAreListed) {
  // A 100 x 50 x 1.2 mm tube as a rectangle and as walls listed forwards and backwards: the
  // pattern's two sets are the solution's to swap, and the advice names the 100 mm faces in
  // each (listed backwards it named the 50 mm faces; a review).
  const section::SectionSpec rect = testing::rectangle(100, 50, 1.2);
  section::SectionSpec forwards;
  forwards.shape = section::Shape::walls;
  forwards.polylines = {{{{-50, -25}, {50, -25}, {50, 25}, {-50, 25}}, true, {1.2, 1.2, 1.2, 1.2}}};
  section::SectionSpec backwards = forwards;
  backwards.polylines[0].points = {{-50, 25}, {50, 25}, {50, -25}, {-50, -25}};
  for (const section::SectionSpec* s :
       std::vector<const section::SectionSpec*>{&rect, &forwards, &backwards}) {
    const auto r = section::analyse(*s, testing::mild_steel_250(), {});
    const std::vector<int> ids = named_walls(trigger_fix(r));
    ASSERT_EQ(ids.size(), 2u) << trigger_fix(r);
    for (const int id : ids) EXPECT_NEAR(r.walls[std::size_t(id - 1)].length, 100, 1e-9);
  }
}

TEST(GlobalBuckling, TakesThePeakTheMemberMeetsWithAVelocity) {
  // The 54 x 54 x 1.4 mm tube, 3000 mm long, at 10 m/s with Cowper-Symonds D = 40.4 /s, q = 5:
  // its first-fold peak is 75.6 kN static, 2.086 times that at the strain rate; the Euler load
  // of 135.4 kN lies between, so the member buckles globally (with the static peak it was
  // passed as below its critical length). The critical length is that of the dynamic peak.
  const section::SectionSpec s = testing::rectangle(54, 54, 1.4);
  material::Material m = testing::mild_steel_250();
  m.strain_rate = material::CowperSymonds{40.4e-3, 5};
  section::AnalysisOptions o;
  o.velocity = 10;
  o.length = 3000;
  const auto r = section::analyse(s, m, o);
  const double peak = r.peak_force * r.dynamic_factor;
  std::printf("measured: peak %.2f kN static, %.2f kN dynamic, Euler %.1f kN, critical %.0f mm\n",
              r.peak_force, peak, r.euler_load, r.critical_length);
  ASSERT_GT(peak, r.euler_load);
  ASSERT_LT(r.peak_force, r.euler_load);
  bool buckles = false;
  for (const auto& f : r.findings)
    buckles =
        buckles || (f.severity == "error" && f.message.find("Euler load") != std::string::npos);
  EXPECT_TRUE(buckles);
  // Clamped ends: 4 pi^2 E I / Lc^2 = the dynamic peak.
  EXPECT_NEAR(r.euler_load * 3000 * 3000 / (r.critical_length * r.critical_length), peak,
              1e-6 * peak);
}

TEST(WallList, TextAndJsonShowTheWallNumbersEndsAndThickness) {
  const auto r = section::analyse(square_walls(1.4, 1.4), testing::mild_steel_250(), {});
  const auto j = section::to_json(r);
  ASSERT_TRUE(j.contains("walls"));
  ASSERT_EQ(j["walls"].size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    const auto& w = j["walls"][i];
    EXPECT_EQ(w.at("id"), int(i) + 1);
    EXPECT_NEAR(w.at("length_mm").get<double>(), 54, 1e-9);
    EXPECT_NEAR(w.at("thickness_mm").get<double>(), 1.4, 1e-12);
    EXPECT_EQ(w.at("role"), "outer");
    // Both ends on the 54 mm square's mid-line.
    for (const char* end : {"start_mm", "end_mm"})
      EXPECT_NEAR(
          std::max(std::abs(w.at(end)[0].get<double>()), std::abs(w.at(end)[1].get<double>())), 27,
          1e-9);
  }
  const std::string text = section::text_report(r);
  EXPECT_NE(text.find("   1   (-27.0, -27.0)    (27.0, -27.0)        54.0    1.40"),
            std::string::npos)
      << text;
}

// The number after `lead` in a fix ("... at most 54.7 mm"), NaN when absent.
double advised(const std::string& fix, const std::string& lead) {
  const std::size_t at = fix.find(lead);
  return at == std::string::npos ? std::nan("") : std::stod(fix.substr(at + lead.size()));
}

// The fix of the first finding whose message holds `what`, "" when none does.
std::string fix_of(const section::SectionResult& r, const std::string& what) {
  for (const auto& f : r.findings)
    if (f.message.find(what) != std::string::npos) return f.fix;
  return "";
}

int count_of(const section::SectionResult& r, const std::string& what) {
  int n = 0;
  for (const auto& f : r.findings) n += f.message.find(what) != std::string::npos;
  return n;
}

section::SectionSpec hat(double flange) {
  section::SectionSpec s;
  s.shape = section::Shape::hat;
  s.width = s.height = 60;
  s.flange = flange;
  s.thickness = s.plate_thickness = 1.5;
  s.spotweld_pitch = 20;
  return s;
}

// H = 0.985 t^(1/3) C^(2/3) follows the geometry a fix changes: the width a fix names must clear
// its rule on the changed section, and be the nearest such width at the printed 0.1 mm
// (a review: applying "narrow the flange to at most 54.8 mm" exactly left the warning, and asked
// for 53.3 mm).
TEST(WidthFixes, FlangeNarrowedToTheAdvisedWidthClearsRule3) {
  const auto& m = testing::mild_steel_250();
  const auto r = section::analyse(hat(60), m, {});
  const double flange = advised(fix_of(r, "flange 60.0 mm is wider"), "at most ");
  const auto changed = section::analyse(hat(flange), m, {});
  const auto finer = section::analyse(hat(flange + 0.1), m, {});
  std::printf("measured: 2H %.3f at 60 mm, advised %.1f mm, 2H %.3f there, %.3f at +0.1 mm\n",
              2 * r.fold_half_length, flange, 2 * changed.fold_half_length,
              2 * finer.fold_half_length);
  EXPECT_LT(flange, 2 * r.fold_half_length);  // below the old advice: H shrinks with the flange
  EXPECT_LE(flange, 2 * changed.fold_half_length);
  EXPECT_GT(flange + 0.1, 2 * finer.fold_half_length);
  EXPECT_EQ(count_of(changed, "buckles on its own wavelength"), 0);
}

TEST(WidthFixes, NarrowWallWidenedToTheAdvisedWidthClearsRule2) {
  const auto& m = testing::mild_steel_250();
  const auto r = section::analyse(testing::rectangle(100, 12, 1.5), m, {});
  const double wall = advised(fix_of(r, "wall 12.0 mm is narrower"), "at least ");
  const auto changed = section::analyse(testing::rectangle(100, wall, 1.5), m, {});
  const auto coarser = section::analyse(testing::rectangle(100, wall - 0.1, 1.5), m, {});
  std::printf("measured: H %.3f at 12 mm, advised %.1f mm, H %.3f there\n", r.fold_half_length,
              wall, changed.fold_half_length);
  EXPECT_GT(wall, r.fold_half_length);  // the old advice (H = 16.5 mm) left H = 16.94 mm
  EXPECT_GE(wall, changed.fold_half_length);
  EXPECT_LT(wall - 0.1, coarser.fold_half_length);
  EXPECT_EQ(count_of(changed, "narrower than the fold half-length"), 0);
}

TEST(WidthFixes, RolledWallWidenedToTheAdvisedWidthClearsRule1b) {
  // Widen the short walls of 100 x 12 (it asked 33.0 mm, then 37.0 mm) and 200 x 50 (56.4, then
  // 57.3 mm) to the advised width: the roll H tan(45 deg) = H fits the half-wall arm.
  const auto& m = testing::mild_steel_250();
  for (const auto& [width, height] : std::vector<std::pair<double, double>>{{100, 12}, {200, 50}}) {
    const auto r = section::analyse(testing::rectangle(width, height, 1.5), m, {});
    const double wall =
        advised(fix_of(r, "rolls H tan(phi0)"), "widen the adjacent walls to at least ");
    const auto changed = section::analyse(testing::rectangle(width, wall, 1.5), m, {});
    const auto coarser = section::analyse(testing::rectangle(width, wall - 0.1, 1.5), m, {});
    std::printf("measured: %gx%g: advised %.1f mm, H %.3f there\n", width, height, wall,
                changed.fold_half_length);
    EXPECT_GT(wall, 2 * r.fold_half_length);
    EXPECT_LE(changed.fold_half_length, wall / 2 * (1 + 1e-12));
    EXPECT_GT(coarser.fold_half_length, (wall - 0.1) / 2);
    EXPECT_EQ(count_of(changed, "rolls H tan(phi0)"), 0);
  }
}

TEST(WidthFixes, WideFacesOfAMulticellNarrowedToTheAdvisedWidthClearRule2b) {
  // 120 x 60 in two cells: seven 60 mm faces above 5 H = 57.5 mm. Narrowed alike, H shrinks:
  // the advised face width is below 57.5 mm and clears the rule on that section.
  const auto& m = testing::mild_steel_250();
  const auto r = section::analyse(testing::multicell(120, 60, 1.5, 2, 1), m, {});
  const double face = advised(fix_of(r, "wall 60.0 mm is wider than 5 H"), "exceeds ");
  const auto changed = section::analyse(testing::multicell(2 * face, face, 1.5, 2, 1), m, {});
  const auto finer =
      section::analyse(testing::multicell(2 * (face + 0.1), face + 0.1, 1.5, 2, 1), m, {});
  std::printf("measured: 5H %.3f at 60 mm, advised %.1f mm, 5H %.3f there\n",
              5 * r.fold_half_length, face, 5 * changed.fold_half_length);
  EXPECT_LT(face, 5 * r.fold_half_length);
  EXPECT_LE(face, 5 * changed.fold_half_length);
  EXPECT_GT(face + 0.1, 5 * finer.fold_half_length);
  EXPECT_EQ(count_of(changed, "wider than 5 H"), 0);
}

TEST(SafeRounding, PitchLimitIsRoundedDown) {
  // "at most H = 21.3 mm" with H = 21.276 mm still warned: the limit is rounded down.
  const auto& m = testing::mild_steel_250();
  for (const double pitch : {30.0, 60.0}) {
    section::SectionSpec s = hat(22);  // H = 21.276 mm: it advised 21.3 mm
    s.spotweld_pitch = pitch;
    const auto r = section::analyse(s, m, {});
    const std::string fix = fix_of(r, "spot-weld pitch");
    ASSERT_FALSE(fix.empty());
    const double limit = advised(fix, fix.find("H = ") != std::string::npos ? "H = " : "at most ");
    std::printf("measured: pitch %g, H %.3f, advised %.1f\n", pitch, r.fold_half_length, limit);
    EXPECT_LE(limit, r.fold_half_length);
    EXPECT_GT(limit + 0.1, r.fold_half_length);
    s.spotweld_pitch = limit;
    EXPECT_EQ(count_of(section::analyse(s, m, {}), "spot-weld pitch"), 0);
  }
}

TEST(SafeRounding, MemberLengthThatStopsTheStrikerIsRoundedUp) {
  const auto& m = testing::mild_steel_250();
  section::AnalysisOptions o;
  o.mass = 500;
  o.velocity = 12;
  o.length = 400;
  const auto s = testing::rectangle(54, 54, 1.4);
  const auto r = section::analyse(s, m, o);
  ASSERT_TRUE(r.stroke_check && r.stroke_check->bottoms_out);
  const std::string fix = fix_of(r, "bottoms out");
  const double length = advised(fix, "a member of at least ");
  ASSERT_FALSE(std::isnan(length)) << fix;
  const double needed = *r.stop_distance / r.effective_crush_ratio;
  std::printf("measured: needed %.3f mm, advised %.0f mm\n", needed, length);
  EXPECT_GE(length, needed);
  EXPECT_LT(length - 1, needed);
  o.length = length;
  const auto longer = section::analyse(s, m, o);
  EXPECT_FALSE(longer.stroke_check->bottoms_out);
}

TEST(TriggerAdvice, TiedWidthsChooseTheSameWallsFromAnyStartingCorner) {
  // A 60 x 60 box, bottom and top 1 mm, sides 2 mm: both sets 60 mm wide. Listed from each of
  // its corners, either way round, it named the 1 mm walls or the 2 mm walls (a review: from
  // (-30, -30) anticlockwise the 1 mm, from (30, -30) the 2 mm); the tie goes to the thicker.
  const std::vector<section::Point> corners{{-30, -30}, {30, -30}, {30, 30}, {-30, 30}};
  for (const int turn : {1, 3})
    for (int start = 0; start < 4; ++start) {
      section::SectionSpec s;
      s.shape = section::Shape::walls;
      section::Polyline pl;
      pl.closed = true;
      for (int k = 0; k < 4; ++k) {
        const int from = (start + turn * k) % 4, to = (start + turn * (k + 1)) % 4;
        pl.points.push_back(corners[std::size_t(from)]);
        // Bottom (corners 0-1) and top (2-3) 1 mm, the sides 2 mm.
        pl.thickness.push_back(std::min(from, to) == 0 && std::max(from, to) == 1   ? 1.0
                               : std::min(from, to) == 2 && std::max(from, to) == 3 ? 1.0
                                                                                    : 2.0);
      }
      s.polylines = {pl};
      const auto r = section::analyse(s, testing::mild_steel_250(), {});
      const std::vector<int> ids = named_walls(trigger_fix(r));
      ASSERT_EQ(ids.size(), 2u) << trigger_fix(r);
      for (const int id : ids)
        EXPECT_EQ(r.walls[std::size_t(id - 1)].thickness, 2.0) << start << " " << turn;
      EXPECT_NE(trigger_fix(r).find("depth 1.0-2.0 mm"), std::string::npos) << trigger_fix(r);
    }
}

TEST(TriggerAdvice, TextSaysHowTheChosenWallsFoldInTheWallList) {
  // Listed from the top-left corner, the 100 mm faces of a 100 x 50 box fold outward in the
  // wall list's first lobe: the advice named them "the walls that fold inward".
  section::SectionSpec s;
  s.shape = section::Shape::walls;
  s.polylines = {{{{-50, 25}, {50, 25}, {50, -25}, {-50, -25}}, true, {1.5, 1.5, 1.5, 1.5}}};
  const auto r = section::analyse(s, testing::mild_steel_250(), {});
  const std::string fix = trigger_fix(r);
  const std::vector<int> ids = named_walls(fix);
  ASSERT_EQ(ids.size(), 2u) << fix;
  const std::string lobe = r.walls[std::size_t(ids[0] - 1)].first_lobe;
  for (const int id : ids) {
    EXPECT_NEAR(r.walls[std::size_t(id - 1)].length, 100, 1e-9);
    EXPECT_EQ(r.walls[std::size_t(id - 1)].first_lobe, lobe);
  }
  if (lobe == "out") {
    EXPECT_EQ(fix.find("the walls that fold inward"), std::string::npos) << fix;
    EXPECT_NE(fix.find("shown folding outward"), std::string::npos) << fix;
  } else {
    EXPECT_NE(fix.find("the walls that fold inward"), std::string::npos) << fix;
  }
}

TEST(CentralAngle, EquilateralTriangleCornersAreAllAlike) {
  // 60 deg corners of an equilateral triangle come out at 59.99999... or 60.00000... deg: none
  // is sharper than 60 deg (two of the three warned).
  section::SectionSpec s;
  s.shape = section::Shape::polygon;
  s.sides = 3;
  s.side = 100;
  s.thickness = 1.5;
  const auto r = section::analyse(s, testing::mild_steel_250(), {});
  EXPECT_EQ(count_of(r, "central angle"), 0);
}

// The text report's SFE table gives every arm's thickness where they differ, as JSON does: a
// hat's two T-junctions, mirror images of each other, read 1.50 and 3.00 (the first listed
// wall's, the web's at one and the welded flange pair's at the other).
TEST(TextReport, AJunctionsArmsOfDifferentThicknessAreAllShown) {
  const auto r = section::analyse(hat(20), testing::mild_steel_250(), {});
  const std::string text = section::text_report(r);
  int junctions = 0;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);)
    if (line.find("T-junction") != std::string::npos) {
      ++junctions;
      EXPECT_NE(line.find("3.00"), std::string::npos) << line;
      EXPECT_NE(line.find("1.50/"), std::string::npos) << line;
    }
  EXPECT_EQ(junctions, 2) << text;
}

}  // namespace
}  // namespace macrocrash
