// Unit tests of the FV side of the open boundaries (solver/fv, no OpenFOAM needed): the steady
// weir's lattice (the mesh starts at the inlet line, the sink's cells are outflow), the two
// subsetMesh passes and their renumbering, the patches and conditions written, the [steady]
// plan, the mass balance and the steady rule on synthetic series, and the refusals.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "fv/foam_case.hpp"
#include "fv/grid.hpp"
#include "fv/plan.hpp"
#include "fv/weir_series.hpp"
#include "input/case_file.hpp"

namespace fs = std::filesystem;
using namespace nappe;
using namespace nappe::fv;

namespace {

Case steady_weir() { return load_case(std::string(NAPPE_SOURCE_DIR) + "/validation/weir_steady/case.toml"); }

std::string slurp(const fs::path& f) {
  std::ifstream in(f);
  return {std::istreambuf_iterator<char>(in), {}};
}

}  // namespace

TEST(FvOpen, SteadyWeirLatticeStartsAtTheInletAndDropsTheSink) {
  const Case c = steady_weir();
  const Grid g = make_grid(c, 0.02);
  EXPECT_TRUE(g.inlet);
  EXPECT_NEAR(g.x0, -0.8, 1e-12);   // the inlet buffer's line x1, not the domain's -1.05
  EXPECT_NEAR(g.x1(), 0.8, 1e-12);  // the domain's right side, not the solids' 0.03
  EXPECT_NEAR(g.y0, -0.1, 1e-12);   // the solids' bottom
  ASSERT_TRUE(g.has_outlet());
  // Under the nappe, below the sink's top y = 0.1: outflow, not in the mesh; above it: fluid.
  EXPECT_TRUE(g.outflow[g.index(g.column(0.41), g.row(0.05))]);
  EXPECT_FALSE(g.is_fluid(g.column(0.41), g.row(0.05)));
  EXPECT_TRUE(g.is_fluid(g.column(0.41), g.row(0.11)));
  // The plate stays solid, not outflow, where the sink's rect covers it.
  EXPECT_FALSE(g.outflow[g.index(g.column(0.01), g.row(0.05))]);
  EXPECT_FALSE(g.is_fluid(g.column(0.01), g.row(0.05)));
}

TEST(FvOpen, TwoSubsetPassesRenumberTheKeptCells) {
  const Grid g = make_grid(steady_weir(), 0.02);
  const auto passes = subset_passes(g);
  ASSERT_EQ(passes.size(), 2u);
  EXPECT_EQ(passes[0].patch, "outlet");
  EXPECT_EQ(passes[1].patch, "walls");
  const std::size_t n = g.fluid.size(), n_out = std::size_t(std::count(g.outflow.begin(), g.outflow.end(), 1));
  EXPECT_EQ(passes[0].cells.size(), n - n_out);
  EXPECT_EQ(passes[1].cells.size(), g.fluid_cells());
  // The second pass's labels count the cells the first kept: every label lies below that count,
  // and the first fluid cell's label is the number of kept cells before it.
  EXPECT_LT(passes[1].cells.back(), passes[0].cells.size());
  std::size_t first_fluid = 0, kept_before = 0;
  while (!g.fluid[first_fluid]) kept_before += g.outflow[first_fluid++] ? 0 : 1;
  EXPECT_EQ(passes[1].cells.front(), kept_before);
}

TEST(FvOpen, PatchesAndConditionsOfTheOpenBoundaries) {
  const Case c = steady_weir();
  const Grid g = make_grid(c, 0.02);
  const Plan p = make_plan(c, g, c.t_end);
  const fs::path d = fs::temp_directory_path() / "nappe_fv_test_open";
  fs::remove_all(d);
  write_case(d, c, g, p, FoamSettings{});
  std::vector<std::size_t> cells;
  for (std::size_t k = 0; k < g.fluid.size(); ++k)
    if (g.fluid[k]) cells.push_back(k);
  write_initial_fields(d, c, g, cells);
  const std::string mesh = slurp(d / "system/blockMeshDict"), U = slurp(d / "0/U"), p_rgh = slurp(d / "0/p_rgh");
  EXPECT_NE(mesh.find("inlet        { type patch; faces ( (0 4 7 3) ); }"), std::string::npos);
  EXPECT_NE(mesh.find("outlet       { type patch; faces ( ); }"), std::string::npos);
  EXPECT_NE(mesh.find("walls        { type wall;  faces ( (2 6 5 1) (1 5 4 0) ); }"), std::string::npos);
  // q = 0.0594 m^2/s through a slab 2 cm thick.
  EXPECT_NE(U.find("variableHeightFlowRateInletVelocity; flowRate constant 0.001188"), std::string::npos) << U;
  EXPECT_NE(p_rgh.find("outlet       { type prghPressure; p uniform 0;"), std::string::npos);
  const std::string cd = slurp(d / "system/controlDict");
  EXPECT_NE(cd.find("name inlet; operation sum; fields (alphaPhi0.water);"), std::string::npos);
  EXPECT_NE(cd.find("name outlet; operation sum; fields (alphaPhi0.water);"), std::string::npos);
}

TEST(FvOpen, SteadyPlanWatchesTheWeirColumnsInSegments) {
  const Case c = steady_weir();
  const Grid g = make_grid(c, 0.02);
  const Plan p = make_plan(c, g, 3.0);
  ASSERT_EQ(p.steady_columns, (std::vector<std::string>{"h0_gauge", "q_section"}));
  // Segments end every window (0.5 s) from two windows on, and at t_end.
  for (double t : {1.0, 1.5, 2.0, 2.5, 3.0})
    EXPECT_TRUE(std::any_of(p.field_times.begin(), p.field_times.end(), [&](double x) {
      return std::abs(x - t) < 1e-9;
    })) << t;
  Case bad = c;
  bad.steady.metrics = {"weir.cd"};
  EXPECT_THROW(make_plan(bad, g, 3.0), CaseError);
}

TEST(FvOpen, RefusesWhatItCannotWrite) {
  Case c = steady_weir();
  c.boundaries[0].params["mode"] = std::string("level");
  EXPECT_THROW(make_grid(c, 0.02), CaseError);
  c = steady_weir();
  c.boundaries.push_back(c.boundaries[0]);
  EXPECT_THROW(make_grid(c, 0.02), CaseError);
}

TEST(FvOpen, MassBalanceAndSteadyRuleOnSyntheticSeries) {
  // 1 m^2 stored, 0.1 m^2/s in, 0.08 m^2/s out, per 0.01 s step: stored grows by 0.02 m^2/s.
  Flows f;
  for (int k = 1; k <= 100; ++k) {
    const double t = 0.01 * k;
    f.t.push_back(t);
    f.in.push_back(0.1 * t);
    f.out.push_back(0.08 * t);
    f.stored.push_back(1.0 + 0.02 * t);
  }
  auto m = mass_balance(f);
  EXPECT_NEAR(m["volume_in"], 0.099, 1e-12);
  EXPECT_NEAR(m["mass_balance_error"], 0.0, 1e-12);
  f.stored.back() += 1e-3;  // a leak shows
  EXPECT_NEAR(mass_balance(f)["mass_balance_error"], 1e-3 / (1.0 + 0.02 * 0.01 + 0.099), 1e-9);
  EXPECT_NEAR(f.out_at(0.505), 0.08 * 0.5, 1e-12);

  // The steady rule: h0 settles as 0.1 (1 + e^(-t/0.3)), q holds; window 0.5 s, 0.2 %.
  Plan plan;
  plan.steady_columns = {"h0_gauge", "q_section"};
  Case c = steady_weir();
  std::vector<Sample> s{Sample{}};
  for (int k = 1; k <= 600; ++k) {
    Sample x{};
    x.t = 0.01 * k;
    x.h0 = 0.1 * (1 + std::exp(-x.t / 0.3));
    x.q = 0.06 * (1 + 0.01 * std::exp(-x.t / 0.3));
    x.vin = 0.06 * x.t;  // the stored water holds: what comes in goes out
    x.vout = x.vin;
    x.vstored = 0.25;
    s.push_back(x);
  }
  SteadyReading reading;
  const double t_steady = weir_steady_time(c, plan, s, reading);
  EXPECT_TRUE(std::isfinite(t_steady));
  EXPECT_LT(reading.change, 0.002);
  EXPECT_NEAR(reading.storage_rate, 0.0, 1e-12);
  EXPECT_GT(t_steady, 1.5);  // e^(-t/0.3) must fall to ~1e-3 of the level
  EXPECT_LT(t_steady, 3.0);
}
