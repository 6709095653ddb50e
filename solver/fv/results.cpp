// The FV run folder (results.hpp): the same metrics as the SPH weir_rating and first_contact
// probes (solver/probes/weir_rating.cpp, first_contact.cpp), computed from OpenFOAM's
// samples:
//   h0, q, h0_volume     means over the samples in the last `window` seconds;
//   q_volume             (V_downstream(t1) - V_downstream(first sample in window)) / time;
//   q_rehbock, q_error   Rehbock at the measured h0;
//   reservoir_pressure_error at the last sample;
//   first_contact        first time step at which a cell of the band holds alpha >= 0.5; with a
//                        body (t_impact of the weir): the first written alpha.water from then on
//                        in which the connected alpha >= 0.5 region holding the point reaches
//                        the band.
#include "fv/results.hpp"

#include <cmath>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "fv/foam_io.hpp"
#include "fv/measure.hpp"
#include "fv/weir_series.hpp"
#include "io/checked_file.hpp"
#include "probes/measures.hpp"
#include "run/steady_state.hpp"
#include "version.hpp"

namespace fs = std::filesystem;

namespace nappe::fv {

namespace {

using Metrics = std::map<std::string, double>;

nlohmann::json num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

// The case's checks on metrics the FV run has (informational: they never change the exit code).
nlohmann::json checks_json(const Case& c, const Metrics& m) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& ck : c.checks) {
    if (!ck.only_wall.empty()) continue;  // about the SPH's wall treatments
    if (ck.max_dx > 0 && c.dx > ck.max_dx * (1 + 1e-9)) continue;
    if (ck.min_dx > 0 && c.dx < ck.min_dx * (1 - 1e-9)) continue;
    auto it = m.find(ck.metric);
    if (it == m.end()) continue;
    const double v = it->second;
    bool pass = std::isfinite(v);
    if (ck.has_min) pass = pass && v >= ck.min;
    if (ck.has_max) pass = pass && v <= ck.max;
    if (ck.has_reference && ck.tolerance > 0) pass = pass && std::abs(v - ck.reference) <= ck.tolerance;
    if (ck.has_reference && ck.rel_tolerance > 0) pass = pass && std::abs(v / ck.reference - 1) <= ck.rel_tolerance;
    nlohmann::json j{{"name", ck.metric},
                     {"value", num(v)},
                     {"unit", ck.unit},
                     {"label", ck.label},
                     {"profile", kCheckProfileNames[int(ck.profile)]},
                     {"pass", pass}};
    if (ck.has_min) j["min"] = ck.min;
    if (ck.has_max) j["max"] = ck.max;
    if (ck.has_reference) j["reference"] = ck.reference;
    out.push_back(j);
  }
  return out;
}

Lattice lattice_of(const Grid& g, const std::vector<std::size_t>& cells, const std::vector<double>& v) {
  Lattice a(std::size_t(g.nx) * g.ny, NAN);
  for (std::size_t k = 0; k < cells.size() && k < v.size(); ++k) a[cells[k]] = v[k];
  return a;
}

// The first written alpha.water at or after t_any (the band's first alpha >= 0.5) in which the
// connected water region of the contact's body reaches the band; NaN if none does. Resolved to
// the interval at which the body fields are written (FoamSettings::contact_interval).
double body_contact_time(const Grid& g, const std::vector<std::size_t>& cells, const fs::path& foam_dir,
                         const ContactPlan& k, double t_any) {
  for (const auto& [t, dir] : time_dirs(foam_dir)) {
    if (t < t_any - 1e-9 || !fs::exists(dir / "alpha.water")) continue;
    const Lattice a = lattice_of(g, cells, read_internal_field(dir / "alpha.water", cells.size()));
    const double x = k.body == "point" ? k.px : NAN;
    if (mask_reaches(g, connected_water(g, a, x, k.py), k.x0, k.y0, k.x1, k.y1)) return t;
  }
  return NAN;
}

}  // namespace

std::vector<std::size_t> read_cell_map(const fs::path& foam_dir, const Grid& g) {
  const std::vector<double> C = read_internal_field(foam_dir / "0" / "C");
  std::vector<std::size_t> cells(C.size() / 3);
  for (std::size_t k = 0; k < cells.size(); ++k) {
    const double x = C[3 * k], y = C[3 * k + 1];
    const int i = int(std::floor((x - g.x0) / g.dx)), j = int(std::floor((y - g.y0) / g.dx));
    if (!g.is_fluid(i, j) || std::abs(g.xc(i) - x) > 1e-6 * g.dx || std::abs(g.yc(j) - y) > 1e-6 * g.dx)
      throw std::runtime_error(fmt::format("OpenFOAM cell {} at ({}, {}) is not a fluid cell of the lattice", k, x, y));
    cells[k] = g.index(i, j);
  }
  if (cells.size() != g.fluid_cells())
    throw std::runtime_error(
        fmt::format("the mesh has {} cells, the lattice {} fluid cells", cells.size(), g.fluid_cells()));
  return cells;
}

namespace {

// The weir's files: rating.csv, fv_probes.csv, rehbock_curve.csv, and the reservoir's wall
// pressure against hydrostatic at the last sample (reservoir_pressure.csv).
void write_weir_files(const Case& c, const Grid& g, const WeirPlan& w, const FoamSettings& s,
                      const std::vector<Sample>& samples, const WallColumn& wall, double t_last, const fs::path& out) {
  const double gr = c.gravity, top = g.y1();
  TextFile r((out / "rating.csv").string()), pr((out / "fv_probes.csv").string());
  r << "t,h0,q,q_rehbock,q_volume,h0_volume\n";
  pr << "t,q_section,q_volume,h0_gauge,h0_volume,q_rehbock,volume_downstream,reservoir_pressure_error\n";
  for (const auto& x : samples) {
    r << fmt::format("{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g}\n", x.t, x.h0, x.q, x.qr, x.qv, x.h0v);
    pr << fmt::format("{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g}\n", x.t, x.q, x.qv, x.h0, x.h0v, x.qr,
                      x.vol, x.p_err);
  }
  r.close();
  pr.close();
  std::vector<double> heads;
  for (const auto& x : samples) heads.push_back(x.h0);
  write_rehbock_curve((out / "rehbock_curve.csv").string(), w.crest, gr, heads);
  TextFile rp((out / "reservoir_pressure.csv").string());
  rp << "# t = " << t_last << " s, column x = " << g.xc(g.column(w.wall_x + 1.5 * g.dx)) << " m, eta = " << wall.eta
     << " m\ny,p,p_hydrostatic\n";
  for (std::size_t k = 0; k < wall.y.size(); ++k) {
    const double y = wall.y[k];
    const double ph = std::isfinite(wall.eta) && y <= wall.eta
                          ? s.rho_air * gr * (top - wall.eta) + c.rho0 * gr * (wall.eta - y)
                          : s.rho_air * gr * (top - y);
    rp << fmt::format("{:.6g},{:.6g},{:.6g}\n", y, wall.p[k], ph);
  }
  rp.close();
}

// The weir: columns and volumes every sample interval, their metrics and files; with [steady],
// the metrics of the window that ends when the flow became steady (the SPH run stops there);
// with open boundaries, the mass balance. Returns the time of the last sample (0 without one).
double weir_results(const Case& c, const Grid& g, const Plan& plan, const FoamSettings& s, const fs::path& foam_dir,
                    const fs::path& out, Metrics& m) {
  const WeirPlan& w = plan.weir;
  const Flows flows = read_flows(g, foam_dir);
  WallColumn wall;
  std::vector<Sample> samples = weir_samples(c, g, plan, s, foam_dir, flows, &wall);
  double t1 = samples.back().t;
  if (!plan.steady_columns.empty()) {
    SteadyReading reading;
    const double t_steady = weir_steady_time(c, plan, samples, reading);
    steady_metrics(t_steady, reading, m);
    if (std::isfinite(t_steady)) t1 = t_steady;
  }
  std::vector<WeirSample> window;
  for (const auto& x : samples)
    if (x.t <= t1 + 1e-9) window.push_back({x.t, x.q, x.h0, x.h0v, x.vol, x.vout});
  weir_window_metrics(window, t1, w.window, w.crest, c.gravity, w.has_q_reference ? &w.q_reference : nullptr, m);
  m["reservoir_pressure_error"] = samples.back().p_err;
  for (const auto& [k, v] : mass_balance(flows)) m[k] = v;
  write_weir_files(c, g, w, s, samples, wall, samples.back().t, out);
  return samples.back().t;
}

// First contact: max alpha over the band, every time step; with a body, from alpha.water.
// Returns the last time sampled (0 without a sample).
double contact_results(const Grid& g, const Plan& plan, const std::vector<std::size_t>& cells, const fs::path& foam_dir,
                       Metrics& m) {
  double t_last = 0;
  for (const auto& k : plan.contacts) {
    const Series sc = read_series(foam_dir, k.zone, "volFieldValue.dat");
    double t_hit = NAN;
    for (std::size_t n = 0; n < sc.t.size(); ++n)
      if (!sc.rows[n].empty() && sc.rows[n].back() >= 0.5) {
        t_hit = sc.t[n];
        break;
      }
    if (k.body != "any" && std::isfinite(t_hit)) t_hit = body_contact_time(g, cells, foam_dir, k, t_hit);
    m[k.metric] = t_hit;
    if (!sc.t.empty()) t_last = std::max(t_last, sc.t.back());
  }
  return t_last;
}

// Whole fields: the free-surface contour at every field time (free_surface.csv) and the nappe
// profiles at the profile times (nappe_profiles.csv, nappe_profile.csv). Returns the last field
// time read; t_last_profile: the last profile's time (NaN without one).
double field_results(const Grid& g, const Plan& plan, const std::vector<std::size_t>& cells, const fs::path& foam_dir,
                     const fs::path& out, double& t_last_profile) {
  TextFile fsurf((out / "free_surface.csv").string());
  fsurf << "t,x0,y0,x1,y1\n";
  TextFile all((out / "nappe_profiles.csv").string()), last((out / "nappe_profile.csv").string());
  if (!plan.profile_times.empty()) {
    all << "t,x,y_lower,y_upper\n";
    last << "x,y_lower,y_upper\n";
  }
  std::vector<double> times = plan.field_times;
  times.insert(times.begin(), 0.0);
  double t_last = 0;
  t_last_profile = NAN;
  std::vector<ProfileRow> last_rows;
  for (double t : times) {
    const fs::path d = time_dir(foam_dir, t);
    if (d.empty() || !fs::exists(d / "alpha.water")) continue;
    t_last = std::max(t_last, t);
    const Lattice a = lattice_of(g, cells, read_internal_field(d / "alpha.water", cells.size()));
    for (const auto& sgm : contour(g, a))
      fsurf << fmt::format("{:.6g},{:.6g},{:.6g},{:.6g},{:.6g}\n", t, sgm[0], sgm[1], sgm[2], sgm[3]);
    bool profile_time = false;
    for (double tp : plan.profile_times) profile_time = profile_time || std::abs(tp - t) <= 1e-9 * std::max(1.0, t);
    if (!profile_time) continue;
    const auto rows = nappe_profile(g, a, plan.profile_x0, plan.profile_x1);
    for (const auto& r : rows) all << fmt::format("{:.6g},{:.6g},{:.6g},{:.6g}\n", t, r.x, r.y_lower, r.y_upper);
    t_last_profile = t;
    last_rows = rows;
  }
  for (const auto& r : last_rows) last << fmt::format("{:.6g},{:.6g},{:.6g}\n", r.x, r.y_lower, r.y_upper);
  fsurf.close();
  if (!plan.profile_times.empty()) {  // only then are the profiles written
    all.close();
    last.close();
  }
  return t_last;
}

void write_fv_summary(const Case& c, const Grid& g, const Plan& plan, const FoamSettings& s, const RunInfo& info,
                      const Metrics& m, double t_last_profile, const fs::path& out) {
  nlohmann::json j;
  j["case"] = c.name;
  j["method"] = "fv-vof";
  j["solver"] = "OpenFOAM interFoam " + info.openfoam_version;
  j["version"] = kVersion;
  j["commit"] = kGitCommit;
  j["status"] = info.status;
  if (!info.diagnosis.empty()) j["diagnosis"] = info.diagnosis;
  j["dx"] = g.dx;
  j["t_end"] = c.t_end;
  j["threads"] = info.np;
  j["np"] = info.np;
  j["cells"] = info.cells;
  j["mesh"] = {{"x0", g.x0}, {"y0", g.y0}, {"x1", g.x1()}, {"y1", g.y1()}, {"nx", g.nx}, {"ny", g.ny}};
  j["settings"] = {{"max_co", s.max_co},   {"max_alpha_co", s.max_alpha_co},
                   {"max_dt", s.max_dt},   {"sample_interval", s.sample_interval},
                   {"rho_air", s.rho_air}, {"nu_water", s.nu_water},
                   {"nu_air", s.nu_air},   {"sigma", 0.0}};
  j["steps"] = info.steps;
  j["wall_seconds"] = info.wall_seconds;
  j["cpu_seconds"] = info.cpu_seconds;
  j["field_times"] = plan.field_times;
  if (std::isfinite(t_last_profile)) j["profile_time"] = t_last_profile;
  j["skipped_probes"] = plan.skipped;
  j["metrics"] = nlohmann::json::object();
  for (const auto& [k, v] : m) j["metrics"][k] = num(v);
  j["checks"] = checks_json(c, m);
  write_file((out / "summary.json").string(), j.dump(2) + "\n");
}

}  // namespace

Metrics write_results(const Case& c, const Grid& g, const Plan& plan, const FoamSettings& s,
                      const std::vector<std::size_t>& cells, const fs::path& foam_dir, const fs::path& out,
                      const RunInfo& info) {
  Metrics m;
  double t_last = plan.has_weir ? weir_results(c, g, plan, s, foam_dir, out, m) : 0.0;
  t_last = std::max(t_last, contact_results(g, plan, cells, foam_dir, m));
  double t_last_profile = NAN;
  t_last = std::max(t_last, field_results(g, plan, cells, foam_dir, out, t_last_profile));
  m["t_reached"] = t_last;
  write_fv_summary(c, g, plan, s, info, m, t_last_profile, out);
  return m;
}

}  // namespace nappe::fv
