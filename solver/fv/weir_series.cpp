// The weir's FV time series, the open boundaries' flows and the steady rule (weir_series.hpp).
#include "fv/weir_series.hpp"

#include <algorithm>
#include <cmath>

#include "fv/foam_io.hpp"
#include "fv/measure.hpp"
#include "probes/measures.hpp"
#include "run/steady_state.hpp"

namespace fs = std::filesystem;

namespace nappe::fv {

namespace {

// Samples of the columns probe at each time: the column's alpha, u, p in plan order.
struct ColumnData {
  std::vector<double> y, alpha, u, p;
};

ColumnData column_at(const Grid& g, const Plan& plan, const std::string& name, const std::vector<double>& alpha,
                     const std::vector<double>& U, const std::vector<double>& p) {
  ColumnData d;
  std::size_t k = 0;
  for (const auto& c : plan.columns) {
    if (c.name == name) {
      for (std::size_t r = 0; r < c.rows.size(); ++r, ++k) {
        d.y.push_back(g.yc(c.rows[r]));
        d.alpha.push_back(k < alpha.size() ? alpha[k] : NAN);
        d.u.push_back(3 * k < U.size() ? U[3 * k] : NAN);
        d.p.push_back(k < p.size() ? p[k] : NAN);
      }
      return d;
    }
    k += c.rows.size();
  }
  return d;
}

// Value of a series at time t (the sample within half an interval), NaN when none.
double value_at(const Series& s, double t, double tol) {
  for (std::size_t i = 0; i < s.t.size(); ++i)
    if (std::abs(s.t[i] - t) <= tol && !s.rows[i].empty()) return s.rows[i].back();
  return NAN;
}

// The weir at t = 0, from the initial field (function objects first sample after the first step).
Sample initial_weir_sample(const Grid& g, const Plan& plan, double gr) {
  const WeirPlan& w = plan.weir;
  Lattice a0(g.water.begin(), g.water.end());
  std::vector<double> gy, ga;
  for (int j : plan.column("gauge")->rows) {
    gy.push_back(g.yc(j));
    ga.push_back(a0[g.index(plan.column("gauge")->i, j)]);
  }
  Sample z{};
  z.h0 = level(gy, ga, g.dx) - w.crest;
  z.qr = rehbock_discharge(z.h0, w.crest, gr);
  z.vol = water_volume(g, a0, w.plate_x, INFINITY);
  z.h0v = water_volume(g, a0, w.res0, w.res1) / (w.res1 - w.res0) - w.crest;
  z.qv = z.p_err = NAN;
  return z;
}

// Cumulative volume per unit width through a patch: surfaceFieldValue's sum of alphaPhi0 (the
// step's water flux, outward positive) times the step, over a slab dx thick; `sign` -1 for inflow.
std::vector<double> cumulative(const Series& flux, const std::vector<double>& t, double dx, double sign) {
  std::vector<double> v(t.size(), 0.0);
  double sum = 0, t_prev = 0;
  std::size_t j = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    for (; j < flux.t.size() && flux.t[j] <= t[k] * (1 + 1e-12); ++j) {
      if (!flux.rows[j].empty()) sum += sign * flux.rows[j].back() * (flux.t[j] - t_prev) / dx;
      t_prev = flux.t[j];
    }
    v[k] = sum;
  }
  return v;
}

// The sample's value of a steady column (plan.steady_columns).
double steady_value(const Sample& s, const std::string& column) {
  if (column == "q_section") return s.q;
  if (column == "h0_gauge") return s.h0;
  if (column == "q_volume") return s.qv;
  if (column == "h0_volume") return s.h0v;
  return s.qr;  // q_rehbock: make_plan admits no other
}

}  // namespace

double Flows::at(const std::vector<double>& v, double time) const {
  const auto after = std::upper_bound(t.begin(), t.end(), time * (1 + 1e-12));  // t is in step order
  return after == t.begin() ? 0.0 : v[std::size_t(after - t.begin()) - 1];
}

Flows read_flows(const Grid& g, const fs::path& foam_dir) {
  Flows f;
  if (!g.inlet && !g.has_outlet()) return f;
  const Series stored = read_series(foam_dir, "stored", "volFieldValue.dat");
  for (std::size_t k = 0; k < stored.t.size(); ++k) {
    f.t.push_back(stored.t[k]);
    f.stored.push_back(stored.rows[k].empty() ? NAN : stored.rows[k].back() / g.dx);
  }
  f.in = g.inlet ? cumulative(read_series(foam_dir, "inletFlux", "surfaceFieldValue.dat"), f.t, g.dx, -1.0)
                 : std::vector<double>(f.t.size(), 0.0);
  f.out = g.has_outlet() ? cumulative(read_series(foam_dir, "outletFlux", "surfaceFieldValue.dat"), f.t, g.dx, 1.0)
                         : std::vector<double>(f.t.size(), 0.0);
  return f;
}

std::vector<Sample> weir_samples(const Case& c, const Grid& g, const Plan& plan, const FoamSettings& s,
                                 const fs::path& foam_dir, const Flows& flows, WallColumn* wall) {
  const WeirPlan& w = plan.weir;
  const double gr = c.gravity, top = g.y1(), half = 0.5 * s.sample_interval;
  const Series sa = read_series(foam_dir, "columns", "alpha.water"), sU = read_series(foam_dir, "columns", "U"),
               sp = read_series(foam_dir, "columns", "p");
  const Series vd = read_series(foam_dir, "downstream", "volFieldValue.dat"),
               vr = read_series(foam_dir, "reservoir", "volFieldValue.dat");
  std::vector<Sample> samples{initial_weir_sample(g, plan, gr)};
  for (std::size_t n = 0; n < sa.t.size(); ++n) {
    const double t = sa.t[n];
    const std::vector<double> empty;
    const auto& U = n < sU.t.size() ? sU.rows[n] : empty;
    const auto& P = n < sp.t.size() ? sp.rows[n] : empty;
    const ColumnData sec = column_at(g, plan, "section", sa.rows[n], U, P);
    const ColumnData gau = column_at(g, plan, "gauge", sa.rows[n], U, P);
    const ColumnData wal = column_at(g, plan, "wall", sa.rows[n], U, P);
    Sample smp{};
    smp.t = t;
    smp.q = discharge(sec.alpha, sec.u, g.dx);
    smp.h0 = level(gau.y, gau.alpha, g.dx) - w.crest;
    smp.qr = rehbock_discharge(smp.h0, w.crest, gr);
    // Downstream: the water past the plate plus what left through the outlet, as the SPH's.
    smp.vout = flows.out_at(t);
    smp.vin = flows.at(flows.in, t);
    smp.vstored = flows.empty() ? NAN : flows.at(flows.stored, t);
    smp.vol = value_at(vd, t, half) / g.dx + smp.vout;  // volIntegrate over a slab dx thick -> per unit width
    smp.h0v = value_at(vr, t, half) / g.dx / (w.res1 - w.res0) - w.crest;
    smp.qv = (smp.vol - samples.back().vol) / (t - samples.back().t);
    const double eta = level(wal.y, wal.alpha, g.dx);
    smp.p_err = pressure_error(wal.y, wal.p, eta, w.floor, top, c.rho0, s.rho_air, gr, g.dx);
    samples.push_back(smp);
    if (wall) *wall = {wal.y, wal.p, eta};
  }
  return samples;
}

double weir_steady_time(const Case& c, const Plan& plan, const std::vector<Sample>& samples, SteadyReading& last) {
  last = {};
  if (plan.steady_columns.empty()) return NAN;
  SteadySeries series;
  for (std::size_t k = 1; k < samples.size(); ++k) {  // from the first sample after t = 0, as the SPH's
    const Sample& x = samples[k];
    series.t.push_back(x.t);
    series.values.emplace_back();
    for (const auto& col : plan.steady_columns) series.values.back().push_back(steady_value(x, col));
    if (!c.boundaries.empty()) {
      series.stored.push_back(x.vstored);
      series.in.push_back(x.vin);
      series.out.push_back(x.vout);
    }
  }
  return steady_time(c.steady, series, &last);
}

std::map<std::string, double> mass_balance(const Flows& f) {
  if (f.empty()) return {};
  // From the end of the first step (the first stored volume) to the last: stored volume
  // against the fluxes of the steps in between.
  const double in = f.in.back() - f.in.front(), out = f.out.back() - f.out.front();
  const double stored = f.stored.back() - f.stored.front();
  return {{"volume_in", in},
          {"volume_out", out},
          {"volume_stored", stored},
          {"mass_balance_error", (stored - (in - out)) / (f.stored.front() + in)}};
}

}  // namespace nappe::fv
