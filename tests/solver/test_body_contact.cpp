// Semi-rigid bodies (issue 11 §4, docs/derivations.md §16): a body's contact box against a wall
// and a member, checked against the crush distance, rebound and impulse worked out by hand and
// against the statics of a simply supported beam loaded where the box presses it.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <string>

#include "macrocrash/core/input_error.hpp"
#include "macrocrash/solver/simulation.hpp"
#include "model_text.hpp"
#include "run_to.hpp"

namespace macrocrash {
namespace {

using solver::Simulation;

// Steel and a 20 x 20 mm bar section, the members most of these models press.
const std::string kSteelBar20 =
    "materials: {steel: {E: 210 GPa, nu: 0.3, density: 7850 kg/m^3, yield: 250 MPa}}\n"
    "sections: {bar: {shape: solid_rectangle, width: 20, height: 20, material: steel}}\n";

// Runs a model with one rigid body to its end time: the body's skin's deepest crush, where
// its centre ends and how fast, and the worst energy balance error.
struct BodyRun {
  double crush;
  solver::Vec3 position, velocity;
  double worst;
};
BodyRun run_body(const model::Model& m, double end_time) {
  Simulation sim(m);
  const double worst = testing::run_to(sim, end_time);
  const std::size_t k = sim.rigid_body_node(0);
  return {sim.body_skins()[0].record.max_crush, sim.nodes().x[k], sim.nodes().v[k], worst};
}

TEST(BodyContact, BoxDroppedOnAWallStopsAtTheCrushDistance) {
  // 100 kg at 5 m/s, its box's bottom face on the floor: a skin of 50 kN after 1 mm takes
  // 1250 J in 1/2 * 50 * 1 + 50 (d - 1), d = 25.5 mm. Unloading at the curve's 50 kN/mm gives back
  // 50^2 / (2 * 50) = 25 J: 0.7071 m/s; the wall's impulse is 100 kg * 5.7071 m/s = 570.71 N s.
  // Landing flat, it does not turn.
  const auto m = testing::model_from(
      "nodes: {1: [-10, 0, 0], 2: [10, 0, 0]}\n"
      "rigid_bodies:\n"
      "  - {name: engine, nodes: [1, 2], mass: 100 kg, inertia: [1e6, 2e6, 3e6],\n"
      "     contact: {box: {centre: [0, 0, 0], half_sizes: [100, 80, 50]},\n"
      "               crush: [[0, 0], [1 mm, 50 kN], [100 mm, 50 kN]]}}\n"
      "initial_velocity: [{nodes: all, velocity: [0, 0, -5 m/s]}]\n"
      "walls: [{name: floor, point: [0, 0, -50], normal: [0, 0, 1]}]\n"
      "control: {end_time: 20, max_dt: 0.002}\n",
      "skin_wall");
  Simulation sim(m);
  double lowest = 0, worst = 0;
  while (sim.time() < 20) {
    sim.compute();
    worst = std::max(worst, sim.energies().balance_error);
    sim.advance();
    lowest = std::min(lowest, sim.nodes().x[sim.rigid_body_node(0)].z());
  }
  sim.compute();
  const double v = sim.velocity(sim.rigid_body_node(0)).z();
  std::printf("measured: body crush %.4f mm, rebound %.4f m/s, impulse %.3f N s, turn %.2e\n",
              -lowest, v, sim.walls()[0].impulse, sim.rigid_body_rotation(0).norm());
  EXPECT_NEAR(-lowest, 25.5, 0.01 * 25.5);
  EXPECT_NEAR(sim.body_skins()[0].record.max_crush, 25.5, 0.01 * 25.5);
  EXPECT_NEAR(v, std::sqrt(0.5), 0.01 * std::sqrt(0.5));
  EXPECT_NEAR(sim.walls()[0].impulse, 100 * (5 + v), 1e-3 * 570.7);
  EXPECT_LT(sim.rigid_body_rotation(0).norm(), 1e-9);
  EXPECT_LT(worst, 0.01);
}

TEST(BodyContact, AWallThatListsItsNodesMeetsOnlyTheBodiesThatHaveOne) {
  // The body of the test above over two floors 10 mm apart, each listing nodes: the upper one
  // lists another body's node, so this body passes it and lands on the lower one, which lists
  // one of this body's nodes (a barrier's backing block behind the struck side, met by the
  // struck side's wheel and not by the engine). The same crush as above, 10 mm lower.
  const auto m = testing::model_from(
      "nodes: {1: [-10, 0, 0], 2: [10, 0, 0], 3: [500, 0, 0], 4: [520, 0, 0]}\n"
      "rigid_bodies:\n"
      "  - {name: engine, nodes: [1, 2], mass: 100 kg, inertia: [1e6, 2e6, 3e6],\n"
      "     contact: {box: {centre: [0, 0, 0], half_sizes: [100, 80, 50]},\n"
      "               crush: [[0, 0], [1 mm, 50 kN], [100 mm, 50 kN]]}}\n"
      "  - {name: other, nodes: [3, 4], mass: 10 kg, inertia: [1e5, 1e5, 1e5]}\n"
      "initial_velocity: [{nodes: [1, 2], velocity: [0, 0, -5 m/s]}]\n"
      "walls: [{name: upper, point: [0, 0, -50], normal: [0, 0, 1], nodes: [3]},\n"
      "        {name: lower, point: [0, 0, -60], normal: [0, 0, 1], nodes: [2]}]\n"
      "control: {end_time: 20, max_dt: 0.002}\n",
      "listed_walls");
  Simulation sim(m);
  double lowest = 0;
  while (sim.time() < 20) {
    sim.compute();
    sim.advance();
    lowest = std::min(lowest, sim.nodes().x[sim.rigid_body_node(0)].z());
  }
  EXPECT_NEAR(-lowest, 10 + 25.5, 0.01 * 25.5);
  EXPECT_EQ(sim.walls()[0].impulse, 0.0);
  EXPECT_NEAR(sim.walls()[1].impulse, 570.7, 0.01 * 570.7);
}

// A 600 mm beam along y pinned at y = -300 and y = 300, and a 20 kg body pushed into it with
// 5 kN along -x, its `contact` (a box or sphere centred on its centre of mass) at y = `y`;
// mass damping brings it to rest. Returns the supports' x reactions, where the body's centre
// ends, its rotation, its skin's deepest crush and the worst balance error.
struct Pushed {
  double r1, r2, y, turn, crush, worst;
};
Pushed push_cross_member(const std::string& contact, int y, const std::string& name) {
  const std::string at = std::to_string(y);
  const auto m = testing::model_from(
      kSteelBar20 + "nodes: {1: [0, -300, 0], 2: [0, 300, 0], 10: [45, " + at + ", 0], 11: [65, " +
          at +
          ", 0]}\n"
          "members: [{id: 1, nodes: [1, 2], type: beam, section: bar, elements: 6, plastic: "
          "false}]\n"
          "rigid_bodies:\n"
          "  - {name: engine, nodes: [10, 11], mass: 20 kg, inertia: [1e5, 1e5, 1e5],\n"
          "     contact: {" +
          contact +
          ", crush: [[0, 0], [10 mm, 100 kN]]}}\n"
          "fixed: [{nodes: [1, 2], dofs: [x, y, z, rx]}]\n"
          "loads: [{nodes: [10, 11], force: [-2.5 kN, 0, 0]}]\n"
          "control: {end_time: 150, damping: 0.2}\n",
      name);
  Simulation sim(m);
  const double worst = testing::run_to(sim, 150);
  return {sim.reaction(std::size_t(sim.node_index(1))).x(),
          sim.reaction(std::size_t(sim.node_index(2))).x(),
          sim.nodes().x[sim.rigid_body_node(0)].y(),
          sim.rigid_body_rotation(0).norm(),
          sim.body_skins()[0].record.max_crush,
          worst};
}

TEST(BodyContact, SpherePushingIntoASimplySupportedBeamLoadsItWhereItPresses) {
  // The sphere presses at y = 100: the supports carry 5 kN * 200 / 600 = 1.667 kN and 5 kN *
  // 400 / 600 = 3.333 kN, and the skin (10 kN/mm) is crushed 0.5 mm. (Frictionless, the sphere
  // creeps down the bent beam's slope, 2.1 mm in 150 ms, pushed square to the bent elements:
  // the lever rule is taken where it presses at the end.)
  const Pushed p = push_cross_member("sphere: {centre: [55, 100, 0], radius: 40}", 100, "sphere");
  std::printf("measured: reactions %.4f + %.4f kN, skin crush %.4f mm, centre at y = %.3f\n", p.r1,
              p.r2, p.crush, p.y);
  EXPECT_NEAR(p.r1 + p.r2, 5, 0.005 * 5);
  EXPECT_NEAR(p.y, 100, 3);
  EXPECT_NEAR(p.r1, 5 * (300 - p.y) / 600, 0.005 * 5.0 / 3);
  EXPECT_NEAR(p.r2, 5 * (300 + p.y) / 600, 0.005 * 10.0 / 3);
  EXPECT_NEAR(p.crush, 0.5, 0.5);  // overshoots on the way
  EXPECT_LT(p.worst, 0.01);
}

TEST(BodyContact, BoxPushingIntoACrossMemberSharesTheLoadAlongIt) {
  // An engine's 80 mm wide box face pressing the beam at its middle loads the length it
  // presses, symmetrically: each support carries 2.5 kN and the box does not turn.
  const Pushed p =
      push_cross_member("box: {centre: [55, 0, 0], half_sizes: [40, 40, 40]}", 0, "box_beam");
  std::printf("measured: box on cross member reactions %.4f + %.4f kN, turn %.2e\n", p.r1, p.r2,
              p.turn);
  EXPECT_NEAR(p.r1, 2.5, 0.005 * 2.5);
  EXPECT_NEAR(p.r2, 2.5, 0.005 * 2.5);
  EXPECT_LT(p.turn, 1e-6);
  EXPECT_LT(p.worst, 0.01);
}

TEST(BodyContact, BoxIntoABarrierCrushesItOverItsShadow) {
  // A 200 kg engine with a 300 x 300 mm front face at 10 m/s into a 1 MPa block (E 100 MPa,
  // 500 mm): 90 kN over its shadow, so 10 kJ stop it 111.1 + 2.5 mm in.
  const auto m = testing::model_from(
      "nodes: {1: [190, 0, 0], 2: [210, 0, 0]}\n"
      "rigid_bodies:\n"
      "  - {name: engine, nodes: [1, 2], mass: 200 kg, inertia: [1e7, 1e7, 1e7],\n"
      "     contact: {box: {centre: [200, 0, 0], half_sizes: [200, 150, 150]},\n"
      "               crush: [[0, 0], [1 mm, 500 kN]]}}\n"
      "initial_velocity: [{nodes: all, velocity: [-10 m/s, 0, 0]}]\n"
      "barriers:\n"
      "  - {name: odb, point: [0, 0, 0], normal: [1, 0, 0], up: [0, 0, 1], width: 1000,\n"
      "     height: 600, depth: 500, plateau_stress: 1 MPa, modulus: 100 MPa,\n"
      "     densification_strain: 0.8}\n"
      "control: {end_time: 30, max_dt: 0.002}\n",
      "skin_barrier");
  Simulation sim(m);
  const double worst = testing::run_to(sim, 30);
  const auto& r = sim.barriers()[0].record();
  std::printf("measured: engine into barrier crush %.3f mm, peak %.4f kN\n", r.max_crush, r.peak);
  EXPECT_NEAR(r.peak, 90, 1e-6);
  EXPECT_NEAR(r.max_crush, 1e4 / 90 + 2.5, 0.01 * 113.6);
  EXPECT_LT(worst, 0.01);
}

// A 100 mm bar of 2 x 2 mm (nodes of 1.57 g) moving at 1 m/s towards a heavy body's sphere
// with a 100 kN/mm skin, 18.6 mm away: on one of the bar's nodes the skin's stiffness alone
// would allow only 2 / sqrt(k / m) = 0.0079 ms, where the bar's own step is its axial transit
// L / c = 0.0193 ms. Far from the sphere the skin must leave the step as it is without it (to
// the body's own k (1/M + r^2/I), 1e-6 of it here); within 10 mm it must have shortened it to
// dt_scale x 2 / sqrt((2 / dt)^2 + k / m) at most before the bar can touch.
// The same model turned as a whole steps and crushes as it does upright: which member nodes are
// near a skin (whose masses set the contact's share of the step) is decided in the box's own
// axes. A review found a 50 kg box flying into a clamped tube, turned 30 degrees about [1, 1, 1],
// stepping at 0.030291 against 0.031245 ms from the start (by bounding boxes along the global
// axes, which grow as the box turns), and 826 against 876 J into the skin.
TEST(BodyContact, AModelTurnedAsAWholeStepsAndCrushesAsItDoesUpright) {
  using Mat3 = Eigen::Matrix3d;
  using Vec3 = Eigen::Vector3d;
  auto model = [](const Mat3& R) {
    auto v = [&R](double x, double y, double z) {
      const Vec3 u = R * Vec3(x, y, z);
      return fmt::format("[{:.17g}, {:.17g}, {:.17g}]", u.x(), u.y(), u.z());
    };
    // Inertia about the body's centre, kg*mm^2, its tensor turned: T' = R T R^T (the model's
    // off-diagonal components are the tensor's).
    const Mat3 T = R * Vec3(1e6, 2e6, 1.5e6).asDiagonal() * R.transpose();
    return fmt::format(
        "materials: {{steel: {{E: 210 GPa, nu: 0.3, density: 7850 kg/m^3, yield: 250 MPa}}}}\n"
        "sections: {{tube: {{shape: rectangle, width: 40, height: 60, thickness: 1.5, material: "
        "steel}}}}\n"
        "nodes: {{1: {}, 2: {}, 3: {}}}\n"
        "members: [{{nodes: [1, 2], type: superbeam, section: tube, orientation: {}, elements: "
        "4}}]\n"
        "fixed: [{{nodes: [1, 2], dofs: all}}]\n"
        "rigid_bodies: [{{name: block, nodes: [3], mass: 50 kg, inertia: [{:.17g}, {:.17g}, "
        "{:.17g}, {:.17g}, {:.17g}, {:.17g}], contact: {{box: {{centre: {}, half_sizes: [200, 100, "
        "50], axes: [{}, {}]}}, crush: [[0, 0], [10, 20], [100, 60]], stiffness: 100}}}}]\n"
        "initial_velocity: [{{nodes: [3], velocity: {}}}]\n"
        "control: {{end_time: 30}}\n",
        v(0, -400, 0), v(0, 400, 0), v(300, 0, 0), v(0, 0, 1), T(0, 0), T(1, 1), T(2, 2), T(0, 1),
        T(1, 2), T(2, 0), v(300, 30, 5), v(1, 0, 0), v(0, 1, 0), v(-10, 0, 0));
  };
  const Mat3 turned = Eigen::AngleAxisd(std::numbers::pi / 6, Vec3(1, 1, 1).normalized()).matrix();
  Simulation upright(testing::model_from(model(Mat3::Identity()), "upright"));
  Simulation other(testing::model_from(model(turned), "turned"));
  const double dt_upright = upright.dt(), dt_turned = other.dt();
  testing::run_to(upright, 30);
  testing::run_to(other, 30);
  const double wall_upright = upright.energies().wall, wall_turned = other.energies().wall;
  std::printf("measured: step %.9f / %.9f ms, %ld / %ld steps, skin %.6f / %.6f J\n", dt_upright,
              dt_turned, upright.steps(), other.steps(), wall_upright, wall_turned);
  EXPECT_NEAR(dt_turned / dt_upright, 1.0, 1e-12);
  EXPECT_EQ(other.steps(), upright.steps());
  EXPECT_GT(wall_upright, 100);  // the box did crush its skin on the tube
  EXPECT_NEAR(wall_turned / wall_upright, 1.0, 1e-6);
}

TEST(BodyContact, ALightNodeShortensTheStepOnlyWhenItComesNear) {
  auto model = [](bool skin, const char* speed = "-1 m/s") {
    return testing::model_from(
        std::string("materials: {steel: {E: 210 GPa, nu: 0.3, density: 7850 kg/m^3, yield: 250 "
                    "MPa}}\n"
                    "sections: {bar: {shape: solid_rectangle, width: 2, height: 2, material: "
                    "steel}}\n"
                    "nodes: {1: [0, 0, 0], 2: [100, 0, 0], 10: [-60, 0, 0], 11: [-70, 0, 0]}\n"
                    "elements: [{type: beam, nodes: [1, 2], section: bar, plastic: false}]\n"
                    "rigid_bodies:\n"
                    "  - {name: engine, nodes: [10, 11], mass: 10000 kg, inertia: [1e9, 1e9, "
                    "1e9]") +
            (skin ? ", contact: {sphere: {centre: [-60, 0, 0], radius: 40}, crush: [[0, 0], "
                    "[10 mm, 100 kN]], stiffness: 100 kN/mm}"
                  : "") +
            "}\n"
            "initial_velocity: [{nodes: [1, 2], velocity: [" +
            speed +
            ", 0, 0]}]\n"
            "control: {end_time: 15 ms, rotational_mass_scaling: true}\n",
        skin ? "skin_near" : "skin_none");
  };
  const double dt_alone = Simulation(model(false)).dt();
  Simulation sim(model(true));
  const double dt0 = sim.dt();
  EXPECT_NEAR(dt0 / dt_alone, 1.0, 1e-5);
  const double k = 100, m_node = 7.85e-6 * 4 * 100 / 2;
  while (sim.time() < 5 - 1e-9) sim.step();  // 13.6 mm away
  EXPECT_EQ(sim.dt(), dt0);
  while (sim.time() < 12 - 1e-9) sim.step();  // 6.6 mm away
  EXPECT_LE(sim.dt(), 0.9 * 2 / std::sqrt(std::pow(2 / (dt_alone / 0.9), 2) + k / m_node));
  EXPECT_EQ(sim.body_skins()[0].record.peak, 0.0);  // not touched yet
  // At 1000 m/s the bar covers 17 mm a step, more than the 10 mm margin: four steps of its
  // approach count instead, so the skin bounds the step from the start.
  const Simulation fast(model(true, "-1000 m/s"));
  EXPECT_LE(fast.dt(), 0.9 * 2 / std::sqrt(std::pow(2 / (dt_alone / 0.9), 2) + k / m_node));
}

TEST(BodyContact, ASkinBetweenABodyAndALightNodeStepsOnBothMasses) {
  // A 1 kg sphere pushed by 1 kN onto a free 1 kg node held by a 1 kN/mm spring: the skin
  // (10 kN/mm) is a spring between two free masses, omega^2 = k (1/M + r^2/I + 1/m), r the
  // sphere's 50 mm arm on I = 1e6 kg mm^2: 20.025 /ms^2, with the structure's own frequency
  // added (Weyl). Stepped on either mass alone (omega^2 = 10), the run gave back 3.5 J more
  // than the skin took and the body ended behind its start. Statics: the series stiffness
  // 1 / (1/10 + 1/1) puts the body 1.1 mm in, swinging between 0 and 2.2 mm undamped.
  auto model = [](bool skin) {
    return testing::model_from(
        std::string(
            "materials: {soft: {E: 0.001 GPa, nu: 0.3, density: 1 kg/m^3, yield: 0.5 MPa}}\n"
            "sections: {rod: {shape: solid_circle, diameter: 10, material: soft}}\n"
            "nodes: {1: [0, 0, 0], 2: [0, 1000, 0], 3: [-55, 0, 0], 4: [100, 0, 0]}\n"
            "elements:\n"
            "  - {id: 1, type: beam, nodes: [1, 2], section: rod, plastic: false}\n"
            "  - {id: 2, type: mass, node: 1, mass: 1 kg, inertia: [1e6, 1e6, 1e6]}\n"
            "  - {id: 3, type: mass, node: 2, mass: 1 kg, inertia: [1e6, 1e6, 1e6]}\n"
            "  - {id: 4, type: spring, nodes: [1, 4], direction: [1, 0, 0], stiffness: 1 "
            "kN/mm}\n"
            "rigid_bodies:\n"
            "  - {name: blob, nodes: [3], mass: 1 kg, inertia: [1e6, 1e6, 1e6]") +
            (skin ? ", contact: {sphere: {centre: [-55, 0, 0], radius: 50}, crush: [[0, 0], "
                    "[100 mm, 1000 kN]]}"
                  : "") +
            "}\n"
            "fixed: [{nodes: [2, 4], dofs: all}, {nodes: [1], dofs: [y, z, rx, ry, rz]}]\n"
            "loads: [{nodes: [3], force: [1 kN, 0, 0]}]\n"
            "control: {end_time: 20 ms}\n",
        skin ? "skin_pair" : "skin_pair_alone");
  };
  const double dt_alone = Simulation(model(false)).dt();
  Simulation sim(model(true));
  const double k = 10, omega2 = k * (1.0 / 1 + 50.0 * 50 / 1e6 + 1.0 / 1);
  double least_wall = 0, deepest = 0, dt_largest = 0;
  while (sim.time() < 20) {
    sim.compute();
    least_wall = std::min(least_wall, sim.energies().wall);
    deepest = std::max(deepest, sim.nodes().x[sim.rigid_body_node(0)].x() + 55);
    dt_largest = std::max(dt_largest, sim.dt());
    sim.advance();
  }
  std::printf("measured: dt %.4f ms, least skin energy %.3e J, deepest %.4f mm\n", dt_largest,
              least_wall, deepest);
  // (to 1e-4: the body's mass and inertia also hold its node's own share)
  EXPECT_LE(dt_largest,
            (1 + 1e-4) * 0.9 * 2 / std::sqrt(std::pow(2 / (dt_alone / 0.9), 2) + omega2));
  EXPECT_GE(least_wall, -1e-6);  // the skin never gives back more than it took
  EXPECT_LT(deepest, 2.2 * 1.02);
  EXPECT_GT(deepest, 2.2 * 0.9);
}

TEST(BodyContact, ABoxThatWentPastAFiniteWallsEdgeIsBesideItNotOnIt) {
  // A 100 kg box moving at (-5, -5) m/s starts beside a 200 x 1000 mm wall (its corners at
  // y = 280-320, the wall's edge at y = 100) and 30 mm in front of its plane: by the time its
  // corners come in front of the rectangle (t = 36 ms) they are 150 mm behind the plane. It went
  // round the edge: nothing stops it. Before, the wall grabbed it there (580 N s, 1.2 kJ).
  const auto m = testing::model_from(
      "nodes: {1: [30, 300, 0]}\n"
      "rigid_bodies:\n"
      "  - {name: engine, nodes: [1], mass: 100 kg, inertia: [1e6, 1e6, 1e6],\n"
      "     contact: {box: {centre: [30, 300, 0], half_sizes: [20, 20, 20]},\n"
      "               crush: [[0, 0], [1 mm, 50 kN], [100 mm, 50 kN]]}}\n"
      "initial_velocity: [{nodes: [1], velocity: [-5 m/s, -5 m/s, 0]}]\n"
      "walls: [{name: block, point: [0, 0, 0], normal: [1, 0, 0], size: [200, 1000], up: [0, 0, "
      "1]}]\n"
      "control: {end_time: 60, max_dt: 0.01}\n",
      "skin_beside");
  Simulation sim(m);
  testing::run_to(sim, 60);
  const solver::Vec3 v = sim.velocity(sim.rigid_body_node(0));
  EXPECT_EQ(sim.walls()[0].impulse, 0.0);
  EXPECT_NEAR(v.x(), -5, 1e-9);
  EXPECT_NEAR(v.y(), -5, 1e-9);
  EXPECT_EQ(sim.body_skins()[0].record.peak, 0.0);
}

TEST(BodyContact, ABoxOverhangingAFiniteWallsEdgeRestsOnItWhereItLiesOverIt) {
  // A 100 kg box 200 x 200 x 100 mm lands at 0.5 m/s, under gravity, on a 200 x 200 mm table,
  // overhanging its edge by 50 mm (it spans x = -50 ... 150, the table -100 ... 100) with its
  // centre of mass over the table (x = 50). The face presses the table over x = -50 ... 100:
  // landing flat, the skin's 50 kN/mm takes the 12.5 + 1 J in sqrt(2 x 13.5 / 50) = 0.73 mm.
  // With the two corners in front of the rectangle as its only points, the box tipped about
  // them, its face went through the table's edge unopposed, and it sank 51 mm until its node
  // landed on the table (364 kN), then turned on through it. Left (docs/derivations.md §16): the
  // force, the curve at the deepest point, acts at the points' penetration-weighted middle, so
  // a box rocking between the edge and its corners makes energy: it bounces to 21 mm where it
  // would stay on the table (the wall's energy -9 J of the 13.5 J).
  const auto m = testing::model_from(
      "nodes: {1: [50, 0, 51]}\n"
      "gravity: [0, 0, -9.81 m/s^2]\n"
      "rigid_bodies:\n"
      "  - {name: crate, nodes: [1], mass: 100 kg, inertia: [4e5, 4e5, 6e5],\n"
      "     contact: {box: {centre: [50, 0, 51], half_sizes: [100, 100, 50]},\n"
      "               crush: [[0, 0], [1 mm, 50 kN], [200 mm, 50 kN]]}}\n"
      "initial_velocity: [{nodes: [1], velocity: [0, 0, -0.5 m/s]}]\n"
      "walls: [{name: table, point: [0, 0, 0], normal: [0, 0, 1], size: [200, 200], up: [0, 1, "
      "0]}]\n"
      "control: {end_time: 150 ms}\n",
      "skin_overhang");
  Simulation sim(m);
  double lowest = 1e9;
  while (sim.time() < 150) {
    sim.step();
    lowest = std::min(lowest, sim.nodes().x[sim.rigid_body_node(0)].z());
  }
  std::printf("measured: deepest skin crush %.3f mm, lowest centre %.2f mm\n",
              sim.body_skins()[0].record.max_crush, lowest);
  EXPECT_LT(sim.body_skins()[0].record.max_crush, 1.2 * std::sqrt(2 * 13.5 / 50));
  // The face never goes through: the centre stays about a half height up (it sank to the
  // table's plane before), less the crush and the rocking's tilt.
  EXPECT_GT(lowest, 45);
  EXPECT_LT(std::abs(sim.rigid_body_rotation(0).y()), 0.1);
}

TEST(BodyContact, ABoxSlidingOnAFloorWithFrictionStopsWhereCoulombSays) {
  // A 100 kg box resting on its skin on a floor with friction 0.3, under gravity, sliding at
  // 2 m/s: it slows at mu g = 2.942 m/s^2 and stops after v^2 / (2 mu g) = 679.8 mm, in
  // v / (mu g) = 679.8 ms, the 200 J it had going to friction. Its skin carries the weight
  // (0.98 kN, 0.02 mm in) with a small elastic bounce, so the normal force is m g on average.
  // The friction at its bottom face pitches it forward (its inertia that of a 400 x 400 x 100 mm
  // solid box): the skin's force then moves towards the front edge with the penetration and
  // holds it (at the deepest corners alone the force jumped there at the first tilt, and the
  // box rocked and bounced, stopping 6 % late).
  const auto m = testing::model_from(
      "nodes: {1: [0, 0, 50]}\n"
      "gravity: [0, 0, -9.80665 m/s^2]\n"
      "rigid_bodies:\n"
      "  - {name: crate, nodes: [1], mass: 100 kg, inertia: [1.417e6, 1.417e6, 2.667e6],\n"
      "     contact: {box: {centre: [0, 0, 50], half_sizes: [200, 200, 50]},\n"
      "               crush: [[0, 0], [1 mm, 50 kN], [100 mm, 50 kN]]}}\n"
      "initial_velocity: [{nodes: [1], velocity: [2 m/s, 0, 0]}]\n"
      "walls: [{name: floor, point: [0, 0, 0], normal: [0, 0, 1], friction: 0.3}]\n"
      "control: {end_time: 800 ms}\n",
      "skin_friction");
  Simulation sim(m);
  double worst = 0, stop_time = -1;
  while (sim.time() < 800) {
    sim.compute();
    worst = std::max(worst, sim.energies().balance_error);
    if (stop_time < 0 && sim.velocity(sim.rigid_body_node(0)).x() <= 0) stop_time = sim.time();
    sim.advance();
  }
  sim.compute();
  const double travel = sim.displacement(sim.rigid_body_node(0)).x();
  const double mu_g = 0.3 * 9.80665e-3;  // mm/ms^2
  std::printf("measured: travel %.2f mm, stop %.1f ms, friction %.2f J, turn %.3g rad\n", travel,
              stop_time, sim.energies().friction, sim.rigid_body_rotation(0).norm());
  EXPECT_NEAR(travel, 4 / (2 * mu_g), 0.02 * 4 / (2 * mu_g));
  EXPECT_NEAR(stop_time, 2 / mu_g, 0.03 * 2 / mu_g);  // it bounces a little on its skin
  EXPECT_NEAR(sim.energies().friction, 200, 0.02 * 200);
  EXPECT_NEAR(sim.velocity(sim.rigid_body_node(0)).x(), 0, 0.05);
  EXPECT_LT(sim.rigid_body_rotation(0).norm(), 0.01);
  EXPECT_LT(worst, 0.01);
}

// Moves rigid body 0 by dx along x with the velocity that covers it in a step (a point comes
// into a skin no deeper than the skin and it can close in within a step), after a first step
// at rest if none was taken.
void move_body_along_x(Simulation& sim, double dx) {
  if (sim.steps() == 0) {
    sim.compute();
    sim.advance();
  }
  const std::size_t k = sim.rigid_body_node(0);
  sim.nodes().x[k].x() += dx;
  sim.nodes().v[k].x() = dx / sim.dt();
}

// The box's face (y = -10 to 70) pressing the straight 600 mm bar along y of `members` (nodes
// 1 and 2 at its ends, 3 at y = 0) 0.2 mm deep: built 1 mm clear (a member starting inside a
// skin is refused), then moved in, in one step, with the speed that takes it there. Returns
// the total force on the bar along x and the y where it acts.
std::pair<double, double> bar_pressed_by_a_box(const std::string& members,
                                               const std::string& name) {
  const auto m = testing::model_from(
      kSteelBar20 +
          "nodes: {1: [0, -300, 0], 2: [0, 300, 0], 3: [0, 0, 0], 10: [41, 30, 0], 11: [61, 30, "
          "0]}\n" +
          members +
          "rigid_bodies:\n"
          "  - {name: engine, nodes: [10, 11], mass: 20 kg, inertia: [1e5, 1e5, 1e5],\n"
          "     contact: {box: {centre: [51, 30, 0], half_sizes: [40, 40, 40]}, crush: [[0, "
          "0], [10 mm, 100 kN]]}}\n"
          "control: {end_time: 1}\n",
      name);
  Simulation sim(m);
  move_body_along_x(sim, -1.2);
  sim.compute();
  double total = 0, moment = 0;
  for (std::size_t i = 0; i < sim.nodes().size(); ++i) {
    if (i == sim.rigid_body_node(0)) continue;
    total += sim.nodes().f[i].x();
    moment += sim.nodes().f[i].x() * sim.nodes().x[i].y();
  }
  return {total, moment / total};
}

TEST(BodyContact, AMembersShareOfABoxsForceDoesNotDependOnItsElements) {
  // The member's force, the crush curve at 0.2 mm (2 kN), lands on the beam's nodes with its
  // resultant under the box's centre, y = 30, whether the member is 2, 3 or 6 elements. The
  // samples fall every 20 mm from the member's end in all three (half the box's half size),
  // six of them pressed, at y = -20 ... 80; what differs is the nodes between elements: at
  // y = 0 for 2 and 6 elements, none pressed for 3. Each sample stands for its piece of the
  // member, half a piece at an element's end; a node between two elements, sampled by both,
  // counted twice before and pulled the resultant to y = 25.7.
  for (int n : {2, 3, 6}) {
    const auto [total, at] = bar_pressed_by_a_box(
        "members: [{id: 1, nodes: [1, 2], type: beam, section: bar, elements: " +
            std::to_string(n) + ", plastic: false}]\n",
        "share_" + std::to_string(n));
    const double penetration = 10 - 9.8;  // the section's face past the box's
    std::printf("measured: %d elements: %.4f kN at y = %.4f mm\n", n, total, at);
    EXPECT_NEAR(total, -10 * penetration, 1e-9);
    EXPECT_NEAR(at, 30, 1e-9);
  }
}

TEST(BodyContact, AStraightLineOfTwoMembersIsOneContactAsOneMemberIs) {
  // The same bar as two members meeting at y = 0 under the box (a cross member modelled in two
  // halves): one contact, the curve at the line's deepest point (2 kN), with its resultant
  // under the box's centre, y = 30, as for one member. As two contacts, each took the whole
  // curve at its own deepest point: 4 kN, the face twice as stiff.
  const auto [total, at] = bar_pressed_by_a_box(
      "members:\n"
      "  - {id: 1, nodes: [1, 3], type: beam, section: bar, elements: 3, plastic: false}\n"
      "  - {id: 2, nodes: [3, 2], type: beam, section: bar, elements: 3, plastic: false}\n",
      "line_of_two");
  std::printf("measured: two members: %.4f kN at y = %.4f mm\n", total, at);
  EXPECT_NEAR(total, -10 * (10 - 9.8), 1e-9);
  EXPECT_NEAR(at, 30, 1e-9);
}

TEST(BodyContact, AMemberIsThePrismOfItsSectionWithFlatEnds) {
  // A 20 x 20 mm bar whose centre line is 45 mm from the centre of a box of half size 40:
  // lying across the box's x face, its side is 40 + 10 - 45 = 5 mm into the face (the crush
  // curve there: 50 kN); pointing at it, its end is a flat section 5 mm in front of the face
  // and does not touch. A sphere of the outline's radius (10 sqrt 2) swept along the bar gave
  // it 9.1 mm and 91.4 kN across, and its end a cap 9.1 mm into the face, 91.4 kN on a bar
  // that is not there.
  struct Case {
    const char* nodes;
    double expected;  // kN, along x on the bar
  };
  for (const Case& c : {Case{"1: [45, -300, 0], 2: [45, 300, 0]", 50.0},
                        Case{"1: [45, 0, 0], 2: [645, 0, 0]", 0.0}}) {
    const auto m = testing::model_from(
        kSteelBar20 + std::string("nodes: {") + c.nodes +
            ", 10: [-16, 0, 0], 11: [4, 0, 0]}\n"
            "members: [{id: 1, nodes: [1, 2], type: beam, section: bar, elements: 4, plastic: "
            "false}]\n"
            "rigid_bodies:\n"
            "  - {name: engine, nodes: [10, 11], mass: 20 kg, inertia: [1e5, 1e5, 1e5],\n"
            "     contact: {box: {centre: [-6, 0, 0], half_sizes: [40, 40, 40]}, crush: [[0, 0], "
            "[10 mm, 100 kN]]}}\n"
            "control: {end_time: 1}\n",
        "flat_end");
    // Built 1 mm clear of the bar across (a member starting inside a skin is refused), then
    // moved 6 mm in, 0.01 mm a pass as a run would (its points come in through the face).
    Simulation sim(m);
    for (int pass = 0; pass < 600; ++pass) {
      move_body_along_x(sim, 0.01);
      sim.compute();
    }
    double on_bar = 0;
    for (std::size_t i = 0; i < sim.nodes().size(); ++i)
      if (i != sim.rigid_body_node(0)) on_bar += sim.nodes().f[i].x();
    std::printf("measured: bar %s: %.4f kN\n", c.nodes, on_bar);
    EXPECT_NEAR(on_bar, c.expected, 1e-9);
  }
}

TEST(BodyContact, AMemberDeepInABoxIsPushedOutThroughTheFaceItCameIn) {
  // A 1,000 kg body at 1 m/s whose box, 40 mm wide across its path (half size 20 along y),
  // meets a fixed 20 x 20 mm bar across its path: the skin (1 kN at 10 mm, 10 kN at 100 mm)
  // takes the 500 J in 5 + u + u^2 / 20 = 500, u = 90, 100 mm deep. Once the bar's centre
  // line was 20 mm into the box it was nearer the box's side faces than its front: pushed out
  // sideways from 30 mm, the skin unloaded and the body went through the bar.
  const auto m = testing::model_from(
      kSteelBar20 +
          "nodes: {1: [0, 0, -150], 2: [0, 0, 150], 10: [101, 0, 0], 11: [121, 0, 0]}\n"
          "members: [{id: 1, nodes: [1, 2], type: beam, section: bar, plastic: false}]\n"
          "fixed: [{nodes: [1, 2], dofs: [x, y, z, rx, ry, rz]}]\n"
          "rigid_bodies:\n"
          "  - {name: sled, nodes: [10, 11], mass: 1000 kg, inertia: [1e9, 1e9, 1e9],\n"
          "     contact: {box: {centre: [111, 0, 0], half_sizes: [100, 20, 200]},\n"
          "               crush: [[0, 0], [10 mm, 1 kN], [100 mm, 10 kN]]}}\n"
          "initial_velocity: [{nodes: [10, 11], velocity: [-1 m/s, 0, 0]}]\n"
          "control: {end_time: 300}\n",
      "deep_member");
  const BodyRun r = run_body(m, 300);
  std::printf("measured: deepest %.3f mm, body at x = %.2f, v = %.4f m/s, y = %.2e mm\n", r.crush,
              r.position.x(), r.velocity.x(), r.position.y());
  EXPECT_NEAR(r.crush, 100, 0.5);
  EXPECT_GT(r.velocity.x(), 0);  // rebounding, not through
  EXPECT_NEAR(r.position.y(), 0, 1e-6);
  EXPECT_LT(r.worst, 0.01);
}

TEST(BodyContact, AMemberStartingInsideASkinIsRefused) {
  // A bar whose section starts 5 mm inside a box (its centre line 45 mm from the box's centre,
  // half size 40, the section's half depth 10): refused, naming the body and the element,
  // as a skin starting behind a wall is (pushed out at once, it threw the body with energy
  // nothing supplied). 1 mm clear it is accepted.
  auto model = [](const std::string& centre) {
    return testing::model_from(
        kSteelBar20 + "nodes: {1: [45, -300, 0], 2: [45, 300, 0], 10: [" + centre +
            ", -10, 0], 11: [" + centre +
            ", 10, 0]}\n"
            "members: [{id: 1, nodes: [1, 2], type: beam, section: bar, plastic: false}]\n"
            "rigid_bodies:\n"
            "  - {name: engine, nodes: [10, 11], mass: 20 kg, inertia: [1e5, 1e5, 1e5],\n"
            "     contact: {box: {centre: [" +
            centre +
            ", 0, 0], half_sizes: [40, 40, 40]}, crush: [[0, 0], [10 mm, 100 kN]]}}\n"
            "control: {end_time: 1}\n",
        "start_inside");
  };
  try {
    Simulation sim(model("0"));
    ADD_FAILURE() << "accepted a bar starting 5 mm inside the box";
  } catch (const InputError& e) {
    const std::string what = e.what();
    std::printf("measured: %s\n", what.c_str());
    EXPECT_NE(what.find("rigid body 'engine'"), std::string::npos);
    EXPECT_NE(what.find("starts 5 mm inside"), std::string::npos);
  }
  EXPECT_NO_THROW(Simulation sim(model("-6")));
}

TEST(BodyContact, ASphereMeetingABarEndOnPressesItsFlatEnd) {
  // A 100 kg sphere (radius 40) at 1 m/s onto the end of a fixed 20 x 20 mm bar along its
  // axis, and 1 mm and 5 mm off it: the end's section takes 50 J in a skin of 10 kN/mm,
  // sqrt(2 * 50 / 10) = 3.162 mm, and gives it back (elastic). Across alone, the sphere had no
  // direction to push the bar's end and pushed it sideways, making 1.4 kJ on the axis.
  for (const char* off : {"0", "1", "5"}) {
    const auto m = testing::model_from(
        kSteelBar20 + std::string("nodes: {1: [-300, 0, 0], 2: [0, 0, 0], 10: [31, ") + off +
            ", 0], 11: [51, " + off +
            ", 0]}\n"
            "members: [{id: 1, nodes: [1, 2], type: beam, section: bar, plastic: false}]\n"
            "fixed: [{nodes: [1, 2], dofs: all}]\n"
            "rigid_bodies:\n"
            "  - {name: ball, nodes: [10, 11], mass: 100 kg, inertia: [1e9, 1e9, 1e9],\n"
            "     contact: {sphere: {centre: [41, " +
            off +
            ", 0], radius: 40}, crush: [[0, 0], [10 mm, 100 kN]]}}\n"
            "initial_velocity: [{nodes: [10, 11], velocity: [-1 m/s, 0, 0]}]\n"
            "control: {end_time: 20}\n",
        "sphere_end_on");
    const BodyRun r = run_body(m, 20);
    std::printf("measured: %s mm off: crush %.4f mm, leaves at (%.4f, %.4f) m/s\n", off, r.crush,
                r.velocity.x(), r.velocity.y());
    EXPECT_NEAR(r.crush, std::sqrt(10.0), 0.01);
    EXPECT_NEAR(r.velocity.x(), 1.0, 0.01);
    EXPECT_NEAR(r.velocity.y(), 0.0, 1e-6);
    EXPECT_LT(r.worst, 0.01);
  }
}

TEST(BodyContact, ATurningBoxOnASquareBarMakesNoEnergy) {
  // A 1,000 kg cube (half size 100) at 1 m/s, turning at 0.002 rad/ms, onto a fixed 20 x 20 mm
  // bar: as the cube turns, the bar's section reaches 10 to 14.1 mm towards its face, and the
  // force must act where the section reaches (its corner), or that change takes work with no
  // moment to pay for it: at the centre line the skin gave back 24 J more than it took (wall
  // energy -24.4 J of 513). The skin unloads as it loaded (default stiffness): the wall's
  // energy ends between 0 and what friction-free crushing can keep.
  const auto m = testing::model_from(
      kSteelBar20 +
          "nodes: {1: [0, 0, -300], 2: [0, 0, 300], 10: [106, 0, 0], 11: [116, 0, 0]}\n"
          "members: [{id: 1, nodes: [1, 2], type: beam, section: bar, plastic: false, orientation: "
          "[1, 0, 0]}]\n"
          "fixed: [{nodes: [1, 2], dofs: all}]\n"
          "rigid_bodies:\n"
          "  - {name: sled, nodes: [10, 11], mass: 1000 kg, inertia: [6666666.667, 6666666.667, "
          "6666666.667], centre: [111, 0, 0],\n"
          "     contact: {box: {centre: [111, 0, 0], half_sizes: [100, 100, 100]}, crush: [[0, 0], "
          "[10 mm, 1 kN], [100 mm, 10 kN]]}}\n"
          "initial_velocity: [{nodes: [10], velocity: [-1 m/s, 0, 0], angular: [0, 0, 0.002]}]\n"
          "control: {end_time: 300}\n",
      "turning_box");
  Simulation sim(m);
  const double worst = testing::run_to(sim, 300);
  const auto e = sim.energies();
  std::printf("measured: wall %.3f J, kinetic %.3f J of %.3f\n", e.wall, e.kinetic, e.initial);
  EXPECT_GT(e.wall, -0.5);
  EXPECT_LT(e.kinetic, e.initial + 0.5);
  EXPECT_LT(worst, 0.01);
}

TEST(BodyContact, ACrushedSkinReboundingOffAFiniteFloorLandsOnItAgain) {
  // A 100 kg box at 5 m/s, pushed down by 20 kN, crushes its skin 48.7 mm into a 2 x 2 m floor,
  // springs back off it and lands again: on a finite floor as on an infinite one, impulse for
  // impulse. Its corners stay in front of the floor's rectangle throughout, so they are on it
  // however deep; when only a skin that pressed counted as on it, the unloaded skin (48 mm in,
  // force nil) was taken for one that had gone round the edge, and the box fell through.
  auto model = [](bool finite) {
    return testing::model_from(
        std::string("nodes: {1: [0, 0, 100]}\n"
                    "rigid_bodies:\n"
                    "  - {name: b, nodes: [1], mass: 100, inertia: [1.0e6, 1.0e6, 1.0e6],\n"
                    "     contact: {box: {centre: [0, 0, 100], half_sizes: [100, 100, 100]},\n"
                    "               crush: [[0, 0], [10, 50], [200, 60]]}}\n"
                    "initial_velocity: [{nodes: [1], velocity: [0, 0, -5]}]\n"
                    "loads: [{nodes: [1], force: [0, 0, -20]}]\n"
                    "walls: [{name: floor, point: [0, 0, 0], normal: [0, 0, 1]") +
            (finite ? ", size: [2000, 2000], up: [0, 1, 0]" : "") +
            "}]\n"
            "control: {end_time: 60, max_dt: 0.01}\n",
        finite ? "rebound_finite" : "rebound_infinite");
  };
  Simulation finite(model(true)), infinite(model(false));
  testing::run_to(finite, 60);
  testing::run_to(infinite, 60);
  std::printf("measured: impulse %.4f (finite) and %.4f N s (infinite), lowest %.3f mm\n",
              finite.walls()[0].impulse, infinite.walls()[0].impulse,
              finite.body_skins()[0].record.max_crush);
  EXPECT_GT(finite.walls()[0].last_contact, 40);  // it landed again
  EXPECT_NEAR(finite.walls()[0].impulse, infinite.walls()[0].impulse,
              1e-9 * infinite.walls()[0].impulse);
  EXPECT_NEAR(finite.nodes().x[finite.rigid_body_node(0)].z(),
              infinite.nodes().x[infinite.rigid_body_node(0)].z(), 1e-9);
}

TEST(BodyContact, ANodeOfAnotherBodyCountsInTheSkinsStepWithThatBodysMass) {
  // A soft bar from a 1 kg rigid body's node to a heavy free node, 5 mm from an engine's sphere
  // whose skin unloads at 10,000 kN/mm: the skin can press the light body, a spring between the
  // two masses, omega^2 = k (1/M_engine + 1/M_light) = 10,001 /ms^2, so the step is at most
  // 0.9 x 2 / omega = 0.0180 ms whatever the rest adds. The body's node was left out (only free
  // nodes counted) and the bar's wave transit set the step, 0.068 ms.
  const auto m = testing::model_from(
      "materials: {soft: {E: 0.001 GPa, nu: 0.3, density: 1 kg/m^3, yield: 0.5 MPa}}\n"
      "sections: {bar: {shape: solid_rectangle, width: 2, height: 2, material: soft}}\n"
      "nodes: {1: [0, 0, 0], 2: [100, 0, 0], 10: [-46, 0, 0], 11: [-56, 0, 0]}\n"
      "elements:\n"
      "  - {type: beam, nodes: [1, 2], section: bar, plastic: false}\n"
      "  - {type: mass, node: 2, mass: 100 kg}\n"
      "rigid_bodies:\n"
      "  - {name: light, nodes: [1], mass: 1 kg, inertia: [1e3, 1e3, 1e3]}\n"
      "  - {name: engine, nodes: [10, 11], mass: 10000 kg, inertia: [1e9, 1e9, 1e9],\n"
      "     contact: {sphere: {centre: [-46, 0, 0], radius: 40}, crush: [[0, 0], [0.01 mm, 100 "
      "kN]], stiffness: 10000 kN/mm}}\n"
      "control: {end_time: 15 ms}\n",
      "skin_other_body");
  const Simulation sim(m);
  const double omega2 = 10000 * (1 / 10000.0 + 1 / 1.0);
  std::printf("measured: dt %.5f ms\n", sim.dt());
  EXPECT_LE(sim.dt(), (1 + 1e-6) * 0.9 * 2 / std::sqrt(omega2));
}

}  // namespace
}  // namespace macrocrash
