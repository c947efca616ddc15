// Speed of the explicit solver (issue "Explicit solver" §6): elastic–plastic co-rotational beam
// updates per second on a 10,000-element beam grid, and whole steps per second for 100, 1,000
// and 10,000 elements on one and two threads. The grid is a square mesh of beams fixed along one
// edge and thrown at 20 m/s, so that hinges near the edge go plastic while the run is timed.
#include <benchmark/benchmark.h>

#include <cmath>

#include "macrocrash/model/beam_section.hpp"
#include "macrocrash/model/model_reader.hpp"
#include "macrocrash/solver/simulation.hpp"

namespace {

using namespace macrocrash;

// A grid of about `elements` beams (square, spacing 50 mm) in the x-y plane; with `superbeam`,
// SuperBeams of the seed's 54 x 1.4 mm tube at 100 mm spacing (each at least 4H long); with
// `tapered`, SuperBeams tapering from it to 60 x 60 x 1.6 mm (docs/derivations.md §9.5).
model::Model grid(int elements, bool superbeam = false, bool tapered = false) {
  model::Model m;
  m.file = "bench";
  material::Material steel;
  steel.E = 210;
  steel.density = 7.85e-6;
  steel.yield = 0.25;
  steel.hardening_modulus = 1;
  m.materials.push_back(steel);
  m.material_names.push_back("steel");
  section::SectionSpec tube;
  tube.shape = section::Shape::rectangle;
  tube.width = tube.height = 54;
  tube.thickness = 1.4;
  model::BeamSection s =
      superbeam ? model::thin_walled_section(tube) : model::solid_rectangle_section(10, 10);
  const double spacing = superbeam ? 100 : 50;
  s.material = 0;
  s.name = "bar";
  m.sections.push_back(s);
  if (tapered) {
    section::SectionSpec wide = tube;
    wide.width = wide.height = 60;
    wide.thickness = 1.6;
    model::BeamSection w = model::thin_walled_section(wide);
    w.material = 0;
    w.name = "wide";
    m.sections.push_back(w);
  }
  const int n = std::max(2, int(std::lround(std::sqrt(elements / 2.0)))) + 1;  // nodes per side
  auto id = [n](int i, int j) { return 1 + i + j * n; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) m.nodes[id(i, j)] = {spacing * i, spacing * j, 0};
  int eid = 1;
  auto beam = [&](int a, int b) {
    model::ElementSpec e;
    e.id = eid++;
    e.type = superbeam ? model::ElementType::superbeam : model::ElementType::beam;
    e.nodes = {a, b};
    e.section = 0;
    if (tapered) e.section_end = 1;
    e.orientation = {0, 0, 1};
    m.elements.push_back(e);
  };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      if (i + 1 < n) beam(id(i, j), id(i + 1, j));
      if (j + 1 < n && int(m.elements.size()) < elements) beam(id(i, j), id(i, j + 1));
    }
  model::Fixed f;
  for (int j = 0; j < n; ++j) f.nodes.push_back(id(0, j));
  f.dofs.fill(true);
  m.fixed.push_back(f);
  model::InitialVelocity iv;
  for (const auto& [node, x] : m.nodes) iv.nodes.push_back(node);
  iv.velocity = {0, 0, 20};
  m.initial_velocities.push_back(iv);
  m.control.end_time = 1e9;
  return m;
}

// Element updates of the 10,000-element grid, after 200 steps (hinges at the fixed edge have
// gone plastic or collapsed by then): classic beams (argument 0), SuperBeams (1) or tapered
// SuperBeams (2).
void BM_ElementUpdate(benchmark::State& state) {
  const model::Model m = grid(10000, state.range(0) >= 1, state.range(0) == 2);
  solver::Simulation sim(m);
  for (int s = 0; s < 200; ++s) sim.step();
  auto& group = *sim.groups()[0];
  for (auto _ : state) {
    group.update(sim.nodes(), sim.dt(), 0, group.size());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * std::int64_t(group.size()));
  state.SetLabel(state.range(0) == 2 ? "tapered superbeam" : group.type_name());
  state.counters["elements"] = double(group.size());
}
BENCHMARK(BM_ElementUpdate)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

void BM_Step(benchmark::State& state) {
  const model::Model m = grid(int(state.range(0)));
  solver::Simulation sim(m, int(state.range(1)));
  for (auto _ : state) sim.step();
  state.SetItemsProcessed(state.iterations());
  state.counters["elements"] = double(sim.groups()[0]->size());
  state.counters["element_updates_per_s"] = benchmark::Counter(
      double(state.iterations()) * double(sim.groups()[0]->size()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Step)
    ->Args({100, 1})
    ->Args({1000, 1})
    ->Args({10000, 1})
    ->Args({10000, 2})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();

// Assembly of the grid: nodes, element groups, and the stable step from what each node carries
// (a 12 x 12 eigenvalue problem per element, twice: shares, then bounds).
void BM_Assemble(benchmark::State& state) {
  const model::Model m = grid(int(state.range(0)), state.range(1) == 1);
  for (auto _ : state) {
    solver::Simulation sim(m);
    benchmark::DoNotOptimize(sim.dt());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_Assemble)
    ->Args({1000, 0})
    ->Args({10000, 0})
    ->Args({10000, 1})
    ->Unit(benchmark::kMillisecond);

// The drop-tower example end to end: read, assemble (section analysis included), run 40 ms.
// A whole example run, from reading its file to its end time.
void run_example(benchmark::State& state, const std::string& file) {
  const std::string path = std::string(MACROCRASH_EXAMPLES) + "/" + file;
  for (auto _ : state) {
    const model::Model m = model::read_model_file(path);
    solver::Simulation sim(m);
    // As `macrocrash run`: to the end time, or to the rebound of control.stop_on_rebound.
    for (;;) {
      sim.compute();
      if (sim.time() >= m.control.end_time || sim.rebounded()) break;
      sim.advance();
    }
    benchmark::DoNotOptimize(sim.nodes().x[1]);
  }
}

void BM_DropTowerExample(benchmark::State& state) {
  run_example(state, "drop-tower/model.yaml");
}
BENCHMARK(BM_DropTowerExample)->Unit(benchmark::kMillisecond);

// The strong T joint (issue 11 §7 asks for BM_TJoint): 150 mm of push.
void BM_TJoint(benchmark::State& state) {
  run_example(state, "t-joint/strong.yaml");
}
BENCHMARK(BM_TJoint)->Unit(benchmark::kMillisecond);

// The symmetric front module into the full-width wall at 56 km/h until the cell rebounds
// (issue 11 §7: the goal is under 20 ms on one core).
void BM_FrontModule(benchmark::State& state) {
  run_example(state, "front-module/full-frontal.yaml");
}
BENCHMARK(BM_FrontModule)->Unit(benchmark::kMillisecond);

// The mid-size car into the full-width rigid wall at 56 km/h, 120 ms (issue 12 §5: the goal is
// under 50 ms on one core for about 150 ms simulated).
void BM_FrontalCrash(benchmark::State& state) {
  run_example(state, "frontal-crash/full-frontal.yaml");
}
BENCHMARK(BM_FrontalCrash)->Unit(benchmark::kMillisecond);

// The same car, 40 % offset into the deformable barrier at 64 km/h for 150 ms: the barrier's
// turning footprints, cells and ploughing (docs/derivations.md §15).
void BM_OffsetCrash(benchmark::State& state) {
  run_example(state, "frontal-crash/offset-40.yaml");
}
BENCHMARK(BM_OffsetCrash)->Unit(benchmark::kMillisecond);

}  // namespace
