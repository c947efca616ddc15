// Properties of the explicit engine that any correct implementation has: thread-count
// independence, conservation of momentum without external forces, exact free fall, rigid-body
// kinematics and rigid walls that take energy only while nodes press on them.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <numbers>
#include <tuple>

#include "macrocrash/core/input_error.hpp"
#include "macrocrash/solver/simulation.hpp"
#include "model_text.hpp"
#include "run_to.hpp"

namespace macrocrash {
namespace {

using solver::Simulation;
using solver::Vec3;

const char* const kMaterial =
    "materials: {steel: {E: 210 GPa, nu: 0.3, density: 7850 kg/m^3, yield: 250 MPa, "
    "hardening_modulus: 1 GPa}}\n"
    "sections: {bar: {shape: solid_rectangle, width: 10, height: 10, material: steel},\n"
    "           tube: {shape: rectangle, width: 40, height: 30, thickness: 1.5, material: "
    "steel}}\n";

// A square grid of beams in the x-y plane, n x n nodes 50 mm apart.
std::string grid(int n, const std::string& extra) {
  std::string s = kMaterial;
  s += "nodes:\n";
  auto id = [n](int i, int j) { return 1 + i + j * n; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      s += "  " + std::to_string(id(i, j)) + ": [" + std::to_string(50 * i) + ", " +
           std::to_string(50 * j) + ", 0]\n";
  s += "elements:\n";
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      if (i + 1 < n)
        s += "  - {type: beam, nodes: [" + std::to_string(id(i, j)) + ", " +
             std::to_string(id(i + 1, j)) + "], section: bar}\n";
      if (j + 1 < n)
        s += "  - {type: beam, nodes: [" + std::to_string(id(i, j)) + ", " +
             std::to_string(id(i, j + 1)) + "], section: tube}\n";
    }
  return s + extra;
}

TEST(Solver, TwoThreadsGiveBitIdenticalResults) {
  // 39 x 39 nodes, 2964 beams: several element chunks and two node chunks.
  const auto m = testing::model_from(
      grid(39,
           "fixed: [{nodes: [1, 2, 3], dofs: all}]\n"
           "initial_velocity: [{nodes: all, velocity: [0, 3 m/s, 20 m/s], angular: [0, 0, "
           "0.01]}]\ncontrol: {end_time: 1}\n"),
      "threads");
  Simulation one(m, 1), two(m, 2);
  for (int s = 0; s < 150; ++s) {
    one.step();
    two.step();
  }
  one.compute();
  two.compute();
  ASSERT_EQ(one.nodes().size(), two.nodes().size());
  for (std::size_t i = 0; i < one.nodes().size(); ++i) {
    ASSERT_EQ(one.nodes().x[i], two.nodes().x[i]) << "node " << i;
    ASSERT_EQ(one.nodes().R[i], two.nodes().R[i]) << "node " << i;
  }
  EXPECT_EQ(one.energies().internal, two.energies().internal);
  EXPECT_EQ(one.energies().kinetic, two.energies().kinetic);
  EXPECT_GT(one.energies().internal, 0);
}

TEST(Solver, FreeStructureConservesMomentum) {
  // No supports, no loads: internal forces are self-equilibrated, so linear and angular
  // momentum stay put while the grid tumbles, vibrates and yields.
  const auto m = testing::model_from(
      grid(6,
           "initial_velocity:\n  - {nodes: all, velocity: [1 m/s, 0, 0]}\n"
           "  - {nodes: [1, 2, 3], velocity: [0, 0, 30 m/s], angular: [1, 0, 0 rad/ms]}\n"
           "control: {end_time: 5}\n"),
      "momentum");
  Simulation sim(m);
  sim.compute();
  auto linear = [&] {
    Vec3 p = Vec3::Zero();
    for (std::size_t i = 0; i < sim.nodes().size(); ++i)
      p += sim.nodes().mass[i] * sim.nodes().v[i];
    return p;
  };
  const Vec3 p0 = linear(), L0 = sim.angular_momentum();
  double worst = 0;
  while (sim.time() < 5) {
    sim.advance();
    sim.compute();
    worst = std::max(worst, sim.energies().balance_error);
  }
  EXPECT_LT((linear() - p0).norm(), 1e-9 * p0.norm());
  // Angular momentum of the staggered scheme drifts only by round-off per step.
  EXPECT_LT((sim.angular_momentum() - L0).norm(), 1e-6 * L0.norm());
  EXPECT_GT(sim.energies().internal, 0);
  EXPECT_LT(worst, 0.005);
}

TEST(Solver, FreeFallUnderGravityIsExact) {
  // Central differences integrate constant acceleration exactly: z = -g t^2 / 2.
  const auto m = testing::model_from(std::string(kMaterial) +
                                         "nodes: {1: [0, 0, 0]}\n"
                                         "elements: [{type: mass, node: 1, mass: 2 kg}]\n"
                                         "gravity: [0, 0, -9.81 m/s^2]\n"
                                         "control: {end_time: 100, max_dt: 0.1}\n",
                                     "free_fall");
  Simulation sim(m);
  while (sim.time() < 100 - 1e-9) sim.step();
  sim.compute();
  const double g = 9.81e-3;  // mm/ms^2
  EXPECT_NEAR(sim.displacement(0).z(), -0.5 * g * 100 * 100, 1e-9 * 49.05);
  EXPECT_NEAR(sim.velocity(0).z(), -g * 100, 1e-9);
  const auto e = sim.energies();
  EXPECT_NEAR(e.kinetic, e.external_work, 1e-6 * e.external_work);
}

TEST(Solver, RigidBodyNodesMoveAsOne) {
  // Three nodes of a rigid body spinning and flying: distances between them never change,
  // and the body's kinetic energy is that of a rigid body.
  const auto m = testing::model_from(std::string(kMaterial) +
                                         "nodes: {1: [0, 0, 0], 2: [100, 0, 0], 3: [0, 50, 0]}\n"
                                         "rigid_bodies: [{name: block, nodes: [1, 2, 3], mass: "
                                         "10 kg, inertia: [1e4, 2e4, 3e4]}]\n"
                                         "initial_velocity: [{nodes: [1], velocity: [5, 0, 0], "
                                         "angular: [0.02, 0.05, 0.1]}]\n"
                                         "control: {end_time: 200, max_dt: 0.01}\n",
                                     "rigid");
  Simulation sim(m);
  sim.compute();
  const double T0 = sim.energies().kinetic;
  for (int s = 0; s < 20000; ++s) {
    sim.advance();
    sim.compute();
  }
  const auto& x = sim.nodes().x;
  EXPECT_NEAR((x[1] - x[0]).norm(), 100, 1e-9);
  EXPECT_NEAR((x[2] - x[0]).norm(), 50, 1e-9);
  EXPECT_NEAR((x[2] - x[1]).norm(), std::hypot(100, 50), 1e-9);
  EXPECT_NEAR(sim.energies().kinetic, T0, 1e-6 * T0);
  // Node 1 at 5 m/s and the spin w = (0.02, 0.05, 0.1) rad/ms: the centre c = (100/3, 50/3, 0)
  // moves at V = v1 + w x (c - x1) = (10/3, 10/3, -4/3) mm/ms, 200 ms long.
  const Vec3 centre = (x[0] + x[1] + x[2]) / 3 - Vec3(100.0 / 3, 50.0 / 3, 0);
  EXPECT_LT((centre - 200 * Vec3(10.0 / 3, 10.0 / 3, -4.0 / 3)).norm(), 1e-6);
}

TEST(Solver, PenaltyWallStopsAMassAndGivesEnergyBack) {
  // An elastic (frictionless penalty) wall: the mass bounces back at its impact speed and the
  // wall's energy returns to zero once contact ends.
  const auto m = testing::model_from(std::string(kMaterial) +
                                         "nodes: {1: [0, 0, 0], 2: [100, 0, 0]}\n"
                                         "elements: [{type: beam, nodes: [1, 2], section: bar}]\n"
                                         "initial_velocity: [{nodes: all, velocity: [2, 0, 0]}]\n"
                                         "walls: [{name: w, point: [101, 0, 0], normal: [-1, 0, "
                                         "0], contact: penalty}]\ncontrol: {end_time: 3}\n",
                                     "penalty");
  Simulation sim(m);
  double worst = 0;
  while (sim.time() < 3) {
    sim.compute();
    worst = std::max(worst, sim.energies().balance_error);
    sim.advance();
  }
  sim.compute();
  const auto e = sim.energies();
  EXPECT_GT(sim.walls()[0].peak, 0);
  EXPECT_NEAR(e.wall, 0, 0.01 * e.initial);  // contact onset and release are not smooth
  EXPECT_LT(sim.velocity(0).x(), 0);         // moving away from the wall
  EXPECT_LT(worst, 0.005);
}

TEST(Solver, RigidBodyStopsOnAKinematicWall) {
  // A 200 kg body on three nodes hits a kinematic wall: square on, it stops dead (the impulse
  // is its momentum, the wall takes all its energy); at an angle it also turns, and no node
  // ever goes through the wall. The energy balance holds in both.
  for (const char* tilt : {"0", "30"}) {
    const auto m = testing::model_from(
        std::string(kMaterial) + "nodes: {1: [0, 0, 0], 2: [0, " + tilt +
            ", 300], 3: [0, 200, 0]}\n"
            "rigid_bodies: [{name: engine, nodes: [1, 2, 3], mass: 200 kg, inertia: [1e6, 2e6, "
            "3e6]}]\ninitial_velocity: [{nodes: all, velocity: [-15.6 m/s, 0, 0]}]\n"
            "walls: [{name: barrier, point: [-10, 0, 0], normal: [1, 0, 0]}]\n"
            "control: {end_time: 30, max_dt: 0.005}\n",
        "rigid_wall");
    Simulation sim(m);
    double worst = 0, deepest = 0;
    while (sim.time() < 30) {
      sim.compute();
      worst = std::max(worst, sim.energies().balance_error);
      sim.advance();
      for (std::size_t i = 0; i < 3; ++i) deepest = std::min(deepest, sim.nodes().x[i].x() + 10);
    }
    sim.compute();
    const auto e = sim.energies();
    EXPECT_LT(worst, 0.005) << "tilt " << tilt;
    EXPECT_GT(deepest, -1e-6) << "tilt " << tilt;  // mm: the rotation within a step is linearised
    EXPECT_GT(e.wall, 0);
    if (std::string(tilt) == "0") {
      EXPECT_NEAR(e.wall, e.initial, 1e-6 * e.initial);
      EXPECT_NEAR(sim.walls()[0].impulse, 200 * 15.6, 1e-6 * 3120);
    }
  }
}

// Three 1 kg masses at 10 m/s along -x towards a 200 x 100 mm kinematic wall at x = 0 (centre
// (0, 0, 0), height along z): one in front of it, one 20 mm beyond its edge in y, and one that
// passes beside it and then slides across behind its plane (velocity (-10, -4, 0) m/s from
// y = 160: it crosses x = 0 at y = 120, beyond the edge, and is behind the rectangle from
// y = 100 on). The first stops dead, impulse 10 N s; the others keep their speed.
// The three masses and the wall, with `wall_extra` added to the wall's keys.
std::string three_masses_at_a_finite_wall(const std::string& wall_extra) {
  return "nodes: {1: [10, 0, 0], 2: [10, 120, 0], 3: [100, 160, 0]}\n"
         "elements: [{id: 1, type: mass, node: 1, mass: 1 kg}, {id: 2, type: mass, node: 2, "
         "mass: 1 kg},\n"
         "           {id: 3, type: mass, node: 3, mass: 1 kg}]\n"
         "initial_velocity: [{nodes: [1, 2], velocity: [-10 m/s, 0, 0]},\n"
         "                   {nodes: [3], velocity: [-10 m/s, -4 m/s, 0]}]\n"
         "walls: [{name: block, point: [0, 0, 0], normal: [1, 0, 0], size: [200 mm, 100 mm], "
         "up: [0, 0, 1]" +
         wall_extra +
         "}]\n"
         "control: {end_time: 30, max_dt: 0.01}\n";
}

TEST(Solver, AWallOfFiniteSizeStopsOnlyWhatIsInFrontOfIt) {
  const auto m = testing::model_from(three_masses_at_a_finite_wall(""), "finite_wall");
  Simulation sim(m);
  const double worst = testing::run_to(sim, 30);
  auto node = [&](int id) { return std::size_t(sim.node_index(id)); };
  EXPECT_NEAR(sim.nodes().x[node(1)].x(), 0.0, 1e-9);
  EXPECT_NEAR(sim.velocity(node(1)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(sim.walls()[0].impulse, 10.0, 1e-6);
  EXPECT_NEAR(sim.nodes().x[node(2)].x(), 10 - 300, 1e-6);
  EXPECT_NEAR(sim.velocity(node(3)).x(), -10.0, 1e-9);
  EXPECT_NEAR(sim.velocity(node(3)).y(), -4.0, 1e-9);
  EXPECT_LT(sim.nodes().x[node(3)].y(), 100 - 1);  // it did go behind the rectangle
  EXPECT_LT(worst, 1e-9);
}

// The same three masses against the face of a solid block (`solid: true`, the 200 x 100 mm
// rectangle's prism behind its plane): the third, beside the block and behind its plane, comes
// at its side y = 100 and stops on it, sliding on along -x at 10 m/s; its 4 m/s across, 8 J,
// goes to the wall, and the wall's force along its normal is still node 1's alone. With
// friction 0.3 the side's 4 N s impulse takes 0.3 x 4 m/s = 1.2 m/s off its sliding at once
// (kinematic Coulomb, one step), and node 1's face has nothing to slide on.
TEST(Solver, ASolidWallHoldsWhatComesAtItsSides) {
  for (const double mu : {0.0, 0.3}) {
    const auto m = testing::model_from(
        three_masses_at_a_finite_wall(", solid: true, friction: " + std::to_string(mu)),
        "solid_wall");
    Simulation sim(m);
    const double worst = testing::run_to(sim, 30);
    auto node = [&](int id) { return std::size_t(sim.node_index(id)); };
    const double slide = 10 - mu * 4;
    std::printf(
        "measured: friction %.1f: node 3 at y = %.9f mm, v = (%.6f, %.6f) m/s, wall "
        "impulse %.6f N s, wall energy %.6f J\n",
        mu, sim.nodes().x[node(3)].y(), sim.velocity(node(3)).x(), sim.velocity(node(3)).y(),
        sim.walls()[0].impulse, sim.energies().wall);
    EXPECT_NEAR(sim.nodes().x[node(1)].x(), 0.0, 1e-9);
    EXPECT_NEAR(sim.nodes().x[node(2)].x(), 10 - 300, 1e-6);  // beside it in front: passes
    EXPECT_NEAR(sim.nodes().x[node(3)].y(), 100.0, 1e-9);
    EXPECT_NEAR(sim.velocity(node(3)).x(), -slide, 1e-9);
    EXPECT_NEAR(sim.velocity(node(3)).y(), 0.0, 1e-9);
    EXPECT_NEAR(sim.walls()[0].impulse, 10.0 + mu * 4, 1e-6);
    EXPECT_NEAR(sim.energies().wall + sim.energies().friction,
                50 + 0.5 * (100 + 16 - slide * slide), 1e-6);
    EXPECT_LT(worst, 1e-9);
  }
  try {
    testing::model_from(
        "nodes: {1: [10, 0, 0]}\nelements: [{type: mass, node: 1, mass: 1 kg}]\n"
        "control: {end_time: 1}\nwalls: [{point: [0, 0, 0], normal: [1, 0, 0], "
        "solid: true}]\n",
        "solid_wall_bad");
    FAIL() << "a solid wall without a size was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(e.message.find("only a wall with a 'size' is a solid block"), std::string::npos)
        << e.message;
  }
}

// A solid block's side holds what rests on it near the front edge, what crosses the block in
// one step, and a node that starts on it. (Review of session 16: a node held on a side 0.5 mm
// behind the front plane of a block turned by 30 degrees was thrown out through the front at
// 0.5 mm / dt, 36.5 m/s from rest, because rounding left it 1e-14 mm inside; a node crossing a
// 200 mm block at 300 mm a step passed; a node on a side was refused as 50 mm behind the wall.)
TEST(Solver, ASolidWallsSidesHoldWhatRestsOnThemAndWhatCrossesInOneStep) {
  const std::string block =
      "elements: [{id: 1, type: mass, node: 1, mass: 1 kg}]\n"
      "walls: [{name: block, point: [0, 0, 0], normal: [NORMAL], size: [200 mm, 100 mm], "
      "up: [0, 0, 1], solid: true}]\n";
  auto model = [&](const std::string& normal, const std::string& rest) {
    std::string b = block;
    b.replace(b.find("NORMAL"), 6, normal);
    return b + rest;
  };
  {
    // At rest 0.01 mm off the side of the turned block, 0.5 mm behind its front plane, pulled
    // onto the side at 981 m/s^2: it lands (0.981 kN x 0.01 mm = 0.00981 J to the wall) and
    // stays.
    const double c = std::sqrt(3.0) / 2;
    const Vec3 normal(c, 0.5, 0), across = Vec3::UnitZ().cross(normal);  // the side a = +100
    const Vec3 at = -0.5 * normal + 100.01 * across, g = -981 * across;
    const auto m =
        testing::model_from(model(fmt::format("{:.17g}, 0.5, 0", c),
                                  fmt::format("nodes: {{1: [{:.17g}, {:.17g}, 0.11]}}\n"
                                              "gravity: [{:.17g} m/s^2, {:.17g} m/s^2, 0]\n"
                                              "control: {{end_time: 30, max_dt: 0.0137}}\n",
                                              at.x(), at.y(), g.x(), g.y())),
                            "solid_wall_side_rest");
    Simulation sim(m);
    const Vec3 start = sim.nodes().x[0];
    const double worst = testing::run_to(sim, 30);
    std::printf("measured: resting on the side: moved %.6f mm, speed %.3g m/s, wall %.6f J\n",
                (sim.nodes().x[0] - start).norm(), sim.velocity(0).norm(), sim.energies().wall);
    EXPECT_NEAR((sim.nodes().x[0] - start).norm(), 0.01, 1e-6);
    EXPECT_LT(sim.velocity(0).norm(), 1e-9);
    // Gravity's work over the 0.01 mm, as the ledger books it with the mid-step rule, all to
    // the wall.
    EXPECT_NEAR(sim.energies().wall, sim.energies().external_work, 1e-12);
    EXPECT_NEAR(sim.energies().wall, 0.981 * 0.01, 0.03 * 0.981 * 0.01);
    EXPECT_LT(worst, 1e-9);
  }
  // A node at y on the axis-aligned block's side y = 100 and moving across at speed (m/s),
  // stepped at dt: it ends on the side, at rest, its kinetic energy all the wall's. At 100 m/s
  // and 3 ms it crosses the 200 mm block in one step; at 1 m/s it starts on the side.
  for (const auto& [y, speed, dt] : {std::tuple{130.0, 100.0, 3.0}, std::tuple{100.0, 1.0, 0.01}}) {
    const auto m = testing::model_from(
        model("1, 0, 0", fmt::format("nodes: {{1: [-50, {}, 0]}}\n"
                                     "initial_velocity: [{{nodes: [1], velocity: [0, -{} m/s, "
                                     "0]}}]\n"
                                     "control: {{end_time: 30, max_dt: {}}}\n",
                                     y, speed, dt)),
        "solid_wall_across");
    Simulation sim(m);
    testing::run_to(sim, 30);
    EXPECT_NEAR(sim.nodes().x[0].y(), 100.0, 1e-9) << speed;
    EXPECT_NEAR(sim.velocity(0).norm(), 0.0, 1e-9) << speed;
    EXPECT_NEAR(sim.energies().wall, 0.5 * speed * speed, 1e-9 * speed * speed) << speed;
  }
}

// A rigid body's nodes meet a solid block's sides too: a 2 kg body of two nodes beside the
// 200 x 100 mm block and behind its plane, moving in at 2 m/s across (and 1 m/s along -x),
// stops on the side y = 100 with its lower node there, keeps sliding along -x at 1 m/s without
// turning, and gives the wall its 4 J across.
TEST(Solver, ARigidBodysNodesMeetASolidWallsSides) {
  const auto m = testing::model_from(
      "nodes: {1: [-50, 130, 0], 2: [-50, 180, 0]}\n"
      "rigid_bodies: [{name: block_body, nodes: [1, 2], mass: 2 kg, inertia: [1000, 1000, "
      "1000]}]\n"
      "initial_velocity: [{nodes: [1, 2], velocity: [-1 m/s, -2 m/s, 0]}]\n"
      "walls: [{name: block, point: [0, 0, 0], normal: [1, 0, 0], size: [200 mm, 100 mm], "
      "up: [0, 0, 1], solid: true}]\n"
      "control: {end_time: 40, max_dt: 0.01}\n",
      "solid_wall_rigid_body");
  Simulation sim(m);
  const double worst = testing::run_to(sim, 40);
  const std::size_t centre = sim.rigid_body_node(0);
  std::printf(
      "measured: rigid body on the side: node 1 y = %.9f mm, v = (%.6f, %.6f) m/s, "
      "wall %.6f J\n",
      sim.nodes().x[0].y(), sim.velocity(centre).x(), sim.velocity(centre).y(),
      sim.energies().wall);
  EXPECT_NEAR(sim.nodes().x[0].y(), 100.0, 1e-6);
  EXPECT_NEAR(sim.velocity(centre).x(), -1.0, 1e-9);
  EXPECT_NEAR(sim.velocity(centre).y(), 0.0, 1e-9);
  EXPECT_NEAR(sim.energies().wall, 4.0, 1e-6);
  EXPECT_LT(worst, 1e-6);
}

TEST(Solver, AWallOfFiniteSizeNeedsKinematicContactAndAnUpAcrossIt) {
  const std::string base =
      "nodes: {1: [10, 0, 0]}\nelements: [{id: 1, type: mass, node: 1, mass: 1 kg}]\n"
      "control: {end_time: 1}\nwalls: [{point: [0, 0, 0], normal: [1, 0, 0], ";
  for (const auto& [wall, says] :
       {std::pair<std::string, std::string>{"size: [200, 100], contact: penalty}]",
                                            "needs kinematic contact"},
        {"size: [200, 100], up: [1, 0, 0]}]", "is parallel to the normal"},
        {"size: [200, -1]}]", "must be positive"},
        {"up: [0, 0, 1]}]", "only a wall with a 'size' has an 'up'"}}) {
    try {
      testing::model_from(base + wall + "\n", "finite_wall_bad");
      FAIL() << wall << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(e.message.find(says), std::string::npos) << e.message;
    }
  }
}

TEST(Solver, MassOnSpringNeedsNoMaterialsOrSections) {
  // Nothing here uses a material or a section, so the model need not have them. 1 kg on
  // 10 kN/mm: omega = sqrt(k/m) = sqrt(10) rad/ms, so 1 m/s gives an amplitude of
  // v/omega = 0.31623 mm, reached at a quarter period pi/(2 omega) = 0.49673 ms.
  const auto m = testing::model_from(
      "nodes: {1: [0, 0, 0], 2: [100, 0, 0]}\n"
      "elements: [{type: spring, nodes: [1, 2], stiffness: 10 kN/mm},\n"
      "           {type: mass, node: 2, mass: 1 kg}]\n"
      "fixed: [{nodes: [1], dofs: all}, {nodes: [2], dofs: [y, z]}]\n"
      "initial_velocity: [{nodes: [2], velocity: [1 m/s, 0, 0]}]\n"
      "control: {end_time: 1, max_dt: 0.001}\n",
      "no_materials");
  EXPECT_TRUE(m.materials.empty());
  EXPECT_TRUE(m.sections.empty());
  Simulation sim(m);
  double peak = 0, at = 0;
  while (sim.time() < 1) {
    sim.step();
    if (sim.displacement(1).x() > peak) {
      peak = sim.displacement(1).x();
      at = sim.time();
    }
  }
  EXPECT_NEAR(peak, 1 / std::sqrt(10.0), 1e-4);
  EXPECT_NEAR(at, std::numbers::pi / (2 * std::sqrt(10.0)), 2e-3);
}

// A 1 kg rod between nodes 1 and 2, 1000 mm apart along x, massless nodes, and `velocities`.
std::string rod(const std::string& velocities) {
  return "nodes: {1: [-500, 0, 10], 2: [500, 0, 10]}\n"
         "rigid_bodies: [{name: rod, nodes: [1, 2], mass: 1 kg, inertia: [1, 83333.333, "
         "83333.333]}]\n"
         "initial_velocity: " +
         velocities + "\ncontrol: {end_time: 5, max_dt: 0.01}\n";
}

TEST(Solver, RigidBodyMovesWithTheVelocityOfWhicheverNodeIsGiven) {
  // One node given -1 m/s in z, the first or the second: either way the rod translates at
  // -1 m/s (formerly only the first node counted, and a rod given node 2 stayed at rest), with
  // kinetic energy m v^2 / 2 = 0.5 J and both nodes 5 mm lower after 5 ms.
  for (const char* node : {"1", "2"}) {
    Simulation sim(testing::model_from(
        rod(std::string("[{nodes: [") + node + "], velocity: [0, 0, -1]}]"), "rod_velocity"));
    sim.compute();
    EXPECT_NEAR(sim.energies().kinetic, 0.5, 1e-12) << "node " << node;
    while (sim.time() < 5 - 1e-9) sim.step();
    for (std::size_t i = 0; i < 2; ++i)
      EXPECT_LT((sim.displacement(i) - Vec3(0, 0, -5)).norm(), 1e-9) << "node " << node;
  }
}

TEST(Solver, RigidBodySpinsWhenItsNodesAreGivenARotation) {
  // The ends given -1 and +1 m/s in z: w x (1000, 0, 0) = (0, 0, 2) needs w_y = -0.002 rad/ms,
  // the centre stays put, kinetic energy I_yy w^2 / 2 = 83333.333 * 4e-6 / 2 = 0.16667 J.
  Simulation sim(testing::model_from(
      rod("[{nodes: [1], velocity: [0, 0, -1]}, {nodes: [2], velocity: [0, 0, 1]}]"), "rod_spin"));
  sim.compute();
  EXPECT_NEAR(sim.energies().kinetic, 0.5 * 83333.333 * 4e-6, 1e-9);
  const std::size_t body = sim.user_node_count();
  EXPECT_LT(sim.nodes().v[body].norm(), 1e-12);
  EXPECT_LT((sim.nodes().R[body] * sim.nodes().w[body] - Vec3(0, -0.002, 0)).norm(), 1e-12);
}

TEST(Solver, RigidBodyVelocitiesThatAreNoRigidMotionAreRefused) {
  // Node 2 given a velocity along the rod relative to node 1 would stretch it; a velocity to
  // every node besides a spin would too (each node at 5 m/s cannot also turn).
  for (const char* velocities :
       {"[{nodes: [1], velocity: [0, 0, -1]}, {nodes: [2], velocity: [1, 0, 0]}]",
        "[{nodes: all, velocity: [5, 0, 0], angular: [0, 0, 0.1]}]"}) {
    const auto m = testing::model_from(rod(velocities), "rod_not_rigid");
    try {
      Simulation sim(m);
      ADD_FAILURE() << "accepted " << velocities;
    } catch (const InputError& e) {
      EXPECT_EQ(e.key.rfind("initial_velocity[", 0), 0u) << e.what();
      EXPECT_NE(e.message.find("rigid body 'rod': the velocities given to its nodes are not one "
                               "rigid motion"),
                std::string::npos)
          << e.what();
    }
  }
  // Two different spins for the one body.
  const auto m = testing::model_from(
      rod("[{nodes: [1], angular: [0, 0, 0.1]}, {nodes: [2], angular: [0, 0, 0.2]}]"), "rod_spins");
  try {
    Simulation sim(m);
    ADD_FAILURE() << "accepted two angular velocities";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key, "initial_velocity[1]") << e.what();
    EXPECT_NE(e.message.find("a rigid body has one"), std::string::npos) << e.what();
  }
}

TEST(Solver, RigidBodyWithoutInertiaUnderAMomentIsRefused) {
  // A one-node body of 1 kg under 1 kN*mm: no inertia to answer the moment with (formerly
  // clamped to 1e-12, spinning to 5e11 J in 1 ms). Given I = 1 kg*mm^2 about z it turns at
  // alpha = M / I = 1 rad/ms^2: after 1 ms w = 1 rad/ms, kinetic energy I w^2 / 2 = 0.5 J.
  const std::string body =
      "nodes: {1: [0, 0, 0], 2: [100, 0, 0]}\ncontrol: {end_time: 1, max_dt: 0.001}\n"
      "loads: [{node: 1, moment: [0, 0, 1]}]\nrigid_bodies: [{nodes: [1], mass: 1";
  try {
    Simulation sim(testing::model_from(body + "}]\n", "rigid_no_inertia"));
    ADD_FAILURE() << "accepted a rigid body without inertia under a moment";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key, "rigid_bodies[0]");
    EXPECT_NE(e.message.find("rigid body 'rigid_body_1' has no rotational inertia at all, but "
                             "loads[0] can turn it"),
              std::string::npos)
        << e.what();
    EXPECT_NE(e.message.find("inertia:"), std::string::npos) << e.what();
  }
  Simulation sim(testing::model_from(body + ", inertia: [1, 1, 1]}]\n", "rigid_inertia"));
  while (sim.time() < 1 - 1e-9) sim.step();
  sim.compute();
  const std::size_t centre = sim.user_node_count();
  EXPECT_NEAR(sim.energies().kinetic, 0.5, 1e-3);
  const Vec3 w = sim.nodes().R[centre] * sim.nodes().w[centre];
  EXPECT_LT((w - Vec3(0, 0, 1)).norm(), 1e-3);  // w = alpha t
}

TEST(Solver, RigidRodOfPointMassesNeedsNoInertiaAboutItsAxisUnlessTwisted) {
  // Two 0.5 kg point masses 1000 mm apart: no inertia about the rod's axis, 2 * 0.5 * 500^2 =
  // 250000 kg*mm^2 about the others. 1 kN across the rod at node 2 cannot twist it: accepted,
  // the centre rises by F t^2 / 2M = t^2 / 2 mm and the rod turns by alpha t^2 / 2 with
  // alpha = F 500 / I = 0.002 rad/ms^2. A twisting moment at node 2 is refused.
  const std::string rod =
      "nodes: {1: [-500, 0, 0], 2: [500, 0, 0]}\n"
      "elements: [{type: mass, node: 1, mass: 0.5}, {type: mass, node: 2, mass: 0.5}]\n"
      "rigid_bodies: [{name: rod, nodes: [1, 2]}]\ncontrol: {end_time: 1, max_dt: 0.001}\n";
  Simulation sim(
      testing::model_from(rod + "loads: [{node: 2, force: [0, 0, 1]}]\n", "rod_point_masses"));
  while (sim.time() < 1 - 1e-9) sim.step();
  const double z1 = sim.displacement(0).z(), z2 = sim.displacement(1).z();
  EXPECT_NEAR(0.5 * (z1 + z2), 0.5, 1e-6);
  EXPECT_NEAR(std::asin((z2 - z1) / 1000), 0.5 * 0.002, 1e-6);
  try {
    Simulation twisted(
        testing::model_from(rod + "loads: [{node: 2, moment: [1, 0, 0]}]\n", "rod_twisted"));
    ADD_FAILURE() << "accepted a twisting moment on a rod without axial inertia";
  } catch (const InputError& e) {
    EXPECT_NE(e.message.find("rigid body 'rod' has no rotational inertia about ["),
              std::string::npos)
        << e.what();
  }
}

TEST(Solver, BlockSlidingOnAKinematicFloorStopsAtTheCoulombDistanceWithoutTurning) {
  // A flat 10 kg block on four corners slides at 1 m/s on a floor with mu = 0.3 under gravity:
  // Coulomb friction decelerates it at mu g, so it stops after v^2 / (2 mu g) = 169.9 mm, and
  // with its load shared symmetrically by the corners it does not yaw. (Gauss-Seidel contact
  // gave 159 mm and 1.46 degrees of yaw: the first corner took the load.)
  const auto m = testing::model_from(
      "nodes: {1: [-50, -50, 0], 2: [50, -50, 0], 3: [50, 50, 0], 4: [-50, 50, 0]}\n"
      "rigid_bodies: [{name: block, nodes: [1, 2, 3, 4], mass: 10 kg, inertia: [20000, 20000, "
      "20000]}]\n"
      "initial_velocity: [{nodes: [1, 2, 3, 4], velocity: [1, 0, 0]}]\n"
      "walls: [{name: floor, point: [0, 0, 0], normal: [0, 0, 1], friction: 0.3}]\n"
      "gravity: [0, 0, -9.81 m/s^2]\ncontrol: {end_time: 500 ms, max_dt: 0.1 ms}\n",
      "sliding_block");
  Simulation sim(m);
  double worst = 0;
  while (sim.time() < 500 - 1e-9) {
    sim.step();
    worst = std::max(worst, sim.energies().balance_error);
  }
  sim.compute();
  const double coulomb = 1.0 / (2 * 0.3 * 9.81e-3);  // mm (m/s = mm/ms, g in mm/ms^2)
  const auto i = std::size_t(sim.node_index(1));
  std::printf("measured: slide %.3f mm vs %.3f mm, yaw %.2e deg, balance %.1e\n",
              sim.displacement(i).x(), coulomb, sim.rotation(i).z() * 180 / 3.14159265, worst);
  EXPECT_NEAR(sim.displacement(i).x() / coulomb, 1.0, 0.002);
  EXPECT_LT(std::abs(sim.rotation(i).z()), 1e-9);
  EXPECT_LT(std::abs(sim.displacement(i).y()), 1e-9);
  EXPECT_LT(worst, 0.01);
}

// A stable step below the smallest a run takes stops it before it starts (exit 3): the message
// names what sets the step, an element the user can find, not only "control" (review: a spring
// on a 1e-20 kg mass, and a density of 1e-300 kg/mm^3 stepping on its beams' wave transit).
TEST(StableStep, TooSmallAStepNamesTheElementThatSetsIt) {
  auto message = [](const std::string& yaml, const std::string& name) -> std::string {
    try {
      const solver::Simulation sim(testing::model_from(yaml, name));
    } catch (const solver::UnstableRun& e) {
      return e.message;
    }
    return "accepted";
  };
  const std::string spring = message(
      "nodes: {1: [0, 0, 0], 2: [10, 0, 0]}\n"
      "elements:\n"
      "  - {id: 7, type: spring, nodes: [1, 2], stiffness: 1}\n"
      "  - {id: 8, type: mass, node: 2, mass: 1e-20 kg}\n"
      "fixed: [{nodes: [1], dofs: all}]\n"
      "control: {end_time: 2 ms}\n",
      "tiny_step_spring");
  EXPECT_NE(spring.find("(set by spring element 7)"), std::string::npos) << spring;
  const std::string wave = message(
      "materials: {light: {E: 210 GPa, density: 1e-300 kg/m^3, yield: 250 MPa}}\n"
      "sections: {bar: {shape: solid_rectangle, width: 10, height: 10, material: light}}\n"
      "nodes: {1: [0, 0, 0], 2: [100, 0, 0], 3: [300, 0, 0]}\n"
      "elements:\n"
      "  - {id: 4, type: beam, nodes: [1, 2], section: bar}\n"
      "  - {id: 5, type: beam, nodes: [2, 3], section: bar}\n"
      "  - {type: mass, node: 3, mass: 1 kg}\n"
      "fixed: [{nodes: [1], dofs: all}]\n"
      "control: {end_time: 2 ms}\n",
      "tiny_step_wave");
  EXPECT_NE(wave.find("beam element 4"), std::string::npos) << wave;
}

// A run stopped by control.min_dt (the crushed SuperBeam's step falls below it) completes the
// step at which it stops: its ledger holds that step's work as well as its elements' energy
// (before: the external work of the step was missing, 131 J, and the balance read 2.6 %).
TEST(MinDt, ARunStoppedByItEndsOnACompleteStep) {
  const std::string text =
      "materials:\n  steel: {E: 210 GPa, density: 7850 kg/m^3, yield: 250 MPa}\n"
      "sections:\n  tube: {shape: rectangle, width: 54 mm, height: 54 mm, thickness: 1.4 mm, "
      "material: steel}\n"
      "nodes: {1: [0, 0, 0], 2: [0, 0, 200 mm]}\n"
      "elements:\n"
      "  - {id: 1, type: superbeam, nodes: [1, 2], section: tube, orientation: [1, 0, 0], "
      "trigger: end}\n"
      "fixed: [{nodes: [1], dofs: all}]\n"
      "prescribed: [{nodes: [2], velocity: [~, ~, -10 m/s]}]\n"
      "control: {end_time: 17 ms, min_dt: 0.025 ms}\n";
  Simulation sim(testing::model_from(text, "min_dt_stop"));
  bool stopped = false;
  while (sim.time() < 17 && !stopped) {
    try {
      sim.compute();
      sim.advance();
    } catch (const solver::UnstableRun& e) {
      stopped = true;
      EXPECT_NE(e.message.find("control.min_dt"), std::string::npos) << e.message;
    }
  }
  ASSERT_TRUE(stopped);
  const solver::Energies e = sim.energies();
  std::printf(
      "measured: stopped at %.4f ms, internal %.2f J, external work %.2f J, balance "
      "%.2e\n",
      sim.time(), e.internal, e.external_work, e.balance_error);
  // The prescribed end has travelled 10 mm/ms for the run's time, against ~5 kJ of folding.
  EXPECT_GT(e.internal, 4000);
  EXPECT_LT(e.balance_error, 1e-3);
  EXPECT_NEAR(e.external_work, e.internal + e.kinetic, 1e-3 * e.external_work);
}

}  // namespace
}  // namespace macrocrash
