#include "run/simulation.hpp"

#include <omp.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <limits>
#include <optional>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "boundaries/open_boundary.hpp"
#include "exec/thread_team.hpp"
#include "geometry/scene.hpp"
#include "integrators/integrator.hpp"
#include "io/checked_file.hpp"
#include "io/vtk_writer.hpp"
#include "model/case_error.hpp"
#include "particles/neighbour_grid.hpp"
#include "physics/rates.hpp"
#include "probes/probe.hpp"
#include "run/checkpoint.hpp"
#include "run/guard.hpp"
#include "run/output_lock.hpp"
#include "run/phase_report.hpp"
#include "run/restart_validation.hpp"
#include "run/run_summary.hpp"
#include "run/signals.hpp"
#include "run/steady_state.hpp"
#include "stability/outcome_monitor.hpp"
#include "walls/wall_model.hpp"

namespace nappe {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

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
  sp.gy = -c.gravity;
  sp.delta = c.delta;
  sp.kernel_table = c.kernel_table;
  sp.diffusion_hydrostatic_correction = c.diffusion_hydrostatic_correction;
  sp.alpha = c.effective_alpha();
  sp.nu = c.nu;
  sp.wall_params = c.resolved_wall_params();  // each wall's policy reads its own (walls/*_wall.cpp)
  sp.wall_gate = 0.75 * c.dx;
  return sp;
}

double cpu_seconds() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return ru.ru_utime.tv_sec + ru.ru_stime.tv_sec + 1e-6 * (ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
}

// Global observables of the fluid.
struct Globals {
  double mass = 0, kinetic = 0, potential = 0, max_dev = 0;
  long fluid = 0;
};
Globals globals(const Particles& ps, double rho0, double g) {
  Globals G;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] != Kind::fluid) continue;
    ++G.fluid;
    G.mass += ps.m[i];
    G.kinetic += 0.5 * ps.m[i] * (ps.u[i] * ps.u[i] + ps.v[i] * ps.v[i]);
    G.potential += ps.m[i] * g * ps.y[i];
    G.max_dev = std::max(G.max_dev, std::abs(ps.rho[i] / rho0 - 1.0));
  }
  return G;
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

bool is_in(const std::vector<double>& ts, double t) {
  for (double s : ts)
    if (std::abs(s - t) <= 1e-12 * std::max(1.0, t)) return true;
  return false;
}

// The time step, paper eq. 15: dt = C min_i(h / c_i, h / |u_i|) over the fluid, and no more
// than 0.25 min(skin, h/2) / |u|max: a particle moves at most h/8 per step, and at most a
// quarter of the neighbour lists' skin, so that fresh lists outlast a step (with CFL 1 it binds
// only above |u| = c/8). Without fluid: `fallback`. vmax: the largest speed.
double cfl_time_step(const Particles& ps, const TaitEOS& eos, double h, double cfl, double skin, double fallback,
                     double& vmax) {
  struct Fastest {
    double speed = 0, inv_dt = 0;
  };
  const Fastest f = parallel_reduce(
      ps.size(), Fastest{},
      [&](std::size_t lo, std::size_t hi) {
        Fastest m;
        for (std::size_t i = lo; i < hi; ++i) {
          if (ps.kind[i] != Kind::fluid) continue;
          const double speed = std::hypot(ps.u[i], ps.v[i]);
          m.speed = std::max(m.speed, speed);
          m.inv_dt = std::max(m.inv_dt, std::max(eos.sound_speed(ps.rho[i]), speed) / h);
        }
        return m;
      },
      [](Fastest a, Fastest b) {
        return Fastest{std::max(a.speed, b.speed), std::max(a.inv_dt, b.inv_dt)};
      });
  const double inv_dt = f.inv_dt;
  vmax = f.speed;
  double dt = inv_dt > 0 ? cfl / inv_dt : fallback;
  if (vmax > 0) dt = std::min(dt, 0.25 * std::min(skin, 0.5 * h) / vmax);
  return dt;
}

// Settling phase before t = 0: the same scheme with the velocities damped (time constant
// settle_time / 10), so that a start that is not quite in equilibrium with the wall
// treatment (the hybrid wall's repulsion acts on the first fluid row at rest; a
// Lennard-Jones wall carries no pressure) relaxes to rest. The velocities are then zeroed.
// The stability guard runs here too: returns a diagnosis, empty when the settling succeeded.
std::string settle(const Case& c, const SchemeParams& sp, const TaitEOS& eos, const Scene& scene, Particles& ps,
                   NeighbourGrid& grid, double cell, double skin, Integrator& integrator, const RateFn& rate_fn) {
  const double tau = 0.1 * c.settle_time;
  for (double t = 0; t < c.settle_time;) {
    grid.rebuild(ps, cell);
    double vmax = 0;
    const double dt = cfl_time_step(ps, eos, sp.h, c.effective_cfl(), skin, c.output_interval, vmax);
    integrator.step(ps, dt, rate_fn);
    GuardVerdict v = check_state(ps, c.rho0, c.max_density_deviation);
    for (std::size_t i = 0; i < ps.size() && v.ok; ++i)
      if (ps.kind[i] == Kind::fluid && !scene.in_domain(ps.x[i], ps.y[i]))
        v = GuardVerdict{false, "position outside the domain", ps.id[i], ps.x[i], ps.y[i], ps.x[i]};
    if (!v.ok)
      return fmt::format("during the settling phase, at t = {:.6g} s before the start: {}", c.settle_time - t,
                         v.message());
    if (stop_signal() != 0) return "interrupted during the settling phase (" + stop_reason() + ")";
    const double damp = std::exp(-dt / tau);
    for (std::size_t i = 0; i < ps.size(); ++i) {
      ps.u[i] *= damp;
      ps.v[i] *= damp;
    }
    t += dt;
  }
  std::fill(ps.u.begin(), ps.u.end(), 0.0);
  std::fill(ps.v.begin(), ps.v.end(), 0.0);
  grid.rebuild(ps, cell);
  return "";
}

// One run of a case: its state, its outputs and the steps of run_case, each a member.
class Run {
 public:
  Run(const Case& c, const RunOptions& opt);
  int execute();

 private:
  void open_probes_csv(std::uint64_t resume_bytes);
  void resume(Checkpoint& ck);
  void start();
  void advance();
  bool step_once();
  void integrate(double& dt, bool& lands, double vmax);
  void check_lists(const Particles& p) const;
  bool count_lost_and_penetrated();
  bool exchange_open_boundaries();
  void rebuild_neighbours_after_insert_or_remove();
  std::vector<std::string> csv_columns() const;
  bool stop_if_steady();
  void sample();
  void write_restart();
  void stop(RunStatus status, std::string diagnosis);
  void write_last_good();
  void print_progress();
  RunOutcome finish();
  std::map<std::string, double> mass_balance() const;
  ProbeContext context() const {
    return ProbeContext{c_, scene_, ps_, grid_, sp_, eos_, k_.t, long(k_.step), &k_.flows};
  }
  BoundaryContext boundary_context() { return BoundaryContext{c_, eos_, scene_.support, k_.flows}; }

  const Case& c_;
  const RunOptions& opt_;
  const fs::path dir_;
  const OutputLock lock_;  // the folder created, not the case's, ours alone: before anything is built
  const int threads_;
  const TaitEOS eos_;
  const SchemeParams sp_;
  Scene scene_;
  Particles& ps_;
  const std::size_t n_fluid0_, n_wall_;
  const double mass0_, skin_, cell_, cfl_;
  NeighbourGrid grid_;
  std::vector<std::unique_ptr<Probe>> probes_;
  OutcomeMonitor* outcome_ = nullptr;  // the last of probes_
  SteadyMonitor* steady_ = nullptr;    // the one before it
  std::vector<std::unique_ptr<OpenBoundary>> boundaries_;
  std::unique_ptr<Integrator> integrator_;
  StageFields sf_;
  RunCounters k_;
  RateFn rate_fn_;
  std::vector<double> snapshots_, events_;
  VtkSeries vtk_;
  std::optional<CheckedFile> csv_;  // probes.csv
  RunStatus status_ = RunStatus::completed;
  StopCause stop_cause_ = StopCause::none;
  std::string diagnosis_;
  double dt_first_ = 0, next_checkpoint_ = 0;
  std::int64_t restart_step_ = -1;
  const long stop_after_ = stop_after_steps();
  const Clock::time_point t_start_ = Clock::now();
  std::optional<PhaseReport> phases_;  // from the start of the time loop
  bool outside_skin_ = false;          // a stage found a particle skin/2 or more from the lists' positions
  const bool check_lists_ =
      std::getenv("NAPPE_CHECK_LISTS") != nullptr;  // the lists against a fresh build, every stage
  Clock::time_point last_progress_ = t_start_;
  const double cpu_start_ = cpu_seconds();
};

int threads_for(const RunOptions& opt) {
  if (opt.threads > 0) omp_set_num_threads(opt.threads);
  return omp_get_max_threads();
}

Run::Run(const Case& c, const RunOptions& opt)
    : c_(c), opt_(opt), dir_(opt.out_dir), lock_(prepare_output_folder(c, opt.out_dir)),
      threads_(threads_for(opt)), eos_{c.rho0, c.effective_c0(), c.gamma}, sp_(scheme_params(c, eos_)),
      scene_(build_scene(c, eos_)), ps_(scene_.particles), n_fluid0_(ps_.count(Kind::fluid)),
      n_wall_(ps_.size() - n_fluid0_), mass0_(globals(ps_, c.rho0, c.gravity).mass), skin_(c.neighbour_skin * sp_.h),
      cell_(scene_.support + skin_), cfl_(c.effective_cfl()), integrator_(make_integrator(*c.integrator)),
      vtk_(dir_.string()) {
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

// probes.csv: a new file with its header, or (resume) the old one cut back to its length at
// the checkpoint and appended to.
void Run::open_probes_csv(std::uint64_t resume_bytes) {
  if (opt_.resume) cut_file(c_, (dir_ / "probes.csv").string(), resume_bytes);
  csv_.emplace((dir_ / "probes.csv").string(), opt_.resume ? CheckedFile::Mode::append : CheckedFile::Mode::truncate);
  if (opt_.resume) return;
  const std::vector<std::string> header = csv_columns();
  for (std::size_t k = 0; k < header.size(); ++k) csv_->print("{}{}", k ? "," : "", header[k]);
  csv_->write("\n");
}

// --resume: state, clock, counters, outputs so far and the probes' memory from the restart file.
void Run::resume(Checkpoint& ck) {
  ps_ = std::move(ck.particles);
  k_ = ck.counters;
  // The lists as they were (built from these reference positions): the same summation order.
  if (ck.list_x.size() == ps_.size() && ck.list_y.size() == ps_.size())
    grid_.rebuild(ps_, cell_, std::move(ck.list_x), std::move(ck.list_y));
  else grid_.invalidate();
  vtk_.restore(ck.snapshots);
  for (std::size_t k = 0; k < probes_.size(); ++k) probes_[k]->load_state(ck.probe_states[k]);
  for (std::size_t k = 0; k < boundaries_.size(); ++k) boundaries_[k]->load_state(ck.boundary_states[k]);
  if (!grid_.valid_for(ps_)) rebuild_neighbours_after_insert_or_remove();
}

// The columns of probes.csv: the run's own, then each probe's so far.
std::vector<std::string> Run::csv_columns() const {
  std::vector<std::string> header{
      "t", "fluid", "mass", "kinetic_energy", "potential_energy", "max_density_deviation", "penetrated", "lost"};
  for (const auto& p : probes_)
    for (const auto& col : p->columns()) header.push_back(p->name() + "." + col);
  return header;
}

// Open boundaries add and remove particles: the neighbour lists (and the cell sort) must be
// rebuilt before anything reads them again. The one place that does it.
void Run::rebuild_neighbours_after_insert_or_remove() {
  const PhaseScope phase(Phase::lists);
  grid_.rebuild(ps_, cell_);
  ++k_.list_builds;
}

// A fresh start: the settling phase (if any), the first sample and snapshot.
void Run::start() {
  if (c_.settle_time > 0) {
    std::string why = settle(c_, sp_, eos_, scene_, ps_, grid_, cell_, skin_, *integrator_, rate_fn_);
    if (!why.empty()) {
      status_ = RunStatus::blew_up;
      diagnosis_ = std::move(why);
      outcome_->note_blow_up(0.0, NAN, NAN, 0);  // during the settling phase: the diagnosis names the place
      k_.next_event = events_.size();            // skip the time loop; the summary says why
    }
  }
  if (!boundaries_.empty()) {  // the buffers, after the settling phase
    const BoundaryContext bc = boundary_context();
    for (auto& b : boundaries_) b->populate(ps_, bc);
    rebuild_neighbours_after_insert_or_remove();
  }
  sample();
  vtk_.write(ps_, 0.0);
}

void Run::sample() {
  const PhaseScope phase(Phase::probes);
  update_wall_state(ps_, grid_, sp_, eos_, sf_);
  const Globals G = globals(ps_, c_.rho0, c_.gravity);
  std::vector<double> row{k_.t,      double(G.fluid),       G.mass,         G.kinetic, G.potential,
                          G.max_dev, double(k_.penetrated), double(k_.lost)};
  const ProbeContext ctx = context();
  for (auto& p : probes_) p->sample(ctx, row);
  const PhaseScope writing(Phase::output);
  for (std::size_t k = 0; k < row.size(); ++k) csv_->print("{}{:.10g}", k ? "," : "", row[k]);
  csv_->write("\n");
  csv_->flush();  // a long run can be watched, and a killed one keeps its probes
}

double next_multiple(double every, double time) {
  return every > 0 ? every * (std::floor(time / every * (1 + 1e-12)) + 1) : std::numeric_limits<double>::infinity();
}

// Restart files: every checkpoint_every simulated seconds, at a stop (SIGINT, SIGTERM or the
// testing hook NAPPE_STOP_AFTER_STEPS), and at the end of a run that writes them.
void Run::write_restart() {
  const PhaseScope phase(Phase::output);
  csv_->flush();
  Checkpoint ck;
  ck.case_fingerprint = case_fingerprint(c_);
  ck.counters = k_;
  ck.csv_bytes = fs::file_size(dir_ / "probes.csv");
  ck.csv_hash = file_prefix_hash((dir_ / "probes.csv").string(), ck.csv_bytes);
  ck.snapshots = vtk_.entries();
  for (const auto& p : probes_) ck.probe_states.push_back(p->save_state());
  for (const auto& b : boundaries_) ck.boundary_states.push_back(b->save_state());
  ck.particles = ps_;
  if (grid_.valid_for(ps_)) {
    ck.list_x = grid_.x_reference();
    ck.list_y = grid_.y_reference();
  }
  write_checkpoint(restart_path(dir_.string()), ck);
  restart_step_ = k_.step;
  next_checkpoint_ = next_multiple(opt_.checkpoint_every, k_.t);
}

void Run::stop(RunStatus status, std::string diagnosis) {
  status_ = status;
  diagnosis_ = std::move(diagnosis);
}

void Run::write_last_good() {
  update_wall_state(ps_, grid_, sp_, eos_, sf_);
  write_vtp((dir_ / "last_good.vtp").string(), ps_, k_.t);
}

// Particles that left the domain are lost: counted, then removed; fluid found inside a solid
// is counted once as penetrated. Returns whether particles were removed.
bool Run::count_lost_and_penetrated() {
  const PhaseScope phase(Phase::penetration);
  std::vector<std::uint8_t> keep(ps_.size(), 1);
  struct Counts {
    long gone = 0, newly_penetrated = 0;
  };
  const auto [gone, newly_penetrated] = parallel_reduce(
      ps_.size(), Counts{},
      [&](std::size_t lo, std::size_t hi) {
        Counts c;
        for (std::size_t i = lo; i < hi; ++i) {
          if (ps_.kind[i] != Kind::fluid) continue;
          if (!scene_.in_domain(ps_.x[i], ps_.y[i])) {
            keep[i] = 0;
            ++c.gone;
          } else if (!ps_.penetrated[i] && scene_.penetrated(ps_.x[i], ps_.y[i])) {
            ps_.penetrated[i] = 1;
            ++c.newly_penetrated;
          }
        }
        return c;
      },
      [](Counts a, Counts b) {
        return Counts{a.gone + b.gone, a.newly_penetrated + b.newly_penetrated};
      });
  double mass_gone = 0;
  k_.penetrated += newly_penetrated;
  if (!gone) return false;
  for (std::size_t i = 0; i < ps_.size(); ++i)                // in the store's order: the same sum at any thread count
    if (!keep[i] && ps_.zone[i] == 0) mass_gone += ps_.m[i];  // a buffer's particles are not the domain's
  k_.flows.mass_lost += mass_gone;
  outcome_->note_lost(ps_, keep, k_.t);
  ps_.compact(keep);
  k_.lost += gone;
  return true;
}

// Open boundaries after a step: crossings, insertions and removals (boundaries/).
bool Run::exchange_open_boundaries() {
  bool changed = false;
  const BoundaryContext bc = boundary_context();
  for (auto& b : boundaries_) changed = b->exchange(ps_, bc) || changed;
  return changed;
}

// [steady]: the window means have settled at this sample: the run ends here, completed, with
// a last snapshot; the events left are skipped (advance() stops, and a resumed run too: the
// monitor's state says it is steady).
bool Run::stop_if_steady() {
  if (!steady_->reached()) return false;
  if (!is_in(snapshots_, k_.t)) vtk_.write(ps_, k_.t);
  return true;
}

// One step to the next event at most; false when the run stops (blew up, interrupted).
bool Run::step_once() {
  double vmax = 0;
  PhaseScope phase(Phase::time_step);
  double dt = cfl_time_step(ps_, eos_, sp_.h, cfl_, skin_, c_.output_interval, vmax);
  if (dt_first_ == 0) dt_first_ = dt;
  if (dt < 1e-3 * dt_first_) {  // a run that would crawl on instead of blowing up
    stop(RunStatus::blew_up, fmt::format("stopped at t = {:.6g} s, step {}: the time step collapsed to {:.3g} s (first "
                                         "step {:.3g} s): the fastest particle moves at {:.4g} m/s",
                                         k_.t, k_.step, dt, dt_first_, vmax));
    outcome_->note_blow_up(k_.t, NAN, NAN, 0);
    write_last_good();
    return false;
  }
  const double target = events_[k_.next_event];
  bool lands = false;
  if (k_.t + dt >= target * (1 - 1e-12)) {
    dt = target - k_.t;
    lands = true;
  }
  integrate(dt, lands, vmax);
  phase_clock().switch_to(Phase::guard);
  const GuardVerdict verdict = check_state(ps_, c_.rho0, c_.max_density_deviation);
  if (!verdict.ok) {
    integrator_->restore_start(ps_);
    outcome_->note_blow_up(k_.t + dt, verdict.x, verdict.y, verdict.id);
    stop(RunStatus::blew_up,
         fmt::format("stopped at t = {:.6g} s, step {}: {}; the last good state (t = {:.6g} s) is in {}", k_.t + dt,
                     k_.step + 1, verdict.message(), k_.t, (dir_ / "last_good.vtp").string()));
    write_last_good();
    return false;
  }
  k_.t = lands ? target : k_.t + dt;
  ++k_.step;
  k_.dt_min = std::min(k_.dt_min, dt);
  k_.dt_max = std::max(k_.dt_max, dt);
  phase_clock().switch_to(Phase::other);
  const bool removed = count_lost_and_penetrated();
  if (exchange_open_boundaries() || removed) rebuild_neighbours_after_insert_or_remove();
  {
    const PhaseScope probing(Phase::probes);
    const ProbeContext ctx = context();
    for (auto& p : probes_) p->after_step(ctx);
  }
  if (lands) {
    while (k_.next_event < events_.size() && events_[k_.next_event] <= k_.t * (1 + 1e-12)) ++k_.next_event;
    sample();
    for (std::size_t i = 0; i < ps_.size(); ++i)
      if (ps_.kind[i] == Kind::fluid) k_.max_dev_seen = std::max(k_.max_dev_seen, std::abs(ps_.rho[i] / c_.rho0 - 1.0));
    const PhaseScope writing(Phase::output);
    if (is_in(snapshots_, k_.t)) vtk_.write(ps_, k_.t);
  }
  phases_->after_step(k_.t, k_.evaluations, k_.pairs, ps_, grid_);
  const bool steady = lands && stop_if_steady();
  const bool by_signal = stop_signal() != 0, by_budget = k_.step == stop_after_;
  if (by_signal || by_budget || k_.t >= next_checkpoint_ * (1 - 1e-12)) write_restart();
  if (by_signal || by_budget) {
    stop_cause_ = by_signal ? StopCause::signal : StopCause::step_budget;
    stop(RunStatus::interrupted,
         fmt::format("{} at t = {:.6g} s, step {}; the restart file is {}: continue with --resume", stop_reason(), k_.t,
                     k_.step, restart_path(dir_.string())));
    return false;
  }
  return !steady;
}

// The step from lists that serve it: rebuilt (with the cell sort) when the largest displacement
// since their build plus 1.5 |u|max dt (the step's move, |u|max the fluid's largest speed, with a
// margin for the stages' speeds) reaches skin/2 (Verlet's criterion). A stage that still finds a
// particle skin/2 or more from the lists' positions has the step done again from fresh lists, and
// again at half the step if the fresh lists do not last it either: no pair within the support is
// ever missed.
void Run::integrate(double& dt, bool& lands, double vmax) {
  {
    const PhaseScope phase(Phase::lists);
    if (grid_.update(ps_, cell_, skin_, 1.5 * vmax * dt)) ++k_.list_builds;
  }
  const PhaseScope phase(Phase::integrator);
  for (bool fresh = false;; fresh = true) {
    outside_skin_ = false;
    integrator_->step(ps_, dt, rate_fn_);
    if (!outside_skin_) return;
    integrator_->restore_start(ps_);
    ++k_.steps_redone;
    {
      const PhaseScope lists(Phase::lists);
      grid_.rebuild(ps_, cell_);
      ++k_.list_builds;
    }
    if (fresh) {
      dt *= 0.5;
      lands = false;
    }
  }
}

// NAPPE_CHECK_LISTS: every pair within the support at this stage's positions is in the lists
// (against a fresh build); a miss stops the run (exit code 1) naming the pair.
void Run::check_lists(const Particles& p) const {
  const auto missing = grid_.missing_pairs(p, scene_.support);
  if (!missing.empty())
    throw std::runtime_error(
        fmt::format("NAPPE_CHECK_LISTS: at t = {:.9g} s, step {}, the neighbour lists miss {} pairs "
                    "within the support (the first: particles {} and {})",
                    k_.t, k_.step, missing.size(), missing[0].first, missing[0].second));
}

// Progress: a line rewritten every 2 s on a terminal, a new line every 30 s in a log.
void Run::print_progress() {
  static const bool tty = isatty(fileno(stderr));
  const auto now = Clock::now();
  if (!opt_.progress || std::chrono::duration<double>(now - last_progress_).count() <= (tty ? 2.0 : 30.0)) return;
  last_progress_ = now;
  const double el = std::chrono::duration<double>(now - t_start_).count();
  std::fprintf(stderr,
               tty ? "\r%s: t = %.4f / %.4g s, step %ld, %.0f steps/s, ETA %.0f s   "
                   : "%s: t = %.4f / %.4g s, step %ld, %.0f steps/s, ETA %.0f s\n",
               c_.name.c_str(), k_.t, c_.t_end, long(k_.step), k_.step / el,
               el * (c_.t_end - k_.t) / std::max(k_.t, 1e-12));
  std::fflush(stderr);
}

void Run::advance() {
  next_checkpoint_ = next_multiple(opt_.checkpoint_every, k_.t);
  phases_.emplace(k_.t, c_.t_end, k_.evaluations);
  while (k_.next_event < events_.size() && !steady_->reached()) {
    if (!step_once()) break;
    print_progress();
  }
  if (status_ == RunStatus::completed && opt_.checkpoint_every > 0 && restart_step_ != k_.step) write_restart();
  if (opt_.progress && isatty(fileno(stderr))) std::fprintf(stderr, "\n");
}

// The mass balance of the domain (fluid outside the buffers) since t = 0, in kg per metre of
// width: stored = in - out - lost up to round-off; the error is relative to the initial mass
// plus all that came in.
std::map<std::string, double> Run::mass_balance() const {
  double stored = 0;
  for (std::size_t i = 0; i < ps_.size(); ++i)
    if (ps_.kind[i] == Kind::fluid && ps_.zone[i] == 0) stored += ps_.m[i];
  stored -= mass0_;
  const MassLedger& f = k_.flows;
  const double error = (stored - (f.mass_in - f.mass_out - f.mass_lost)) / (mass0_ + f.mass_in);
  return {{"mass_in", f.mass_in},  {"mass_out", f.mass_out},     {"mass_lost", f.mass_lost},
          {"mass_stored", stored}, {"volume_out", f.volume_out}, {"mass_balance_error", error}};
}

// Metrics: the probes' (and their files) and the run's own.
RunOutcome Run::finish() {
  RunOutcome r;
  r.wall_seconds = std::chrono::duration<double>(Clock::now() - t_start_).count();
  r.cpu_seconds = cpu_seconds() - cpu_start_;
  csv_->close();  // throws WriteError when the disk is full
  grid_.rebuild(ps_, cell_);
  update_wall_state(ps_, grid_, sp_, eos_, sf_);
  {
    const ProbeContext ctx = context();
    for (auto& p : probes_) {
      p->finish(ctx, r.metrics);
      p->write_files(dir_.string());
    }
  }
  const Globals G = globals(ps_, c_.rho0, c_.gravity);
  r.metrics["mass_error"] = mass0_ > 0 ? G.mass / mass0_ - 1.0 : 0.0;
  r.metrics["lost"] = double(k_.lost);
  r.metrics["penetrated"] = double(k_.penetrated);
  r.metrics["max_density_deviation"] = k_.max_dev_seen;
  r.metrics["t_reached"] = k_.t;
  if (!boundaries_.empty()) {
    r.mass_balance = mass_balance();
    r.metrics["mass_balance_error"] = r.mass_balance["mass_balance_error"];
    // Open: the fluid's mass changes by what the boundaries book; what the scheme made or lost
    // beyond that is the balance's error (a closed system's mass_error means the same).
    r.metrics["mass_error"] = r.metrics["mass_balance_error"];
  }
  if (!c_.steady.metrics.empty()) {
    r.steady = steady_->reached() ? 1 : 0;
    r.t_steady = steady_->t_steady();
  }
  r.status = status_;
  r.stop_cause = stop_cause_;
  r.diagnosis = diagnosis_;
  r.counters = k_;
  r.n_fluid0 = n_fluid0_;
  r.n_wall = n_wall_;
  r.threads = threads_;
  r.h = sp_.h;
  r.cfl = cfl_;
  r.c0 = eos_.c0;
  r.outcome = outcome_->to_json();
  r.phases = phases_ ? phases_->to_json(k_.t, k_.evaluations, k_.pairs, ps_, grid_) : nlohmann::json();
  return r;
}

int Run::execute() {
  // --resume: the restart file is read (and checked) before any output is touched.
  Checkpoint resumed = opt_.resume
                           ? load_for_resume(c_, dir_.string(), events_.size(), probes_.size(), boundaries_.size())
                           : Checkpoint{};
  if (opt_.resume) validate_restart(resumed, c_, ps_, scene_, events_, dir_.string());  // a forged file is refused
  open_probes_csv(resumed.csv_bytes);
  if (opt_.resume) resume(resumed);
  const StopSignals stop_signals;
  if (!opt_.resume) start();
  advance();
  const RunOutcome r = finish();
  bool all_pass = true;
  const nlohmann::json checks = evaluate_checks(c_, r, all_pass);
  write_summary(c_, dir_.string(), r, checks);
  print_table(c_, dir_.string(), r, checks);
  if (r.status != RunStatus::completed) return exit_code_of(r.status);
  return opt_.strict && !all_pass ? kChecksFailed : kOk;
}

}  // namespace

int run_case(const Case& c, const RunOptions& opt) { return Run(c, opt).execute(); }

}  // namespace nappe
