// Torsion constants of thin-walled beam sections against Bredt–Batho by hand (theory.md §2.3,
// docs/derivations.md §11): the cells come from the wall graph, so a box drawn as two open
// polylines is as closed as the `rectangle`, and a twisted member of it follows T L / (G J).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "../solver/model_text.hpp"
#include "macrocrash/model/beam_section.hpp"
#include "macrocrash/solver/simulation.hpp"
#include "test_sections.hpp"

namespace macrocrash {
namespace {

using section::Polyline;
using section::SectionSpec;
using section::Shape;

// 54 x 54 mm mid-line box, 1.4 mm walls: A = 2916 mm^2, \oint ds/t = 216 / 1.4.
constexpr double kSide = 54, kT = 1.4;
constexpr double kBoxArea = kSide * kSide;
constexpr double kBoxJ = 4 * kBoxArea * kBoxArea / (4 * kSide / kT);
constexpr double kBoxZt = 2 * kBoxArea * kT;  // fully plastic torque 2 A t tau_y

SectionSpec box_of_two_polylines() {
  SectionSpec s;
  s.shape = Shape::walls;
  s.polylines = {Polyline{{{-27, -27}, {27, -27}, {27, 27}}, false, {kT, kT}},
                 Polyline{{{27, 27}, {-27, 27}, {-27, -27}}, false, {kT, kT}}};
  return s;
}

TEST(BeamTorsion, BoxOfTwoOpenPolylinesIsTheClosedBox) {
  SectionSpec rectangle;
  rectangle.shape = Shape::rectangle;
  rectangle.width = rectangle.height = kSide;
  rectangle.thickness = kT;
  const auto walls = model::thin_walled_section(box_of_two_polylines());
  const auto closed = model::thin_walled_section(rectangle);
  EXPECT_NEAR(walls.J / kBoxJ, 1.0, 1e-6);
  EXPECT_NEAR(closed.J / kBoxJ, 1.0, 1e-6);
  EXPECT_NEAR(walls.Zt / kBoxZt, 1.0, 1e-9);
  EXPECT_NEAR(closed.Zt / kBoxZt, 1.0, 1e-9);
}

// Shear areas (docs/derivations.md §8): a box's shear across a pair of its walls is carried by
// the other pair, 2 h t; a thin circular tube's is half its area, pi D t / 2 (a skewed wall
// counts with the square of its direction's component, which integrates round it to that).
TEST(BeamShear, ShearAreasAreTheWallsAlongTheShear) {
  const auto b = model::thin_walled_section(testing::rectangle(60, 100, 2));
  EXPECT_NEAR(b.shear_area_z, 2 * 100 * 2, 1e-9);  // shear along z: the 100 mm walls
  EXPECT_NEAR(b.shear_area_y, 2 * 60 * 2, 1e-9);
  const auto c = model::thin_walled_section(testing::circle(60, 1.5));
  EXPECT_NEAR(c.shear_area_y, std::numbers::pi * 60 * 1.5 / 2, 1e-9);
  EXPECT_NEAR(c.shear_area_z, c.shear_area_y, 1e-12);
  SectionSpec octagon;  // 32 sides: the projected walls tend to the circle's half area
  octagon.shape = Shape::polygon;
  octagon.sides = 32;
  octagon.side = 60 * std::sin(std::numbers::pi / 32);
  octagon.thickness = 1.5;
  const auto p = model::thin_walled_section(octagon);
  EXPECT_NEAR(p.shear_area_y / (0.5 * p.area), 1.0, 1e-9);
  EXPECT_NEAR(p.shear_area_z / (0.5 * p.area), 1.0, 1e-9);
}

TEST(BeamTorsion, HatWithClosingPlateIsItsCellPlusOpenFlanges) {
  // tor_hatw of issue 9: a 54 x 54 hat with 15 mm flanges, closed by a plate from -42 to 42
  // and spot welded: one Bredt cell, and each flange two separate 1.4 mm plies as open strips.
  SectionSpec s;
  s.shape = Shape::walls;
  s.polylines = {
      Polyline{
          {{-42, 0}, {-27, 0}, {-27, 54}, {27, 54}, {27, 0}, {42, 0}}, false, {kT, kT, kT, kT, kT}},
      Polyline{{{-42, 0}, {42, 0}}, false, {kT}}};
  s.spotwelds = {{{-42, 0}, {-27, 0}, 30}, {{27, 0}, {42, 0}, 30}};
  const auto b = model::thin_walled_section(s);
  const double flanges_J = 2 * 15 * 2 * kT * kT * kT / 3;
  const double flanges_Zt = 2 * 15 * 2 * kT * kT / 2;
  EXPECT_NEAR(b.J / (kBoxJ + flanges_J), 1.0, 1e-9);
  EXPECT_NEAR(b.Zt / (kBoxZt + flanges_Zt), 1.0, 1e-9);
}

TEST(BeamTorsion, TwoCellsOfDifferentWidthShareTheWebsShearFlow) {
  // Cells 60 x 50 and 40 x 50, outer walls t = 1.5, web t_w = 1: Bredt–Batho by Cramer's rule.
  // Cell i: q_i (outer part of its contour / t + 50 / t_w) - q_j 50 / t_w = 2 A_i (G theta' = 1).
  SectionSpec s;
  s.shape = Shape::walls;
  s.polylines = {Polyline{{{0, 0}, {60, 0}, {100, 0}, {100, 50}, {60, 50}, {0, 50}},
                          true,
                          {1.5, 1.5, 1.5, 1.5, 1.5, 1.5}},
                 Polyline{{{60, 0}, {60, 50}}, false, {1.0}}};
  const double t = 1.5, tw = 1.0, A1 = 60 * 50, A2 = 40 * 50;
  const double web = 50 / tw, a11 = (60 + 50 + 60) / t + web, a22 = (40 + 50 + 40) / t + web;
  const double det = a11 * a22 - web * web;
  const double q1 = (2 * A1 * a22 + web * 2 * A2) / det, q2 = (a11 * 2 * A2 + web * 2 * A1) / det;
  const auto b = model::thin_walled_section(s);
  EXPECT_NEAR(b.J / (2 * A1 * q1 + 2 * A2 * q2), 1.0, 1e-9);
  // Plastic: both cells reach the outside through a 1.5 mm wall, so q = tau_y t in both and the
  // web carries nothing: T_p = 2 (A1 + A2) t tau_y.
  EXPECT_NEAR(b.Zt / (2 * (A1 + A2) * t), 1.0, 1e-9);
}

TEST(BeamTorsion, TwistOfTheTwoPolylineBoxIsTLOverGJ) {
  // tor_walls2 of issue 9: 100 mm cantilever beam of the box, end torque 10 kN mm.
  const auto m = testing::model_from(
      "materials:\n"
      "  mild: {E: 210 GPa, density: 7850 kg/m^3, yield: 250 MPa}\n"
      "sections:\n"
      "  s: {shape: walls, walls: [{points: [[-27, -27], [27, -27], [27, 27]], thickness: 1.4 "
      "mm}, {points: [[27, 27], [-27, 27], [-27, -27]], thickness: 1.4 mm}], material: mild}\n"
      "nodes: {1: [0, 0, 0], 2: [100, 0, 0]}\n"
      "elements:\n"
      "  - {id: 1, type: beam, nodes: [1, 2], section: s, plastic: false}\n"
      "fixed: [{nodes: [1], dofs: all}, {nodes: [2], dofs: [x, y, z, ry, rz]}]\n"
      "loads: [{node: 2, moment: [10, 0, 0], ramp: 2 ms}]\n"
      "control: {end_time: 10 ms, damping: 5}\n",
      "tor_walls2");
  solver::Simulation sim(m);
  while (sim.time() < 10) {
    sim.compute();
    sim.advance();
  }
  sim.compute();
  const double G = 210.0 / (2 * (1 + 0.3));  // GPa = kN/mm^2, nu = 0.3 by default
  const double expected = 10 * 100 / (G * kBoxJ);
  const double twist = sim.rotation(std::size_t(sim.node_index(2))).x();
  std::printf("measured: twist %.6g rad, T L / (G J) = %.6g rad\n", twist, expected);
  EXPECT_NEAR(twist / expected, 1.0, 0.01);
}

}  // namespace
}  // namespace macrocrash
