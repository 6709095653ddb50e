// The time loop of a run (run/run.hpp): the settling phase before t = 0, then step after step
// to the next event (eq. 15's time step), each from neighbour lists that serve it, checked by
// the guard; the particles lost and those the open boundaries add or remove; the samples,
// snapshots and restart files as they fall due, the progress line; and run_case, which runs it
// all.
#include "run/simulation.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <new>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "exec/phase_clock.hpp"
#include "exec/thread_team.hpp"
#include "model/case_error.hpp"
#include "run/guard.hpp"
#include "run/restart_validation.hpp"
#include "run/run.hpp"
#include "run/steady_state.hpp"
#include "stability/outcome_monitor.hpp"

namespace nappe {

namespace {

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
    scene.wrap_x(ps);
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

}  // namespace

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

void Run::stop(RunStatus status, std::string diagnosis) {
  status_ = status;
  diagnosis_ = std::move(diagnosis);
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
  scene_.wrap_x(ps_);  // a periodic x (the lists see through the seam: particles/neighbour_grid.hpp)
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

int Run::execute() {
  // --resume: the restart file is read (and checked) before any output is touched.
  Checkpoint resumed = opt_.resume
                           ? load_for_resume(c_, dir_.string(), events_.size(), probes_.size(), boundaries_.size())
                           : Checkpoint{};
  if (opt_.resume) {  // a forged file is refused
    validate_restart(resumed, c_, ps_, scene_, events_, dir_.string());
    restore_states(resumed);
  }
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

int run_case(const Case& c, const RunOptions& opt) {
  try {
    check_run_environment(opt.threads);  // before the run folder is touched
  } catch (const CaseError& e) { throw CaseError(fmt::format("{}: {}", c.source_path, e.what())); }
  try {
    return Run(c, opt).execute();
  } catch (const std::bad_alloc&) {  // past the up-front estimate (app/main.cpp): bad input, not a bug
    throw CaseError(
        fmt::format("{}: key 'discretisation.dx': out of memory at dx = {:g} m: the run needs more than "
                    "this process may use; use a larger dx or raise the limit",
                    c.source_path, c.dx));
  }
}

}  // namespace nappe
