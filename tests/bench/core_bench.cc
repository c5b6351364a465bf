// Benchmarks of the pure core (docs/PERFORMANCE.md): what one agent pays per control update
// (ShareInput) as the team and the obstacle field grow, the paper's two-robot case, and the
// central simulator on the paper's scenario 1.
//
//   build/tests/bench/core_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "common/core/controller.h"
#include "common/core/simulator.h"
#include "tests/support/paper_scenarios.h"
#include "tests/support/random_scenarios.h"

namespace mocam::core {
namespace {

// A random team of `robots` robots, half shadowees and half shadowers (one chaser each; at least
// one shadowee), `obstacles` obstacles, η > 0 (so every allowed pair is an avoidance term), and a
// random state in D. Seeded: every run measures the same configuration.
struct Team {
  Scenario scenario;
  StateVector x;
};

Team MakeTeam(int robots, int obstacles) {
  testing::Random rng(0x5eed0000u + static_cast<std::uint64_t>(robots * 100 + obstacles));
  testing::RandomScenarioOptions o;
  o.num_shadowees = std::max(1, robots / 2);
  o.num_shadowers = robots - o.num_shadowees;
  o.num_obstacles = obstacles;
  o.eta = 0.5;
  Team team{testing::RandomScenario(rng, o), {}};
  team.x = testing::RandomState(team.scenario, rng);
  return team;
}

// One robot's control input from its share of L: what an agent computes per update.
// Argument 0: robot count; 1: obstacle count; 2: 0 = a shadowee's share (its own terms and its
// chaser's), 1 = a shadower's.
void BM_ShareInput(benchmark::State& state) {
  const Team team = MakeTeam(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  const LyapunovFunction L(team.scenario);
  const int robot = state.range(2) == 0 ? 0 : team.scenario.num_shadowees();
  ControllerWorkspace ws(L.num_robots());
  ControlInput input;
  for (auto _ : state) {
    const bool ok = ShareInput(L, robot, team.x, &ws, &input);
    benchmark::DoNotOptimize(ok);
    benchmark::DoNotOptimize(input);
  }
  state.counters["required"] = static_cast<double>(L.RequiredRobots(robot).size());
  state.counters["pairs"] = static_cast<double>(L.pairs().size());
}
BENCHMARK(BM_ShareInput)
    ->ArgNames({"robots", "obstacles", "shadower"})
    ->ArgsProduct({{2, 4, 8, 16, 32, 64, 128}, {0, 4, 16}, {0, 1}});

// The whole team at once (what the central simulator evaluates per stage), for comparison.
void BM_AllInputs(benchmark::State& state) {
  const Team team = MakeTeam(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  const LyapunovFunction L(team.scenario);
  ControllerWorkspace ws(L.num_robots());
  std::vector<Vec2> u;
  for (auto _ : state) {
    const double L_dot = AllInputs(L, team.x, &ws, &u);
    benchmark::DoNotOptimize(L_dot);
    benchmark::DoNotOptimize(u.data());
  }
}
BENCHMARK(BM_AllInputs)
    ->ArgNames({"robots", "obstacles"})
    ->ArgsProduct({{2, 4, 8, 16, 32, 64, 128}, {0, 4, 16}});

// The paper's two robots at the initial state of scenario 1 (no obstacle) or 2 (one obstacle).
// Argument 0: scenario (1, 2); 1: robot (0 = the shadowee, 1 = the shadower). Target < 1 µs.
void BM_PaperShareInput(benchmark::State& state) {
  const Scenario s = state.range(0) == 1 ? testing::PaperScenario1() : testing::PaperScenario2();
  const LyapunovFunction L(s);
  const StateVector x = InitialState(s);
  ControllerWorkspace ws(2);
  ControlInput input;
  const int robot = static_cast<int>(state.range(1));
  for (auto _ : state) {
    const bool ok = ShareInput(L, robot, x, &ws, &input);
    benchmark::DoNotOptimize(ok);
    benchmark::DoNotOptimize(input);
  }
}
BENCHMARK(BM_PaperShareInput)->ArgNames({"scenario", "robot"})->ArgsProduct({{1, 2}, {0, 1}});

// Paper scenario 1 for 200 s at a 1 ms RK4 step (200 000 steps, 800 000 evaluations of the
// closed loop, every step measured), stop_when_converged off. Argument: 0 = recording off
// (target < 0.2 s), 1 = a trace row every 0.1 s (2 001 rows).
void BM_SimulatePaperScenario1(benchmark::State& state) {
  Scenario s = testing::PaperScenario1();
  s.integration.step_s = 0.001;
  s.integration.t_max_s = 200.0;
  s.integration.record_interval_s = 0.1;
  s.integration.stop_when_converged = false;
  SimulationHooks hooks;
  hooks.record = state.range(0) == 1;
  for (auto _ : state) {
    const SimulationResult r = Simulate(s, hooks);
    benchmark::DoNotOptimize(r.summary.final_L);
    if (r.steps != 200000u) state.SkipWithError("unexpected step count");
  }
}
BENCHMARK(BM_SimulatePaperScenario1)
    ->ArgName("record")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace mocam::core

BENCHMARK_MAIN();
