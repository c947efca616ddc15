// Crushable barrier (issue 11 §3, docs/derivations.md §15): the column law against hand-worked
// stress-strain points, and masses and beams driven into barriers against the stop distances,
// rebound energies, impulses and force levels worked out by hand.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "macrocrash/core/input_error.hpp"
#include "macrocrash/solver/barrier.hpp"
#include "macrocrash/solver/simulation.hpp"
#include "model_text.hpp"
#include "run_to.hpp"

namespace macrocrash {
namespace {

using solver::CrushLayer;
using solver::Simulation;
using solver::Vec3;

CrushLayer layer(double depth, double plateau, double modulus, double strain_d, double modulus_d) {
  model::BarrierLayer l;
  l.depth = depth;
  l.plateau_stress = plateau;
  l.modulus = modulus;
  l.densification_strain = strain_d;
  l.densification_modulus = modulus_d;
  return CrushLayer::of(l);
}

TEST(Barrier, ColumnFollowsElasticPlateauDensificationAndUnloadsElastically) {
  // 100 mm of 1 MPa honeycomb, E = 100 MPa, densifying at 50 % with 20 MPa: elastic to 1 mm,
  // flat to 50 mm, then 1 + 0.02 (e - 50) MPa; unloading from e at E leaves a set of e - s L / E.
  const CrushLayer l = layer(100, 1e-3, 0.1, 0.5, 0.02);
  double set = 0;
  EXPECT_NEAR(solver::crush_column(&l, 1, &set, 0.5), 0.5e-3, 1e-12);
  EXPECT_EQ(set, 0);
  EXPECT_NEAR(solver::crush_column(&l, 1, &set, 30), 1e-3, 1e-12);
  EXPECT_NEAR(set, 29, 1e-9);
  EXPECT_NEAR(solver::crush_column(&l, 1, &set, 60), 1e-3 + 0.02 * 0.1, 1e-12);  // 3 MPa
  EXPECT_NEAR(set, 60 - 3e-3 * 100 / 0.1, 1e-9);                                 // 57 mm
  EXPECT_NEAR(solver::crush_column(&l, 1, &set, 58), 1e-3, 1e-12);               // 2 mm back at E
  EXPECT_NEAR(solver::crush_column(&l, 1, &set, 56), 0, 1e-15);                  // off the column
  EXPECT_NEAR(set, 57, 1e-9);
  EXPECT_NEAR(solver::crush_column(&l, 1, &set, 59), 2e-3, 1e-12);  // reloads at E
  // Plastic work from 0 to a set of 57 mm: 1 MPa over 49 mm, then the yield rising from 1 to
  // 3 MPa over 8 mm (h = 100 (1/0.02 - 1/0.1) = 4000 mm/GPa): 0.049 + 0.016 = 0.065 GPa mm.
  EXPECT_NEAR(l.plastic_work(0, 57), 0.049 + 0.016, 1e-12);
}

TEST(Barrier, BumperInFrontStaysElasticUntilTheBlockDensifies) {
  // Bumper: 50 mm, 2 MPa, E 100 MPa, solid once densified at 80 %; block: 100 mm, 1 MPa, E 100
  // MPa, densifying at 50 % with 10 MPa. The block crushes first at 1 MPa (bumper elastic,
  // 0.5 mm); it reaches 2 MPa at a set of 49 + 0.1 * 1000 * 1.1 (h = 100 (1/0.01 - 1/0.1) = 9000
  // mm/GPa: 1 MPa more is 9 mm), then the bumper crushes at 2 MPa.
  const CrushLayer layers[2] = {layer(50, 2e-3, 0.1, 0.8, 0.1), layer(100, 1e-3, 0.1, 0.5, 0.01)};
  double sets[2] = {0, 0};
  // 30 mm: stress 1 MPa, elastic 0.5 + 1 mm, the block's set 28.5 mm.
  EXPECT_NEAR(solver::crush_column(layers, 2, sets, 30), 1e-3, 1e-12);
  EXPECT_NEAR(sets[0], 0, 1e-12);
  EXPECT_NEAR(sets[1], 28.5, 1e-9);
  // At 2 MPa the block's set is 49 + 9 = 58 mm and the elastic parts 1 + 2 mm: 61 mm; beyond,
  // the bumper crushes at 2 MPa.
  EXPECT_NEAR(solver::crush_column(layers, 2, sets, 61), 2e-3, 1e-12);
  EXPECT_NEAR(sets[1], 58, 1e-9);
  EXPECT_NEAR(solver::crush_column(layers, 2, sets, 71), 2e-3, 1e-12);
  EXPECT_NEAR(sets[0], 10, 1e-9);
  EXPECT_NEAR(sets[1], 58, 1e-9);
}

// A 10 kg mass at 10 m/s with a 100 x 100 mm footprint into a 1 MPa barrier (E 100 MPa, 500 mm
// deep) whose face is the plane x = 0 (normal +x, up z).
std::string mass_into_barrier(const std::string& barrier_extra, double y = 0,
                              const std::string& speed = "10 m/s", double depth = 500) {
  return "nodes: {1: [0, " + std::to_string(y) +
         ", 0]}\n"
         "elements: [{type: mass, node: 1, mass: 10 kg}]\n"
         "initial_velocity: [{nodes: [1], velocity: [-" +
         speed +
         ", 0, 0]}]\n"
         "barriers:\n"
         "  - {name: odb, point: [0, 0, 0], normal: [1, 0, 0], up: [0, 0, 1], width: 1000 mm,\n"
         "     height: 600 mm, depth: " +
         std::to_string(depth) +
         " mm, plateau_stress: 1 MPa, modulus: 100 MPa,\n"
         "     densification_strain: 0.8, footprints: [{nodes: [1], width: 100, height: 100}]" +
         barrier_extra +
         "}\n"
         "control: {end_time: 30, max_dt: 0.002}\n";
}

// A 200 mm tube of 40 x 30 x 1.5 mm steel along x in four beams, its front end at the origin and
// 5 kg at its back.
const std::string kTubeAlongX =
    "materials: {steel: {E: 210 GPa, nu: 0.3, density: 7850 kg/m^3, yield: 250 MPa}}\n"
    "sections: {tube: {shape: rectangle, width: 40, height: 30, thickness: 1.5, material: "
    "steel}}\n"
    "nodes: {1: [0, 0, 0], 2: [200, 0, 0]}\n"
    "members: [{id: 1, nodes: [1, 2], type: beam, section: tube, elements: 4}]\n"
    "elements: [{type: mass, node: 2, mass: 5 kg}]\n";

// That tube at 5 m/s end on into a 100 x 100 mm block 500 mm deep of `plateau` (E 100 MPa,
// densifying at 80 %) in cells of `cells` mm, run to `end_time` ms.
std::string tube_into_block(const std::string& plateau, const std::string& cells,
                            const std::string& end_time) {
  return kTubeAlongX +
         "initial_velocity: [{nodes: all, velocity: [-5 m/s, 0, 0]}]\n"
         "barriers:\n"
         "  - {name: block, point: [0, 0, 0], normal: [1, 0, 0], up: [0, 0, 1], width: 100,\n"
         "     height: 100, depth: 500, plateau_stress: " +
         plateau +
         ", modulus: 100 MPa,\n"
         "     densification_strain: 0.8, cell_size: " +
         cells + "}\n" + "control: {end_time: " + end_time + "}\n";
}

struct Impact {
  double max_crush = 0, peak = 0, impulse = 0, worst = 0, final_velocity = 0, barrier_energy = 0;
  double initial = 0, kinetic = 0;
};

Impact run(const model::Model& m, double end) {
  Simulation sim(m);
  Impact r;
  while (sim.time() < end) {
    sim.compute();
    r.worst = std::max(r.worst, sim.energies().balance_error);
    r.max_crush = std::max(r.max_crush, -sim.nodes().x[0].x());
    sim.advance();
  }
  sim.compute();
  const auto e = sim.energies();
  r.worst = std::max(r.worst, e.balance_error);
  r.peak = sim.barriers()[0].record().peak;
  r.impulse = sim.barriers()[0].record().impulse;
  r.final_velocity = sim.velocity(0).x();
  r.barrier_energy = e.barrier;
  r.initial = e.initial;
  r.kinetic = e.kinetic;
  return r;
}

TEST(Barrier, MassStopsAtTheCrushDistanceAndReboundsWithTheElasticEnergy) {
  // 500 J on 10 kN (1 MPa over 100 x 100 mm): 50 mm of plateau plus half the elastic 5 mm
  // (s L / E): it stops 52.5 mm in. It leaves with the elastic energy 1/2 * 10 kN * 5 mm = 25 J,
  // 2.2361 m/s; the impulse is 10 kg * (10 + 2.2361) m/s = 122.36 N s, the momentum change.
  const Impact r = run(testing::model_from(mass_into_barrier(""), "barrier_mass"), 30);
  std::printf(
      "measured: crush %.4f mm, peak %.4f kN, rebound %.5f m/s, impulse %.4f N s, "
      "barrier %.3f J, balance %.2e\n",
      r.max_crush, r.peak, r.final_velocity, r.impulse, r.barrier_energy, r.worst);
  EXPECT_NEAR(r.max_crush, 52.5, 0.01 * 52.5);
  EXPECT_NEAR(r.peak, 10, 1e-9);
  EXPECT_NEAR(r.final_velocity, std::sqrt(5.0), 0.01 * std::sqrt(5.0));
  EXPECT_NEAR(0.5 * 10 * r.final_velocity * r.final_velocity, 25, 0.25);  // J: rebound = elastic
  EXPECT_NEAR(r.impulse, 122.36, 0.01 * 122.36);
  EXPECT_NEAR(r.impulse, 10 * (10 + r.final_velocity), 1e-3 * 122.36);  // momentum change
  EXPECT_NEAR(r.barrier_energy, 475, 0.01 * 475);  // what the rebound did not take back
  EXPECT_LT(r.worst, 0.01);
}

TEST(Barrier, WhatCrushesThroughTheBlockStopsAtItsBacking) {
  // The mass at 20 m/s (2000 J) into a block only 30 mm deep: its plateau (10 kN to the
  // densified set 30 * (0.8 - 0.01) = 23.7 mm) and the densified block, solid at 100 MPa, take
  // some 900 J before the mass is 30 mm in, at the block's back. There the rigid block the
  // barrier stands on stops it: it never goes deeper, and the backing's impulse and the
  // barrier's add up to the mass's momentum change. With `backing: false` it goes on through.
  for (const bool backing : {true, false}) {
    const auto m = testing::model_from(
        mass_into_barrier(backing ? "" : ", backing: false", 0, "20 m/s", 30), "barrier_back");
    Simulation sim(m);
    double deepest = 0, worst = 0;
    while (sim.time() < 10) {
      sim.compute();
      worst = std::max(worst, sim.energies().balance_error);
      deepest = std::max(deepest, -sim.nodes().x[0].x());
      sim.advance();
    }
    sim.compute();
    const double v_end = sim.velocity(0).x();  // m/s, positive: leaving
    const double impulse =
        sim.barriers()[0].record().impulse + (backing ? sim.walls()[0].impulse : 0.0);
    std::printf(
        "measured: %s backing: deepest %.4f mm, end velocity %.4f m/s, impulses %.4f N s "
        "(momentum change %.4f), balance %.2e\n",
        backing ? "with" : "without", deepest, v_end, impulse, 10 * (20 + v_end), worst);
    if (backing) {
      ASSERT_EQ(sim.walls().size(), 1u);
      EXPECT_EQ(sim.walls()[0].name, "odb_backing");
      EXPECT_LE(deepest, 30 + 1e-6);
      EXPECT_GT(sim.walls()[0].impulse, 0);
      EXPECT_NEAR(impulse, 10 * (20 + v_end), 1e-3 * 200);
      EXPECT_LT(worst, 0.01);
    } else {
      EXPECT_TRUE(sim.walls().empty());
      EXPECT_GT(deepest, 30.5);
    }
  }
}

TEST(Barrier, ItsBackingIsASolidBlockThatHoldsWhatComesAtItsSides) {
  // The rigid block the barrier stands on is solid: a 10 kg mass that went by beside the 1000 mm
  // wide face (y = 600) and is 100 mm behind its back (x = -130) when it turns in at 5 m/s
  // across stops on the block's side y = 500 and slides on at its 2 m/s along -x; its 125 J
  // across go to the wall, its footprint (gone past the back beside the block) presses no
  // honeycomb. Before, it went into the block.
  const auto m = testing::model_from(
      "nodes: {1: [-130, 600, 0]}\n"
      "elements: [{type: mass, node: 1, mass: 10 kg}]\n"
      "initial_velocity: [{nodes: [1], velocity: [-2 m/s, -5 m/s, 0]}]\n"
      "barriers:\n"
      "  - {name: odb, point: [0, 0, 0], normal: [1, 0, 0], up: [0, 0, 1], width: 1000 mm,\n"
      "     height: 600 mm, depth: 30 mm, plateau_stress: 1 MPa, modulus: 100 MPa,\n"
      "     densification_strain: 0.8, footprints: [{nodes: [1], width: 100, height: 100}]}\n"
      "control: {end_time: 60, max_dt: 0.002}\n",
      "barrier_backing_side");
  Simulation sim(m);
  const double worst = testing::run_to(sim, 60);
  std::printf(
      "measured: beside the backing: y = %.9f mm, v = (%.6f, %.6f) m/s, wall %.6f J, "
      "barrier %.6f J\n",
      sim.nodes().x[0].y(), sim.velocity(0).x(), sim.velocity(0).y(), sim.energies().wall,
      sim.barriers()[0].record().energy);
  EXPECT_NEAR(sim.nodes().x[0].y(), 500.0, 1e-9);
  EXPECT_NEAR(sim.velocity(0).x(), -2.0, 1e-9);
  EXPECT_NEAR(sim.velocity(0).y(), 0.0, 1e-9);
  EXPECT_NEAR(sim.energies().wall, 125.0, 1e-6);
  EXPECT_EQ(sim.barriers()[0].record().peak, 0.0);
  EXPECT_LT(worst, 1e-9);
}

TEST(Barrier, ANodeStartingBesideItWithItsFootprintOverTheFaceIsRefused) {
  // Beside the 1000 mm face (y = 525) and 20 mm behind it, its 100 x 100 mm footprint a quarter
  // over the face: the honeycomb would press 2,500 mm^2 at once from nothing (a review's mass
  // beside a 30 mm block took 113 kN at its first step and stopped the run). Refused; 1 mm in
  // front of the face it is accepted.
  for (const bool behind : {true, false}) {
    const std::string text =
        "nodes: {1: [" + std::string(behind ? "-20" : "1") +
        ", 525, 0]}\n"
        "elements: [{type: mass, node: 1, mass: 10 kg}]\n"
        "barriers:\n"
        "  - {name: odb, point: [0, 0, 0], normal: [1, 0, 0], up: [0, 0, 1], width: 1000 mm,\n"
        "     height: 600 mm, depth: 450 mm, plateau_stress: 1 MPa, modulus: 100 MPa,\n"
        "     densification_strain: 0.8, footprints: [{nodes: [1], width: 100, height: 100}]}\n"
        "control: {end_time: 1}\n";
    const auto m = testing::model_from(text, "barrier_beside_start");
    if (!behind) {
      EXPECT_NO_THROW(Simulation{m});
      continue;
    }
    try {
      Simulation sim(m);
      FAIL() << "a footprint starting over the face behind it was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(e.message.find("node 1 starts beside barrier 'odb' 20 mm behind its face with "
                               "2500 mm^2 of its footprint over the face"),
                std::string::npos)
          << e.message;
    }
  }
}

TEST(Barrier, FootprintsBehindOneAnotherPressTheHoneycombOnce) {
  // A 40 x 30 x 1.5 mm tube of four beams end on into a 0.5 MPa block: its nodes behind the
  // first are in the hole the first made, so the force stays at the outline's, 41.5 x 31.5 x
  // 0.5 = 0.6536 kN, through 103 mm of crush, whatever the cells (a review: counted as disjoint
  // in the partly covered cells, the second node took their uncovered rest, up to 1.96 kN with
  // 50 mm cells). Two 10 kg masses at one point with one 100 x 100 mm footprint at 10 m/s press
  // as one 20 kg mass: 10 kN, stopped 102.5 mm in, both leaving at sqrt(2 x 25 / 20) = 1.5811
  // m/s, with nothing charged to ploughing (the cells passed between them step by step had
  // charged 879 J of the 1000 J).
  for (const char* cells : {"10", "50"}) {
    const auto m = testing::model_from(tube_into_block("0.5 MPa", cells, "45"), "barrier_stacked");
    const Impact r = run(m, 45);
    std::printf("measured: tube end on, %s mm cells: peak %.4f kN, crush %.3f mm\n", cells, r.peak,
                r.max_crush);
    EXPECT_NEAR(r.peak, 41.5 * 31.5 * 0.5e-3, 1e-6) << cells;
    EXPECT_GT(r.max_crush, 100) << cells;
  }
  const auto m = testing::model_from(
      "nodes: {1: [0, 0, 0], 2: [0, 0, 0]}\n"
      "elements: [{type: mass, node: 1, mass: 10 kg}, {type: mass, node: 2, mass: 10 kg}]\n"
      "initial_velocity: [{nodes: [1, 2], velocity: [-10 m/s, 0, 0]}]\n"
      "barriers:\n"
      "  - {name: odb, point: [0, 0, 0], normal: [1, 0, 0], up: [0, 0, 1], width: 1000 mm,\n"
      "     height: 600 mm, depth: 500 mm, plateau_stress: 1 MPa, modulus: 100 MPa,\n"
      "     densification_strain: 0.8, footprints: [{nodes: [1, 2], width: 100, height: 100}]}\n"
      "control: {end_time: 40, max_dt: 0.002}\n",
      "barrier_coincident");
  Simulation sim(m);
  testing::run_to(sim, 40);
  const auto& rec = sim.barriers()[0].record();
  std::printf(
      "measured: coincident masses: peak %.4f kN, crush %.4f mm, leaving at %.5f and "
      "%.5f m/s, unbooked %.3f J\n",
      rec.peak, rec.max_crush, sim.velocity(0).x(), sim.velocity(1).x(), rec.unpaid);
  EXPECT_NEAR(rec.peak, 10.0, 1e-9);
  EXPECT_NEAR(rec.max_crush, 102.5, 0.01 * 102.5);
  EXPECT_NEAR(sim.velocity(0).x(), std::sqrt(2 * 25.0 / 20), 1e-3);
  EXPECT_NEAR(sim.velocity(1).x(), sim.velocity(0).x(), 1e-9);
  EXPECT_LT(rec.unpaid, 1e-4);  // J, of 1000
}

TEST(Barrier, ANodeBesideItsBumperMeetsTheFaceAndIsNotTakenForInsideTheBumper) {
  // A 50 mm bumper over the lower part of the face (top edge z = 50); a 10 kg mass 10 mm in
  // front of the main face at z = 150, its 100 x 100 footprint all above the bumper, was refused
  // as "40 mm inside (its bumper's face)". It meets the main face as the base case does: 10 kN,
  // 52.5 mm into the block.
  const auto m = testing::model_from(
      "nodes: {1: [10, 0, 150]}\n"
      "elements: [{type: mass, node: 1, mass: 10 kg}]\n"
      "initial_velocity: [{nodes: [1], velocity: [-10 m/s, 0, 0]}]\n"
      "barriers:\n"
      "  - {name: odb, point: [0, 0, 0], normal: [1, 0, 0], up: [0, 0, 1], width: 1000 mm,\n"
      "     height: 600 mm, depth: 500 mm, plateau_stress: 1 MPa, modulus: 100 MPa,\n"
      "     densification_strain: 0.8, footprints: [{nodes: [1], width: 100, height: 100}],\n"
      "     bumper: {height: 300, offset: [0, -100], depth: 50, plateau_stress: 2 MPa,\n"
      "              modulus: 100 MPa, densification_strain: 0.8}}\n"
      "control: {end_time: 30, max_dt: 0.002}\n",
      "barrier_beside_bumper");
  const Impact r = run(m, 30);
  std::printf("measured: beside the bumper: peak %.4f kN, crush %.4f mm\n", r.peak, r.max_crush);
  EXPECT_NEAR(r.peak, 10.0, 1e-9);
  EXPECT_NEAR(r.max_crush, 52.5, 0.01 * 52.5);
}

TEST(Barrier, ItsBackingLeavesAPrescribedNodeToItsMotionAndStopsBodiesItMeets) {
  // The tube driven into the 60 mm block at a prescribed 5 m/s on its back node, for 30 ms
  // (150 mm): the backing cannot hold a node whose motion is prescribed, so it leaves it out
  // (the model is not refused) while the barrier still meets it. A body's box meets the backing
  // even when the barrier lists nodes (the barrier meets every body's skin): a 50 kg box at
  // 10 m/s into the 60 mm block stops at its back, less its skin's crush.
  {
    const auto m = testing::model_from(
        kTubeAlongX +
            "prescribed: [{nodes: [2], velocity: [-5 m/s, 0, 0]}]\n"
            "barriers:\n"
            "  - {name: block, point: [0, 0, 0], normal: [1, 0, 0], up: [0, 0, 1], width: 400,\n"
            "     height: 400, depth: 60, plateau_stress: 1 MPa, modulus: 100 MPa,\n"
            "     densification_strain: 0.8}\n"
            "control: {end_time: 5}\n",
        "barrier_prescribed");
    Simulation sim(m);
    EXPECT_LT(testing::run_to(sim, 5), 0.01);
    EXPECT_GT(sim.barriers()[0].record().peak, 1.0);  // the barrier met it
  }
  const auto m = testing::model_from(
      "nodes: {1: [100, -30, 0], 2: [100, 30, 0], 3: [500, 0, 0]}\n"
      "elements: [{type: mass, node: 3, mass: 1 kg}]\n"
      "rigid_bodies:\n"
      "  - {name: engine, nodes: [1, 2], mass: 50 kg, inertia: [1e6, 1e6, 1e6],\n"
      "     contact: {box: {centre: [100, 0, 0], half_sizes: [50, 50, 50]},\n"
      "               crush: [[0, 0], [1 mm, 100 kN], [100 mm, 100 kN]]}}\n"
      "initial_velocity: [{nodes: [1, 2], velocity: [-10 m/s, 0, 0]}]\n"
      "barriers:\n"
      "  - {name: block, point: [0, 0, 0], normal: [1, 0, 0], up: [0, 0, 1], width: 400,\n"
      "     height: 400, depth: 60, plateau_stress: 0.1 MPa, modulus: 10 MPa,\n"
      "     densification_strain: 0.8, nodes: [3]}\n"
      "control: {end_time: 30, max_dt: 0.005}\n",
      "barrier_body_backing");
  Simulation sim(m);
  double deepest = 0;
  double worst = 0;
  while (sim.time() < 30) {
    sim.compute();
    worst = std::max(worst, sim.energies().balance_error);
    deepest = std::max(deepest, 50 - sim.nodes().x[sim.rigid_body_node(0)].x());
    sim.advance();
  }
  // 2500 J: the honeycomb takes 0.1 MPa x 100 x 100 mm = 1 kN over 60 mm, 60 J; the skin the
  // rest at 100 kN: 24 mm more. The box's front face stops 60 + 24.4 mm behind the face.
  std::printf(
      "measured: body into the backing: deepest %.2f mm, backing impulse %.2f N s, "
      "balance %.2e\n",
      deepest, sim.walls()[0].impulse, worst);
  EXPECT_GT(sim.walls()[0].impulse, 100);
  EXPECT_LT(deepest, 60 + 30);
  EXPECT_LT(worst, 0.01);
}

TEST(Barrier, OffsetImpactLoadsOnlyTheCoveredFace) {
  // The footprint's centre on the face's edge (y = 500): half of it, 50 x 100 mm, meets the
  // block, 5 kN: it stops after 100 + 2.5 mm. A footprint wholly beside the face passes by.
  const Impact half = run(testing::model_from(mass_into_barrier("", 500), "barrier_offset"), 30);
  std::printf("measured: half footprint crush %.4f mm, peak %.4f kN\n", half.max_crush, half.peak);
  EXPECT_NEAR(half.peak, 5, 1e-9);
  EXPECT_NEAR(half.max_crush, 102.5, 0.01 * 102.5);
  EXPECT_LT(half.worst, 0.01);
  const Impact beside = run(testing::model_from(mass_into_barrier("", 551), "barrier_beside"), 5);
  EXPECT_EQ(beside.peak, 0);
  EXPECT_NEAR(beside.final_velocity, -10, 1e-9);
}

TEST(Barrier, DensificationStiffensTheBlock) {
  // 100 mm deep, densifying at 50 % with 20 MPa, 720 J (12 m/s): to densification the block
  // takes A L (s^2 / 2E + s (e_D - s / E)) = 495 J; the other 225 J, 1e6 (s x + E_D x^2 / 2) with
  // x the strain beyond e_D: x = 0.10811, so it stops 60.81 mm in (72.5 mm without stiffening)
  // at 10 kN + 1e4 * 0.02 * 0.10811 = 31.62 kN.
  std::string text = mass_into_barrier("", 0, "12 m/s", 100);
  text.replace(text.find("densification_strain: 0.8"), 25,
               "densification_strain: 0.5, densification_modulus: 20 MPa");
  const Impact r = run(testing::model_from(text, "barrier_dense"), 20);
  std::printf("measured: densified crush %.4f mm, peak %.4f kN, rebound %.4f m/s\n", r.max_crush,
              r.peak, r.final_velocity);
  EXPECT_NEAR(r.max_crush, 60.811, 0.005 * 60.811);
  EXPECT_NEAR(r.peak, 31.623, 0.01 * 31.623);
  // Rebound: the elastic energy at 3.1623 MPa, A s^2 L / (2E) = 50 J: 3.1623 m/s.
  EXPECT_NEAR(r.final_velocity, std::sqrt(10.0), 0.01 * std::sqrt(10.0));
  EXPECT_LT(r.worst, 0.01);
}

TEST(Barrier, BeamAlongTheFaceMeetsItWithItsSectionsFootprint) {
  // A 200 mm beam along y, 10 mm deep (x) and 50 mm high (z), its centre line 5 mm from the
  // face: its footprint is its length times its height, 1e4 mm^2 (the end nodes a quarter
  // element each), and it touches at once. Masses in proportion to the footprints (1, 2, 2, 2,
  // 1 kg) keep it straight: 8.785 kg with the steel, at 10 m/s 439.25 J on 10 kN: 43.93 mm of
  // plateau plus 2.5 mm.
  const auto m = testing::model_from(
      "materials: {steel: {E: 210 GPa, nu: 0.3, density: 7850 kg/m^3, yield: 250 MPa}}\n"
      "sections: {bar: {shape: solid_rectangle, width: 10, height: 50, material: steel}}\n"
      "nodes: {1: [5, 0, 0], 2: [5, 200, 0]}\n"
      "members: [{id: 1, nodes: [1, 2], type: beam, section: bar, elements: 4, orientation: "
      "[0, 0, 1]}]\n"
      "elements:\n"
      "  - {type: mass, node: 1, mass: 1 kg}\n  - {type: mass, node: 2, mass: 1 kg}\n"
      "  - {type: mass, node: 3, mass: 2 kg}\n  - {type: mass, node: 4, mass: 2 kg}\n"
      "  - {type: mass, node: 5, mass: 2 kg}\n"
      "initial_velocity: [{nodes: all, velocity: [-10 m/s, 0, 0]}]\n"
      "barriers:\n"
      "  - {name: block, point: [0, 100, 0], normal: [1, 0, 0], up: [0, 0, 1], width: 400,\n"
      "     height: 300, depth: 500, plateau_stress: 1 MPa, modulus: 100 MPa,\n"
      "     densification_strain: 0.8, cell_size: 5}\n"
      "control: {end_time: 12, max_dt: 0.002}\n",
      "barrier_beam");
  Simulation sim(m);
  double deepest = 0, worst = 0;
  while (sim.time() < 12) {
    sim.compute();
    worst = std::max(worst, sim.energies().balance_error);
    for (std::size_t i = 0; i < 5; ++i) deepest = std::max(deepest, 5 - sim.nodes().x[i].x());
    sim.advance();
  }
  const double mass = 8 + 7850e-9 * 10 * 50 * 200;
  const double expected = 0.5 * mass * 100 / 10 + 2.5;
  std::printf("measured: beam crush %.4f mm (hand %.4f), peak %.4f kN\n", deepest, expected,
              sim.barriers()[0].record().peak);
  EXPECT_NEAR(sim.barriers()[0].record().peak, 10, 0.01);
  EXPECT_NEAR(deepest, expected, 0.01 * expected);
  EXPECT_LT(worst, 0.01);
}

TEST(Barrier, BumperLayerCrushesAfterTheBlock) {
  // A 2 MPa bumper 50 mm deep in front of the block: the mass meets the bumper's face (x = 50)
  // and crushes the 1 MPa block behind it, the bumper staying elastic. At 1 MPa the two are
  // compressed 0.5 + 5 mm (s L / E), holding 1/2 * 10 kN * 5.5 mm = 27.5 J; the other 472.5 J
  // crush the block 47.25 mm: it stops 52.75 mm behind the bumper's face, and rebounds with the
  // elastic energy of both, 27.5 J (2.3452 m/s). The bumper takes no permanent crush.
  std::string text = mass_into_barrier(
      ", bumper: {height: 300, offset: [0, -100], depth: 50, plateau_stress: 2 MPa, modulus: 100 "
      "MPa, densification_strain: 0.8}");
  text.replace(text.find("nodes: {1: [0,"), 14, "nodes: {1: [50,");
  const Impact r = run(testing::model_from(text, "barrier_bumper"), 30);
  const double crush = r.max_crush + 50;
  std::printf("measured: bumper crush %.4f mm, rebound %.4f m/s\n", crush, r.final_velocity);
  EXPECT_NEAR(crush, 52.75, 0.005 * 52.75);
  EXPECT_NEAR(0.5 * 10 * r.final_velocity * r.final_velocity, 27.5, 0.01 * 27.5);
  EXPECT_LT(r.worst, 0.01);
}

TEST(Barrier, TubeEndOnMeetsItWithItsOutline) {
  // A 40 x 30 x 1.5 mm tube along x strikes end-on: its footprint is the outline, the walls with
  // half their thickness, 41.5 x 31.5 = 1307.25 mm^2, so the block pushes with 1.30725 kN at
  // most (its plateau). The cells, 3 mm, do not fit the outline: the fractions they cover count.
  const auto m = testing::model_from(tube_into_block("1 MPa", "3", "2"), "barrier_tube");
  Simulation sim(m);
  const double worst = testing::run_to(sim, 2);
  std::printf("measured: tube end-on peak %.6f kN, crush %.3f mm\n",
              sim.barriers()[0].record().peak, sim.barriers()[0].record().max_crush);
  EXPECT_NEAR(sim.barriers()[0].record().peak, 1.30725, 1e-6);
  EXPECT_GT(sim.barriers()[0].record().max_crush, 5);  // 5 m/s for 2 ms, less the rebound
  EXPECT_LT(worst, 0.01);
}

TEST(Barrier, TurnedMemberPressesWithItsTurnedShadowAtItsLeadingCorner) {
  // A member end-on to the face (outline 40 mm across, 60 mm high, its middle 100 mm back from
  // the node), its node turned by 20 degrees about the face's up axis after it was added. Its
  // shadow is then 40 cos 20 + 100 sin 20 = 71.79 mm across (the section turned, plus the side
  // of its half-length) by 60 mm: 4307.4 mm^2 at the 1 MPa plateau, 4.30738 kN. Its leading
  // corners (y = +20 mm) stand a = 20 sin 20 = 6.84 mm out towards the face, the trailing ones
  // a behind. The force acts at the soft maximum's lead, over the block's elastic compression at
  // its plateau eps (plateau x depth / modulus): the corners weigh exp(+-a / eps), so the lead
  // stands 20 cos 20 tanh(a / eps) across, a moment of -4.30738 kN times that about up, turning
  // the member back. A stiff block (eps = 0.5 mm) presses at the corner: -80.95 kN mm; a soft
  // one (eps = 5 mm) spreads the pressure: tanh(1.368) = 0.8782, -71.09 kN mm. Unturned, the
  // member presses with its outline's 2.4 kN at its middle, without a moment.
  const double theta = 20 * std::numbers::pi / 180;
  struct Case {
    bool turned;
    double modulus, x;  // GPa; the node's position along the normal, mm
  };
  // Each on the plateau: the node far enough in that the reach (the soft maximum, less for the
  // soft block: 6.84 + 5 ln(2.13 / 4) = 3.69 mm) presses past the elastic compression.
  for (const Case k : {Case{false, 1.0, -2.0}, Case{true, 1.0, 1.0}, Case{true, 0.1, -5.0}}) {
    model::Barrier spec;
    spec.name = "block";
    spec.normal = Vec3::UnitX();
    spec.up = Vec3::UnitZ();
    spec.block.width = spec.block.height = 1000;
    spec.block.depth = 500;
    spec.block.plateau_stress = 0.001;  // GPa
    spec.block.modulus = k.modulus;
    spec.block.densification_strain = 0.8;
    spec.cell_size = 10;
    solver::CrushableBarrier barrier(spec);
    solver::NodeStore nodes;
    nodes.resize(1);
    nodes.mass[0] = 1;
    nodes.inertia[0] = Vec3::Constant(100);
    nodes.x[0] = nodes.x0[0] = Vec3(k.x, 0, 0);
    solver::FootprintSource source;
    std::vector<Vec3> solid;
    for (const double y : {-20.0, 20.0})
      for (const double z : {-30.0, 30.0}) {
        source.reach_points.emplace_back(0, y, z);
        solid.emplace_back(0, y, z);
        solid.emplace_back(100, y, z);
      }
    source.solids.push_back(solid);
    barrier.add_node(0, source, nodes);
    if (k.turned) nodes.R[0] = Eigen::AngleAxisd(theta, Vec3::UnitZ()).toRotationMatrix();
    nodes.f[0].setZero();
    nodes.m[0].setZero();
    barrier.apply(nodes, nodes.mass, 0, 1e-3);
    const double area = k.turned ? 60 * (40 * std::cos(theta) + 100 * std::sin(theta)) : 2400.0;
    const double eps = 0.001 * 500 / k.modulus;
    const double lever =
        k.turned ? 20 * std::cos(theta) * std::tanh(20 * std::sin(theta) / eps) : 0;
    std::printf(
        "measured: %s member, eps %.1f mm: force %.5f kN (hand %.5f), moment about up %.3f "
        "kN mm (hand %.3f)\n",
        k.turned ? "turned" : "unturned", eps, barrier.record().force, area * 0.001, nodes.m[0].z(),
        -area * 0.001 * lever);
    EXPECT_NEAR(barrier.record().force, area * 0.001, 1e-9);
    EXPECT_NEAR(nodes.f[0].x(), area * 0.001, 1e-9);
    EXPECT_NEAR(nodes.m[0].z(), -area * 0.001 * lever, 1e-6);
    EXPECT_NEAR(nodes.m[0].y(), 0, 1e-9);
  }
}

TEST(Barrier, FootprintsTakingACellOverFromEachOtherHandOverItsStoredEnergy) {
  // Two held nodes with the same 100 x 100 mm footprint over one cell (1 MPa plateau, elastic to
  // 5 mm: compliance 500 mm / 0.1 GPa). First A is 10 mm in and B 8.5 mm (more than the 1 mm
  // within which depths count as equal): A crushes the cell to a 5 mm set and stores
  // 0.5 * 5000 * 0.001^2 GPa mm = 25 J over its 10^4 mm^2. Then they swap depths in one step:
  // B takes the
  // cell over, loaded as A left it, at the same stress. Nothing is crushed or stored afresh, so
  // the barrier's energy stays what A gave it, and no ploughing is left unpaid (taking the
  // stored energy afresh would leave 25 J unpaid: neither node moves to pay it).
  model::Barrier spec;
  spec.name = "block";
  spec.block.width = spec.block.height = 100;
  spec.block.depth = 500;
  spec.block.plateau_stress = 0.001;
  spec.block.modulus = 0.1;
  spec.block.densification_strain = 0.8;
  spec.cell_size = 100;
  solver::CrushableBarrier barrier(spec);
  solver::NodeStore nodes;
  nodes.resize(2);
  for (std::size_t i = 0; i < 2; ++i) {
    nodes.mass[i] = 1;
    solver::FootprintSource source;
    source.rectangles.push_back({{-50, -50}, {50, -50}, {50, 50}, {-50, 50}});
    barrier.add_node(i, source, nodes);
  }
  auto press = [&](double depth_a, double depth_b) {
    nodes.x[0] = Vec3(-depth_a, 0, 0);
    nodes.x[1] = Vec3(-depth_b, 0, 0);
    for (std::size_t i = 0; i < 2; ++i) nodes.f[i].setZero();
    barrier.apply(nodes, nodes.mass, 0, 1e-3);
  };
  // A pressed in, then B to 8.5 mm (behind A's 10: it takes nothing), both in 0.01 mm steps.
  for (int k = 1; k <= 1000; ++k) press(0.01 * k, 0);
  for (int k = 1; k <= 850; ++k) press(10, 0.01 * k);
  const double after_a = barrier.record().energy, unpaid_a = barrier.record().unpaid;
  press(8.5, 10);
  std::printf("measured: energy %.6f J with A in, %.6f J once B took over, unpaid %.3g J\n",
              after_a, barrier.record().energy, barrier.record().unpaid - unpaid_a);
  // A's work: the crush 10^4 * 0.001 * 5 = 50 J and the stored 25 J.
  EXPECT_NEAR(after_a, 75.0, 1e-6);
  EXPECT_NEAR(nodes.f[1].x(), 10.0, 1e-9);  // B presses with the plateau over the cell
  EXPECT_NEAR(nodes.f[0].x(), 0.0, 1e-12);
  EXPECT_NEAR(barrier.record().energy, after_a, 1e-9);
  EXPECT_LT(barrier.record().unpaid - unpaid_a, 1e-9);
}

TEST(Barrier, TubeTurningAsItCrushesEndOnKeepsTheBalance) {
  // The 40 x 30 x 1.5 mm tube end-on at 5 m/s, its ends also moving 3 m/s apart across the face
  // (turning at 30 rad/s): its footprints turn, slide and sweep fresh honeycomb, pressed at
  // their leading corners. The energy balance holds to 1e-4 only if the barrier books the
  // ploughing forces' work as the time integration does (it drifted to 1 % by 19 ms when it
  // booked the swept energy it sized them on).
  const auto m = testing::model_from(
      kTubeAlongX +
          "initial_velocity: [{nodes: [1], velocity: [-5 m/s, -3 m/s, 0]},\n"
          "                   {nodes: [2], velocity: [-5 m/s, 3 m/s, 0]}]\n"
          "barriers:\n"
          "  - {name: block, point: [0, 0, 0], normal: [1, 0, 0], up: [0, 0, 1], width: 400,\n"
          "     height: 400, depth: 60, plateau_stress: 1 MPa, modulus: 100 MPa,\n"
          "     densification_strain: 0.8, cell_size: 5}\n"
          "control: {end_time: 30}\n",
      "barrier_turning");
  Simulation sim(m);
  const double worst = testing::run_to(sim, 30);
  const Vec3 axis = sim.nodes().x[1] - sim.nodes().x[0];
  const double turned = std::atan2(std::abs(axis.y()), std::abs(axis.x())) * 180 / std::numbers::pi;
  std::printf(
      "measured: turning tube: turned %.1f deg, barrier %.2f J, unbooked %.2f J, "
      "balance %.2e\n",
      turned, sim.barriers()[0].record().energy, sim.barriers()[0].record().unpaid, worst);
  EXPECT_GT(turned, 10);
  EXPECT_GT(sim.barriers()[0].record().energy, 30);
  EXPECT_LT(worst, 1e-4);
}

TEST(Barrier, SlidingAcrossTheFacePloughsWithTheEnergyItCrushes) {
  // The mass strikes at 10 m/s with 5 m/s across the face: along the normal it stops as
  // square on (52.5 mm), and the cells it sweeps across at depth are paid for by a force against
  // its sliding, so the energy balance holds.
  std::string text = mass_into_barrier("");
  text.replace(text.find("velocity: [-10 m/s, 0, 0]"), 25, "velocity: [-10 m/s, 5 m/s, 0]");
  const Impact r = run(testing::model_from(text, "barrier_slide"), 30);
  std::printf("measured: sliding crush %.4f mm, barrier %.3f J, balance %.2e\n", r.max_crush,
              r.barrier_energy, r.worst);
  EXPECT_LT(r.max_crush, 52.5 * 1.01);
  EXPECT_GT(r.barrier_energy, 475);  // more than square on: the swept cells
  EXPECT_LT(r.worst, 0.01);
}

TEST(Barrier, FrontModuleOffsetImpactLoadsTheStruckSide) {
  // The front module of issue 11 §6 (bumper beam, triggered crash boxes, rails on a 500 kg cell)
  // at 64 km/h into the deformable barrier with 40 % overlap (the face from y = 100 to 1100;
  // main block 0.342 MPa, bumper element 1.711 MPa): for 30 ms the barrier's impulse is the
  // structure's momentum change, the energy balance holds, and the struck side's crash box
  // and rail take several times what the other side's do.
  const auto m = testing::model_from(
      "title: front module, 40 % offset into the deformable barrier at 64 km/h\n"
      "materials:\n"
      "  steel: {E: 210 GPa, nu: 0.3, density: 7850 kg/m^3, yield: 250 MPa,\n"
      "          curve: [[0, 250 MPa], [0.01, 272.4 MPa], [0.05, 300 MPa], [0.1, 320.7 MPa], [0.3, "
      "372.5 MPa], [0.5, 408.1 MPa]]}\n"
      "sections:\n"
      "  bumper: {shape: rectangle, width: 60 mm, height: 100 mm, thickness: 2 mm, material: "
      "steel}\n"
      "  box: {shape: rectangle, width: 60 mm, height: 60 mm, thickness: 1.5 mm, material: steel}\n"
      "  rail: {shape: rectangle, width: 60 mm, height: 80 mm, thickness: 2 mm, material: steel}\n"
      "nodes:\n"
      "  1: [35, -500, 0]\n"
      "  2: [35, -400, 0]\n"
      "  3: [35, 400, 0]\n"
      "  4: [35, 500, 0]\n"
      "  12: [65, -400, 0]\n"
      "  13: [65, 400, 0]\n"
      "  22: [215, -400, 0]\n"
      "  23: [215, 400, 0]\n"
      "  32: [715, -400, 0]\n"
      "  33: [715, 400, 0]\n"
      "members:\n"
      "  - {id: 1, nodes: [1, 2], type: beam, section: bumper, elements: 2, orientation: [0, 0, "
      "1]}\n"
      "  - {id: 2, nodes: [2, 3], type: beam, section: bumper, elements: 8, orientation: [0, 0, "
      "1]}\n"
      "  - {id: 3, nodes: [3, 4], type: beam, section: bumper, elements: 2, orientation: [0, 0, "
      "1]}\n"
      "  - {id: 10, nodes: [12, 22], type: superbeam, section: box, elements: 3, orientation: [0, "
      "0, 1], trigger: start}\n"
      "  - {id: 11, nodes: [13, 23], type: superbeam, section: box, elements: 3, orientation: [0, "
      "0, 1], trigger: start}\n"
      "  - {id: 20, nodes: [22, 32], type: superbeam, section: rail, elements: 5, orientation: [0, "
      "0, 1]}\n"
      "  - {id: 21, nodes: [23, 33], type: superbeam, section: rail, elements: 5, orientation: [0, "
      "0, 1]}\n"
      "joints:\n"
      "  - {name: box_right, core: 2, legs: [10]}\n"
      "  - {name: box_left, core: 3, legs: [11]}\n"
      "rigid_bodies:\n"
      "  - {name: cell, nodes: [32, 33], mass: 500 kg, inertia: [1e8, 3e8, 3e8]}\n"
      "initial_velocity: [{nodes: all, velocity: [-64 km/h, 0, 0]}]\n"
      "barriers:\n"
      "  - name: odb\n"
      "    point: [-90, 600, 100]\n"
      "    normal: [1, 0, 0]\n"
      "    up: [0, 0, 1]\n"
      "    width: 1000 mm\n"
      "    height: 650 mm\n"
      "    depth: 450 mm\n"
      "    plateau_stress: 0.342 MPa\n"
      "    modulus: 30 MPa\n"
      "    densification_strain: 0.8\n"
      "    bumper: {height: 330 mm, offset: [0, -100 mm], depth: 90 mm, plateau_stress: 1.711 "
      "MPa,\n"
      "             modulus: 100 MPa, densification_strain: 0.8}\n"
      "control: {end_time: 30 ms}\n"
      "output: {nodes: [1, 4], history_interval: 0.5 ms}\n"
      "parts: {bumper: [1, 2, 3], crash_box_left: [11], crash_box_right: [10], rail_left: [21], "
      "rail_right: [20]}\n",
      "barrier_front_module");
  Simulation sim(m);
  auto momentum = [&] {
    double p = 0;
    for (std::size_t i = 0; i < sim.nodes().size(); ++i) {
      if (i < sim.user_node_count() && (sim.node_id(i) == 32 || sim.node_id(i) == 33)) continue;
      p += sim.nodes().mass[i] * sim.velocity(i).x();
    }
    return p;
  };
  sim.compute();
  const double p0 = momentum();
  double worst = 0;
  while (sim.time() < 30) {
    worst = std::max(worst, sim.energies().balance_error);
    sim.advance();
    sim.compute();
  }
  worst = std::max(worst, sim.energies().balance_error);
  const double change = momentum() - p0, impulse = sim.barriers()[0].record().impulse;
  double left = 0, right = 0;
  for (const auto& g : sim.groups())
    for (std::size_t e = 0; e < g->size(); ++e) {
      const int id = g->ids[e];
      const auto& spec = m.elements[std::size_t(
          std::find_if(m.elements.begin(), m.elements.end(),
                       [&](const model::ElementSpec& s) { return s.id == id; }) -
          m.elements.begin())];
      if (spec.type != model::ElementType::superbeam) continue;
      const double y = m.nodes.count(spec.nodes[0]) ? m.nodes.at(spec.nodes[0]).y() : 0.0;
      (y > 0 ? left : right) += g->internal_energy(e);
    }
  std::printf(
      "measured: front module momentum change %.2f N s, barrier impulse %.2f N s, "
      "balance %.2e, struck side %.0f J, other side %.0f J, barrier %.0f J\n",
      change, impulse, worst, left, right, sim.barriers()[0].record().energy);
  EXPECT_NEAR(change, impulse, 0.01 * impulse);
  EXPECT_LT(worst, 0.01);
  EXPECT_GT(left, 5 * right);
  // Footprints' sliding pays for what they crush (what it could not is left unbooked).
  EXPECT_LT(sim.barriers()[0].record().unpaid, 0.01 * sim.barriers()[0].record().energy);
}

TEST(Barrier, NodeStartingInsideIsRefused) {
  std::string text = mass_into_barrier("");
  text.replace(text.find("nodes: {1: [0,"), 14, "nodes: {1: [-5,");
  const auto m = testing::model_from(text, "barrier_inside");
  try {
    Simulation sim(m);
    FAIL() << "a node inside the barrier was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(e.message.find("node 1 starts 5 mm inside barrier 'odb'"), std::string::npos)
        << e.message;
  }
}

}  // namespace
}  // namespace macrocrash
