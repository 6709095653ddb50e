// A run set up from its case (run/run.hpp): the scheme's parameters, the thread count, the
// scene, the probes (the case's, then the [steady] and outcome monitors), the open boundaries,
// the rate function the integrator calls at every stage, the event times; and --resume, the
// state, clock, counters and the probes' memory taken back from the restart file.
#include "run/run.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <utility>

#include <fmt/format.h>

#include "exec/phase_clock.hpp"
#include "model/case_error.hpp"
#include "run/restart_validation.hpp"
#include "run/steady_state.hpp"
#include "stability/outcome_monitor.hpp"
#include "walls/wall_model.hpp"

namespace nappe {

namespace {

SchemeParams scheme_params(const Case& c, const TaitEOS& eos) {
  SchemeParams sp;
  sp.kernel = c.kernel;
  sp.wall = c.wall;
  sp.density = c.density;
  sp.dx = c.dx;
  sp.h = c.h();
  sp.rho0 = c.rho0;
  sp.c0 = eos.c0;
  sp.gamma = c.gamma;
  sp.gx = 0.0;
  sp.body_force_x = c.body_force_x;
  sp.gy = -c.gravity;
  sp.delta = c.delta;
  sp.kernel_table = c.kernel_table;
  sp.diffusion_hydrostatic_correction = c.diffusion_hydrostatic_correction;
  sp.alpha = c.effective_alpha();
  sp.nu = c.nu;
  sp.wall_params = c.resolved_wall_params();  // each wall's policy reads its own (walls/*_wall.cpp)
  sp.wall_gate = 0.75 * c.dx;
  sp.wall_velocity_extrapolated = c.walls_half_inside && c.nu > 0;  // read only by the laminar viscosity
  return sp;
}

// Sorted event times: probe outputs, snapshots, the end. Each is hit exactly.
std::vector<double> event_times(const Case& c, std::vector<double>& snapshots) {
  std::vector<double> ev;
  const long n_out = static_cast<long>(std::floor(c.t_end / c.output_interval + 1e-9));
  for (long k = 1; k <= n_out; ++k) ev.push_back(k * c.output_interval);
  snapshots.clear();
  for (double s : c.snapshot_times)
    if (s <= c.t_end) snapshots.push_back(s);
  if (c.snapshot_interval > 0) {
    const long n = static_cast<long>(std::floor(c.t_end / c.snapshot_interval + 1e-9));
    for (long k = 1; k <= n; ++k) snapshots.push_back(k * c.snapshot_interval);
  }
  snapshots.push_back(c.t_end);
  ev.insert(ev.end(), snapshots.begin(), snapshots.end());
  std::sort(ev.begin(), ev.end());
  std::vector<double> out;
  for (double t : ev)
    if (out.empty() || t - out.back() > 1e-12 * std::max(1.0, t)) out.push_back(t);
  std::sort(snapshots.begin(), snapshots.end());
  return out;
}

int threads_for(const RunOptions& opt) {
  if (opt.threads > 0) omp_set_num_threads(opt.threads);
  return omp_get_max_threads();
}

}  // namespace

Run::Run(const Case& c, const RunOptions& opt)
    : c_(c), opt_(opt), dir_(opt.out_dir),
      lock_(prepare_output_folder(c, opt.out_dir, {true, opt.force, opt.resume, opt.held_lock_fd})),
      threads_(threads_for(opt)), eos_{c.rho0, c.effective_c0(), c.gamma}, sp_(scheme_params(c, eos_)),
      scene_(build_scene(c, eos_)), ps_(scene_.particles), n_fluid0_(ps_.count(Kind::fluid)),
      n_wall_(ps_.size() - n_fluid0_), mass0_(globals(ps_, c.rho0, c.gravity).mass), skin_(c.neighbour_skin * sp_.h),
      cell_(scene_.support + skin_), cfl_(c.effective_cfl()), integrator_(make_integrator(*c.integrator)),
      vtk_(dir_.string()) {
  if (c.periodic_x) grid_.set_periodic_x(scene_.domain[0], scene_.domain[2] - scene_.domain[0]);
  grid_.rebuild(ps_, cell_);
  k_.flows.next_id = ps_.size();  // the scene's identities are 0 .. n-1
  boundaries_ = make_open_boundaries(c);
  for (const auto& spec : c.probes) probes_.push_back(make_probe(spec, c));
  // [steady]: a probe without columns after the case's, reading their values as they are sampled.
  auto steady_probe = std::make_unique<SteadyMonitor>(c, csv_columns());
  steady_ = steady_probe.get();
  probes_.push_back(std::move(steady_probe));
  // Outcome detectors (stability/): a probe without columns, last, so that restart files carry
  // its state; told directly of lost particles and of a blow-up. They only observe.
  auto outcome_probe = std::make_unique<OutcomeMonitor>(c);
  outcome_ = outcome_probe.get();
  probes_.push_back(std::move(outcome_probe));
  rate_fn_ = [this](Particles& p, Rates& r) {
    {
      const PhaseScope phase(Phase::lists);
      if (!grid_.covers(p, skin_)) outside_skin_ = true;  // the step is done again (integrate)
      else if (check_lists_) check_lists(p);
    }
    k_.pairs += evaluate_rates(p, grid_, sp_, eos_, sf_, r);
    impose_open_boundaries(boundaries_, p, r);  // buffer particles move as their boundary prescribes
    ++k_.evaluations;
  };
  events_ = event_times(c, snapshots_);
}

// --resume: the probes' and open boundaries' memory from the restart file (before any output is
// touched), each refused unless it could be one the run wrote: the probe's (boundary's) own
// check first (state_problem: what load_state needs, the ranges), then loaded and saved again,
// bit for bit the same (a layout that save_state writes).
void Run::restore_states(const Checkpoint& ck) {
  const auto refuse = [&](const std::string& who, const std::string& what) {
    throw CaseError(fmt::format("{}: --resume: {}: refused: the state of {}: {}", c_.source_path,
                                restart_path(dir_.string()), who, what));
  };
  const auto same_bits = [](const std::vector<double>& a, const std::vector<double>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
  };
  const double t = ck.counters.t;
  for (std::size_t k = 0; k < probes_.size(); ++k) {
    const std::vector<double>& s = ck.probe_states[k];
    Probe& p = *probes_[k];
    std::string why = &p == steady_ ? steady_state_problem(s, c_.steady, t) : p.state_problem(s, t);
    if (why.empty()) {
      p.load_state(s);
      if (!same_bits(p.save_state(), s))
        why = fmt::format("{} numbers in a layout this probe does not write", s.size());
    }
    if (!why.empty()) refuse(fmt::format("probe '{}'", p.name()), why);
  }
  for (std::size_t k = 0; k < boundaries_.size(); ++k) {
    const std::vector<double>& s = ck.boundary_states[k];
    OpenBoundary& b = *boundaries_[k];
    std::string why = b.state_problem(s);
    if (why.empty()) {
      b.load_state(s);
      if (!same_bits(b.save_state(), s))
        why = fmt::format("{} numbers in a layout this boundary does not write", s.size());
    }
    if (!why.empty()) refuse(fmt::format("boundary '{}'", b.name()), why);
  }
}

// --resume: state, clock, counters and outputs so far from the restart file (the probes' and
// boundaries' memory: restore_states, before).
void Run::resume(Checkpoint& ck) {
  ps_ = std::move(ck.particles);
  k_ = ck.counters;
  // The lists as they were (built from these reference positions): the same summation order.
  if (ck.list_x.size() == ps_.size() && ck.list_y.size() == ps_.size())
    grid_.rebuild(ps_, cell_, std::move(ck.list_x), std::move(ck.list_y));
  else grid_.invalidate();
  vtk_.restore(ck.snapshots);
  if (!grid_.valid_for(ps_)) rebuild_neighbours_after_insert_or_remove();
}

}  // namespace nappe
