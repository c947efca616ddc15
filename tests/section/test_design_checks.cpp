// Trigger advice of the design checks (docs/design-checks.md rule 6) and the wall list that
// names the walls it refers to: dents on one set of the lobe pattern, as deep as the walls
// they go on are thick.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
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

}  // namespace
}  // namespace macrocrash
