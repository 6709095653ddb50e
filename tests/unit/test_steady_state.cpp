// The [steady] rule (run/steady_state.hpp) on synthetic series fed to the monitor as a run
// does, one sample per 0.01 s: a settling decay, a ramp, sloshing that two window means
// straddle, a pool that still fills while its gauge looks settled, a column that never moves;
// and the [steady] keys that could never fire or would fire trivially.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "input/case_file.hpp"
#include "model/case_error.hpp"
#include "run/steady_state.hpp"

namespace {

using namespace nappe;

constexpr double kPi = 3.14159265358979323846;

// A case with one metric "p.q", window 0.5 s, the default tolerances; `open`: with an inlet
// (rule 3 applies).
Case steady_case(bool open) {
  std::string text =
      "name = \"s\"\n[time]\nt_end = 10\n[[water]]\nrect = [0, 0, 1, 1]\n[steady]\nmetrics = [\"p.q\"]\n"
      "window = 0.5\n";
  Case c = parse_case_string(text, "s.toml");
  if (open) c.boundaries.push_back(TypedTable{"inlet", "pump", {}, {}});
  return c;
}

using Series = std::function<double(double)>;

// Feeds the monitor the metric and, for the ledger, a throughput of 1 kg/m/s and the stored
// mass (the fluid's mass less its initial; none: 0) to t_end; returns t_steady (-1: never) and
// the last readings in `m`.
double steady_time(const Series& metric, const Series& stored, double t_end, bool open, Metrics* m = nullptr) {
  const Case c = steady_case(open);
  SteadyMonitor mon(c, {"t", "p.q"});
  Scene scene;
  NeighbourGrid grid;
  SchemeParams sp;
  TaitEOS eos;
  MassLedger ledger;
  for (int k = 1; k * 0.01 <= t_end + 1e-9; ++k) {
    const double t = k * 0.01;
    ledger.mass_in = t;
    ledger.mass_out = ledger.mass_in - (stored ? stored(t) : 0.0);
    std::vector<double> row{t, metric(t)};
    mon.sample(ProbeContext{c, scene, scene.particles, grid, sp, eos, t, k, &ledger}, row);
    if (mon.reached()) break;
  }
  if (m) mon.finish(ProbeContext{c, scene, scene.particles, grid, sp, eos, t_end, 0, &ledger}, *m);
  return mon.reached() ? mon.t_steady() : -1;
}

// A small, fast noise (period 0.03 s, 0.1 %): what a settled gauge reads from particles.
double noise(double t) { return 1e-3 * std::sin(2 * kPi * t / 0.03); }

TEST(SteadyRule, ADecaySettlesWhenItsWindowMeansAgree) {
  // 1 + 0.5 exp(-t): the means over (t - 1, t - 0.5] and (t - 0.5, t] differ by
  // 0.5 e^-t 2 (e^0.5 - 1)^2 = 0.421 e^-t, below 0.002 (relative to ~1) once t > 5.35 s.
  const double ts = steady_time([](double t) { return 1.0 + 0.5 * std::exp(-t) + noise(t); }, nullptr, 10, false);
  EXPECT_GT(ts, 5.25);
  EXPECT_LT(ts, 5.45);
}

TEST(SteadyRule, ARampNeverSettles) {
  EXPECT_EQ(steady_time([](double t) { return 1.0 + 0.1 * t + noise(t); }, nullptr, 10, false), -1.0);
}

TEST(SteadyRule, SloshingIsNotSteadyEvenWhenTheWindowMeansAgree) {
  // Period 0.5 s = W, 8 % swing: each window holds one whole period, so its mean is 1 and the
  // means agree to round-off at every sample; the quarter means span ~7 %.
  Metrics m;
  const auto slosh = [](double t) { return 1.0 + 0.08 * std::sin(2 * kPi * t / 0.5); };
  EXPECT_EQ(steady_time(slosh, nullptr, 6, false, &m), -1.0);
  EXPECT_LT(m["steady_change"], 1e-9);
  EXPECT_GT(m["steady_fluctuation"], 0.05);
  // The same, decaying: steady once the swing's quarter means span < 2 %.
  const auto decaying = [](double t) { return 1.0 + 0.08 * std::exp(-t / 2) * std::sin(2 * kPi * t / 0.5); };
  const double ts = steady_time(decaying, nullptr, 10, false);
  EXPECT_GT(ts, 2.0);
  EXPECT_LT(ts, 6.0);
}

TEST(SteadyRule, APoolThatStillFillsIsNotSteady) {
  // The gauge is settled, but the stored mass rises by 4 % of the throughput: rule 3.
  Metrics m;
  const auto gauge = [](double t) { return 1.0 + noise(t); };
  const auto filling = [](double t) { return 0.04 * t; };
  EXPECT_EQ(steady_time(gauge, filling, 6, true, &m), -1.0);
  EXPECT_NEAR(m["storage_rate"], 0.04, 1e-6);
  // Storage still, the same gauge: steady at 2 W.
  EXPECT_NEAR(steady_time(
                  gauge, [](double) { return 0.3; }, 6, true, &m),
              1.0, 1e-9);
  EXPECT_NEAR(m["storage_rate"], 0.0, 1e-9);
  // Without open boundaries the storage is not read.
  EXPECT_NEAR(steady_time(gauge, filling, 6, false), 1.0, 1e-9);
}

TEST(SteadyRule, AColumnThatNeverMovedGivesNoVerdict) {
  Metrics m;
  EXPECT_EQ(steady_time([](double) { return 3.0; }, nullptr, 5, false, &m), -1.0);
  EXPECT_TRUE(std::isnan(m["steady_change"]));
}

TEST(SteadyRule, RefusesAMetricThatIsNotAColumn) {
  Case c = parse_case_string(
      "name = \"s\"\n[[water]]\nrect = [0, 0, 1, 1]\n[steady]\nmetrics = [\"weir.q\"]\nwindow "
      "= 0.2\n",
      "s.toml");
  EXPECT_THROW(SteadyMonitor(c, {"t", "fluid"}), CaseError);
}

// [steady] tables that could never fire, or would fire trivially: refused when read.
TEST(SteadyRule, RefusesRulesThatCannotFire) {
  const auto read = [](const std::string& steady) {
    return parse_case_string(
        "name = \"s\"\n[time]\nt_end = 2\noutput_interval = 0.01\n[[water]]\nrect = [0, 0, 1, 1]\n[steady]\n" + steady,
        "s.toml");
  };
  EXPECT_NO_THROW(read("metrics = [\"fluid\"]\nwindow = 0.5\nmin_time = 1.0\n"));
  EXPECT_THROW(read("metrics = [\"t\"]\n"), CaseError);                       // the time column
  EXPECT_THROW(read("metrics = [\"fluid\"]\nmin_time = 3.0\n"), CaseError);   // after t_end
  EXPECT_THROW(read("metrics = [\"fluid\"]\nwindow = 1.5\n"), CaseError);     // 2 W > t_end
  EXPECT_THROW(read("metrics = [\"fluid\"]\nwindow = 0.02\n"), CaseError);    // < 4 output intervals
  EXPECT_THROW(read("metrics = [\"fluid\"]\nfluctuation = 0\n"), CaseError);  // must be > 0
  EXPECT_THROW(read("metrics = [\"fluid\"]\nstorage = -0.01\n"), CaseError);
}

}  // namespace
