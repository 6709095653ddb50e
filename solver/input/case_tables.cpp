// The case file's tables of single keys (input/case_tables.hpp): one function per table, each
// key read, documented and (with a writing Reader) written back by the same call.
#include "input/case_tables.hpp"

#include <algorithm>
#include <limits>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "integrators/integrator.hpp"
#include "kernels/kernels.hpp"
#include "walls/wall_model.hpp"

namespace nappe::case_reader {

const toml::table& sub_table(Reader& r, const toml::table& root, const std::string& key) {
  static const toml::table empty;
  const toml::node* n = r.find(root, "", key);
  if (!n) return empty;
  if (!n->is_table()) r.fail(key, n, fmt::format("found {}, expected a table [{}]", show(*n), key));
  return *n->as_table();
}

namespace {

// [physics]
void read_physics(Reader& r, const toml::table& root, Case& c) {
  const auto& ph = sub_table(r, root, "physics");
  r.number(ph, "physics.", "rho0", c.rho0, "kg/m^3", 0, kInf, true, "reference density");
  r.number(ph, "physics.", "gamma", c.gamma, "-", 1, 20, true, "Tait exponent (eq. 4)");
  r.number(ph, "physics.", "gravity", c.gravity, "m/s^2", 0, 1000, false, "gravity, pointing in -y");
  r.number(ph, "physics.", "c0", c.c0, "m/s", 0, kInf, false, "reference sound speed; 0: c0_factor * u_max");
  r.number(ph, "physics.", "c0_factor", c.c0_factor, "-", 1, 1000, false, "c0 = c0_factor * u_max when c0 = 0");
  r.number(ph, "physics.", "u_max", c.u_max, "m/s", 0, kInf, false,
           "expected largest speed; 0: sqrt(2 g H) with H the height of the water (or the initial speed if larger)");
  r.number(ph, "physics.", "nu", c.nu, "m^2/s", 0, 1, false,
           "laminar kinematic viscosity (Morris et al. 1997; walls no-slip); 0: none (water: 1e-6)");
  r.number(ph, "physics.", "body_force_x", c.body_force_x, "m/s^2", -1000, 1000, false,
           "body force per unit mass along +x beside gravity (drives a periodic channel flow, e.g. Poiseuille)");
  r.reject_unknown(ph, "physics.", r.allowed_under("physics."));
}

// [discretisation]
void read_discretisation(Reader& r, const toml::table& root, Case& c) {
  const auto& di = sub_table(r, root, "discretisation");
  r.number(di, "discretisation.", "dx", c.dx, "m", 0, 100, true, "initial particle spacing Delta");
  c.kernel.index = r.choice(di, "discretisation.", "kernel", c.kernel.index, kKernelNames, "smoothing kernel");
  std::string h_defaults;
  for (std::size_t k = 0; k < kKernelNames.size(); ++k)
    h_defaults += fmt::format("{}{} {}", k ? ", " : "", kKernelNames[k], kernel_default_h_over_dx(KernelKind{k}));
  r.number(di, "discretisation.", "h_over_dx", c.h_over_dx, "-", 0, 4, false,
           "smoothing length h / Delta; 0: the kernel's default (" + h_defaults + ")");
  r.boolean(di, "discretisation.", "kernel_table", c.kernel_table,
            "evaluate the kernel from a table in q^2 in the pair loop (relative error < 1e-6); false: exact");
  r.number(di, "discretisation.", "neighbour_skin", c.neighbour_skin, "h", 0.05, 2, false,
           "neighbour lists reach support + skin and serve until a particle has moved skin/2 (Verlet); a particle "
           "moves at most min(skin, h/2)/4 per step (a bound on the step beside the CFL's)");
  std::vector<double> origin{c.lattice_origin[0], c.lattice_origin[1]};
  r.number_list(di, "discretisation.", "lattice_origin", origin, 2, "m", "[x, y]",
                "the lattice's origin: a particle's position (fluid and dummy layers lie on the lattice); with "
                "walls_half_inside a corner of the particles' cells (the particles half a spacing off it)");
  c.lattice_origin = {origin[0], origin[1]};
  r.boolean(di, "discretisation.", "walls_half_inside", c.walls_half_inside,
            "wall layers dx/2, 3dx/2, ... inside the surface and the fluid dx/2 off it (Adami et al. 2012), so that "
            "the fluid's cells end on the drawn surface; each face of a solid thinner than the layers gets them to the "
            "kernel's depth, and viscous walls take Adami's extrapolated velocity; the particles stand dx/2 off the "
            "lattice's lines (surfaces and an inlet's x1 and y0 drawn on lattice_origin + k dx); false: the "
            "interface layer on the surface, the fluid dx off it (the paper's)");
  r.reject_unknown(di, "discretisation.", r.allowed_under("discretisation."));
  // A kernel reaching less than 1.5 dx sees no lattice neighbour (and would make the
  // neighbour grid's cells tiny, the grid huge).
  if (c.h_over_dx > 0 && kernel_support_factor(c.kernel) * c.h_over_dx < 1.5)
    r.fail("discretisation.h_over_dx", di.get("h_over_dx"),
           fmt::format("found {}: the {} kernel would reach {:.3g} dx and see no neighbour; use h_over_dx >= {:.3g} "
                       "(or 0 for the kernel's default)",
                       c.h_over_dx, name_of(c.kernel), kernel_support_factor(c.kernel) * c.h_over_dx,
                       1.5 / kernel_support_factor(c.kernel)));
}

// [scheme] and [wall] (the wall models declare their keys: walls/*_wall.cpp)
void read_scheme(Reader& r, const toml::table& root, Case& c) {
  const auto& sc = sub_table(r, root, "scheme");
  r.member(sc, "scheme.", "wall", c.wall, wall_models(), "wall treatment");
  c.density.index = r.choice(sc, "scheme.", "density", c.density.index, kDensityNames, "density treatment");
  for (std::size_t k = 0; k < kDensityNames.size(); ++k)
    r.record_member(fmt::format("scheme.density = {}", kDensityNames[k]), doc_of(DensityKind{k}));
  r.member(sc, "scheme.", "integrator", c.integrator, integrators(), "time integrator");
  std::string cfl_defaults;
  for (const IntegratorModel* m : integrators().all())
    cfl_defaults += fmt::format("{}{} {:.1f}", cfl_defaults.empty() ? "" : ", ", m->name, m->default_cfl);
  r.number(sc, "scheme.", "cfl", c.cfl, "-", 0, 10, false,
           "CFL number C_n of eq. 15; 0: the integrator's default (" + cfl_defaults + ")");
  r.number(sc, "scheme.", "delta", c.delta, "-", 0, 1, false, "delta-SPH coefficient (density = delta_sph)");
  r.boolean(sc, "scheme.", "diffusion_hydrostatic_correction", c.diffusion_hydrostatic_correction,
            "density diffusion acts on rho_j - rho_i minus its hydrostatic part (Fourtakas et al. 2019); "
            "false: the paper's full difference");
  std::string alpha_defaults;
  for (std::size_t k = 0; k < kDensityNames.size(); ++k)
    alpha_defaults += fmt::format("{}{} {}", k ? ", " : "", kDensityNames[k], default_alpha_of(DensityKind{k}));
  r.number(sc, "scheme.", "artificial_viscosity", c.artificial_viscosity, "-", -1, 10, false,
           "Monaghan alpha; negative: the density treatment's default (" + alpha_defaults + ")");
  r.reject_unknown(sc, "scheme.", r.allowed_under("scheme."));

  const auto& wa = sub_table(r, root, "wall");
  for (const WallModel* m : wall_models().all())  // each wall's keys, as its file declares them
    for (const KeyDecl& d : m->params) {
      double& v = c.wall_params.try_emplace(d.name, d.default_number()).first->second;
      r.number(wa, "wall.", d.name, v, d.unit.c_str(), d.lo, d.hi, d.lo_open, d.doc);
    }
  r.reject_unknown(wa, "wall.", r.allowed_under("wall."));
}

// [time]
void read_time(Reader& r, const toml::table& root, Case& c) {
  const auto& ti = sub_table(r, root, "time");
  r.number(ti, "time.", "t_end", c.t_end, "s", 0, 1e6, true, "simulated end time");
  r.number(ti, "time.", "output_interval", c.output_interval, "s", 0, 1e6, true, "probe sampling interval");
  r.number(ti, "time.", "settle_time", c.settle_time, "s", 0, 1e6, false,
           "damped settling before t = 0 (velocities zeroed after); 0: start as built");
  r.number(ti, "time.", "snapshot_interval", c.snapshot_interval, "s", 0, 1e6, false,
           "VTK snapshot interval; 0: only snapshot_times and the end");
  r.number_list(ti, "time.", "snapshot_times", c.snapshot_times, 0, "s", "times in (0, t_end]",
                "extra snapshot times, hit exactly (beyond a t_end shortened by --t-end or --set: skipped)");
  for (double st : c.snapshot_times)
    if (!(st > 0))
      r.fail("time.snapshot_times", ti.get("snapshot_times"), fmt::format("found {}, times must be > 0", st));
  r.reject_unknown(ti, "time.", r.allowed_under("time."));
}

// [domain], [guard]
void read_domain_and_guard(Reader& r, const toml::table& root, Case& c) {
  const auto& dm = sub_table(r, root, "domain");
  std::vector<double> box;  // given: the case's own box (written back by a writing Reader)
  if (!c.domain_auto) box = {c.domain[0], c.domain[1], c.domain[2], c.domain[3]};
  r.number_list(dm, "domain.", "box", box, 4, "m", "[xmin, ymin, xmax, ymax]",
                "particles leaving it are lost; default: the geometry's bounding box plus 10 %");
  if (!box.empty()) {
    if (!(box[2] > box[0] && box[3] > box[1])) r.fail("domain.box", dm.get("box"), "needs xmax > xmin and ymax > ymin");
    c.domain = {box[0], box[1], box[2], box[3]};
    c.domain_auto = false;
  }
  r.boolean(dm, "domain.", "periodic_x", c.periodic_x,
            "the box's x extent wraps (a particle leaving at xmax enters at xmin; the solids are cut to it); needs "
            "domain.box of a width that is a whole number of dx and at least three neighbour cells, and no open "
            "boundaries");
  r.reject_unknown(dm, "domain.", r.allowed_under("domain."));

  const auto& gu = sub_table(r, root, "guard");
  r.number(gu, "guard.", "max_density_deviation", c.max_density_deviation, "-", 0, 10, true,
           "the run stops with a diagnosis when |rho/rho0 - 1| exceeds this");
  r.reject_unknown(gu, "guard.", r.allowed_under("guard."));
}

// [outcome]: thresholds of the outcome detectors (stability/), observers only
void read_outcome(Reader& r, const toml::table& root, Case& c) {
  const auto& oc = sub_table(r, root, "outcome");
  r.number(oc, "outcome.", "noise_level", c.outcome.noise_level, "p_ref", 0, kInf, true,
           "noisy: rms over the fluid of p - (kernel-smoothed p) above this, p_ref = rho0 u_max^2 / 2");
  r.number(oc, "outcome.", "pairing_distance", c.outcome.pairing_distance, "dx", 0, 1, true,
           "clumped: a particle is paired when its nearest fluid neighbour is closer than this and than half its "
           "second-nearest");
  r.number(oc, "outcome.", "pairing_share", c.outcome.pairing_share, "-", 0, 1, false,
           "clumped: more than this share of the fluid particles paired (see pairing_distance)");
  r.number(oc, "outcome.", "energy_growth", c.outcome.energy_growth, "e_ref", 0, kInf, true,
           "energy_growth: (KE + PE)/M above its t = 0 value by this, e_ref = u_max^2 / 2");
  r.reject_unknown(oc, "outcome.", r.allowed_under("outcome."));
}

}  // namespace

void read_scalar_tables(Reader& r, const toml::table& root, Case& c) {
  r.string(root, "", "name", c.name, "case name, a plain name (runs go to runs/<name>)");
  r.string(root, "", "description", c.description, "what the case checks, in one line");
  read_physics(r, root, c);
  read_discretisation(r, root, c);
  read_scheme(r, root, c);
  read_time(r, root, c);
  read_domain_and_guard(r, root, c);
  read_outcome(r, root, c);
}

namespace {

// A [steady] rule that can fire and cannot fire trivially: no time column, both windows within
// t_end, min_time before t_end, a sample in every quarter window.
void check_steady_can_fire(Reader& r, const toml::table& st, const Case& c) {
  const SteadySpec& s = c.steady;
  if (std::find(s.metrics.begin(), s.metrics.end(), "t") != s.metrics.end())
    r.fail("steady.metrics", st.get("metrics"),
           "found \"t\": the time column always changes; name the probes.csv columns that should settle");
  if (2 * s.window > c.t_end * (1 + 1e-12))
    r.fail("steady.window", st.get("window"),
           fmt::format("found {} s: two consecutive windows ({} s) do not fit in t_end = {} s; shorten the window or "
                       "lengthen time.t_end",
                       s.window, 2 * s.window, c.t_end));
  if (s.min_time > c.t_end)
    r.fail("steady.min_time", st.get("min_time"),
           fmt::format("found {} s, after t_end = {} s: the run could never be steady; allowed: 0 <= min_time <= "
                       "time.t_end",
                       s.min_time, c.t_end));
  if (s.window < 4 * c.output_interval * (1 - 1e-12))
    r.fail("steady.window", st.get("window"),
           fmt::format("found {} s: a quarter window must hold a sample, so the window must be at least 4 output "
                       "intervals (4 x time.output_interval = {} s)",
                       s.window, 4 * c.output_interval));
}

}  // namespace

// [steady]
void read_steady(Reader& r, const toml::table& root, Case& c) {
  const auto& st = sub_table(r, root, "steady");
  SteadySpec& s = c.steady;
  r.document("steady.metrics", "array", "-", "[]", "probes.csv column names, e.g. [\"weir.h0_gauge\"]",
             "the run stops when these columns have settled (empty: it runs to t_end)");
  if (const toml::node* n = r.find(st, "steady.", "metrics")) {
    auto arr = n->as_array();
    if (!arr) r.fail("steady.metrics", n, "expected an array of probes.csv column names, e.g. [\"weir.h0_gauge\"]");
    for (const auto& m : *arr) {
      if (!m.as_string()) r.fail("steady.metrics", &m, "expected column names (strings)");
      s.metrics.push_back(m.as_string()->get());
    }
  }
  r.number(st, "steady.", "window", s.window, "s", 0, kInf, true,
           "the means of each metric over two consecutive windows of this length are compared");
  r.number(st, "steady.", "tolerance", s.tolerance, "-", 0, 1, true,
           "steady when every metric's window mean changed by less than this (relative)");
  r.number(st, "steady.", "fluctuation", s.fluctuation, "-", 0, kInf, true,
           "and when each metric's eight quarter-window means over both windows span less than this of its "
           "mean (no sloshing)");
  r.number(st, "steady.", "storage", s.storage, "-", 0, kInf, true,
           "and, with open boundaries, when the stored fluid's rate of change over both windows is below this "
           "fraction of the throughput");
  r.number(st, "steady.", "min_time", s.min_time, "s", 0, kInf, false, "no steady verdict before this time");
  r.reject_unknown(st, "steady.", r.allowed_under("steady.") + ", metrics");
  if (!s.metrics.empty()) check_steady_can_fire(r, st, c);
}

// file_dx: the dx the case file states (before --dx/--set), the spacing a target check is for.

}  // namespace nappe::case_reader
