// A run's outputs (run/run.hpp): probes.csv (the run's own columns, then each probe's), the
// restart files (run/checkpoint.hpp), last_good.vtp at a blow-up, and the metrics at the end
// (the probes', the mass balance of an open domain, the run's counters) for summary.json.
#include "run/run.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "exec/phase_clock.hpp"
#include "run/fluid_loss.hpp"
#include "run/restart_validation.hpp"
#include "run/steady_state.hpp"
#include "stability/outcome_monitor.hpp"
#include "walls/wall_model.hpp"

namespace nappe {

namespace fs = std::filesystem;

double Run::cpu_seconds() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return ru.ru_utime.tv_sec + ru.ru_stime.tv_sec + 1e-6 * (ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
}

Run::Globals Run::globals(const Particles& ps, double rho0, double g) {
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

// The columns of probes.csv: the run's own, then each probe's so far.
std::vector<std::string> Run::csv_columns() const {
  std::vector<std::string> header{
      "t", "fluid", "mass", "kinetic_energy", "potential_energy", "max_density_deviation", "penetrated", "lost"};
  for (const auto& p : probes_)
    for (const auto& col : p->columns()) header.push_back(p->name() + "." + col);
  return header;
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

double Run::next_multiple(double every, double time) {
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

void Run::write_last_good() {
  update_wall_state(ps_, grid_, sp_, eos_, sf_);
  write_vtp((dir_ / "last_good.vtp").string(), ps_, k_.t);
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
    const std::string drained = drained_warning(mass0_, mass0_ + r.mass_balance["mass_stored"], k_.flows.mass_out);
    if (!drained.empty()) r.warnings.push_back(drained);
  }
  if (const std::string loss = fluid_loss_warning(long(k_.lost), n_fluid0_); !loss.empty())
    r.warnings.insert(r.warnings.begin(), loss);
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

}  // namespace nappe
