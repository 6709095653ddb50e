// nappe_bench: the cost of the two hot pieces of one right-hand-side evaluation (docs/design.md: "the hot
// loop is one place"), at 10^4 and 10^5 fluid particles: a water column at rest in hydrostatic
// equilibrium (docs/method.md section 3) in a box of hybrid walls (docs/method.md section 4: interface layer plus
// two dummy layers, spaced dx), the paper's kernel at h = dx, Rusanov density diffusion.
//   BM_NeighbourRebuild  one NeighbourGrid::rebuild (cell sort of an already sorted set, as in
//                        the run loop, which re-sorts every step)
//   BM_EvaluateRates     one evaluate_rates (wall pressure + fused pair loop)
// Counters: particle_updates/s (fluid particles per second), pair_interactions/s (pairs within
// the support seen from fluid particles, as summary.json counts them).
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "particles/neighbour_grid.hpp"
#include "physics/rates.hpp"
#include "walls/wall_model.hpp"

namespace {

using namespace nappe;

struct Tank {
  SchemeParams sp;
  TaitEOS eos;
  Particles ps;
  std::size_t fluid = 0;
  double cell = 0;
};

// nx * ny fluid particles at spacing dx, with walls left, right and below (3 layers).
Tank make_tank(int nx, int ny) {
  Tank T;
  const double dx = 0.01, g = 9.81, H = ny * dx;
  T.sp.dx = T.sp.h = dx;
  T.sp.c0 = 10.0 * std::sqrt(2.0 * g * H);
  T.sp.gx = 0.0;
  T.sp.gy = -g;
  // the hybrid wall's repulsion: its defaults, K = 0.01 b0 gamma / rho0 = 0.01 c0^2 (eq. 11)
  T.sp.wall_gate = 0.75 * dx;
  T.eos = TaitEOS{T.sp.rho0, T.sp.c0, T.sp.gamma};
  const double eta = H;  // fluid rows at y = (j + 1/2) dx, effective surface half a row above the top
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      const double x = (i + 0.5) * dx, y = (j + 0.5) * dx;
      const double rho = T.eos.tait_density(T.sp.rho0 * g * (eta - y));
      T.ps.add(Kind::fluid, x, y, 0.0, 0.0, rho, rho * dx * dx);
    }
  T.fluid = T.ps.size();
  // Solid surfaces at x = -dx/2, x = (nx + 1/2) dx... placed so fluid starts dx from the interface.
  const double x_left = -0.5 * dx, x_right = (nx + 0.5) * dx, y_bottom = -0.5 * dx, top = 1.2 * H;
  const auto wall = [&](double x, double y, int layer, double nxv, double nyv) {
    T.ps.add(layer == 0 ? Kind::wall_interface : Kind::wall_dummy, x, y, 0.0, 0.0, T.sp.rho0, T.sp.rho0 * dx * dx, nxv,
             nyv);
  };
  for (int layer = 0; layer < 3; ++layer) {
    for (double y = y_bottom + dx; y <= top; y += dx) {
      wall(x_left - layer * dx, y, layer, 1.0, 0.0);
      wall(x_right + layer * dx, y, layer, -1.0, 0.0);
    }
    for (double x = x_left - layer * dx; x <= x_right + layer * dx + 1e-9; x += dx)
      wall(x, y_bottom - layer * dx, layer, 0.0, 1.0);
  }
  // support + skin, as run_case (skin: the case key discretisation.neighbour_skin, default 0.5 h;
  // NAPPE_BENCH_SKIN overrides it, to measure its cost)
  const char* skin = std::getenv("NAPPE_BENCH_SKIN");
  T.cell = 3.0 * T.sp.h + (skin ? std::atof(skin) : 0.5) * T.sp.h;
  return T;
}

Tank make_tank_for(std::int64_t n_fluid) {
  const int side = static_cast<int>(std::lround(std::sqrt(double(n_fluid))));
  return make_tank(side, side);
}

void BM_NeighbourRebuild(benchmark::State& state) {
  Tank T = make_tank_for(state.range(0));
  NeighbourGrid grid;
  grid.rebuild(T.ps, T.cell);
  for (auto _ : state) {
    grid.rebuild(T.ps, T.cell);
    benchmark::DoNotOptimize(T.ps.x.data());
  }
  state.counters["fluid"] = double(T.fluid);
  state.counters["particles"] = double(T.ps.size());
  state.counters["particle_updates/s"] =
      benchmark::Counter(double(T.fluid), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["threads"] = omp_get_max_threads();
}

void BM_EvaluateRates(benchmark::State& state) {
  Tank T = make_tank_for(state.range(0));
  NeighbourGrid grid;
  grid.rebuild(T.ps, T.cell);
  StageFields sf;
  Rates rates;
  std::uint64_t pairs = evaluate_rates(T.ps, grid, T.sp, T.eos, sf, rates);  // warm-up, sizes buffers
  double total_pairs = 0;
  for (auto _ : state) {
    pairs = evaluate_rates(T.ps, grid, T.sp, T.eos, sf, rates);
    total_pairs += double(pairs);
    benchmark::DoNotOptimize(rates.du.data());
  }
  state.counters["fluid"] = double(T.fluid);
  state.counters["pairs/particle"] = double(pairs) / double(T.fluid);
  state.counters["pair_interactions/s"] = benchmark::Counter(total_pairs, benchmark::Counter::kIsRate);
  state.counters["particle_updates/s"] =
      benchmark::Counter(double(T.fluid), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["threads"] = omp_get_max_threads();
}

BENCHMARK(BM_NeighbourRebuild)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_EvaluateRates)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
