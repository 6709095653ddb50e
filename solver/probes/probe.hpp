#pragma once
// Probes read particles and write numbers; they never change the state (docs/design.md).
// Each probe has columns sampled at output times (probes.csv) and, at the end, metrics
// (summary.json) and optionally files of its own.
#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "boundaries/mass_ledger.hpp"
#include "geometry/scene.hpp"
#include "model/case.hpp"
#include "particles/neighbour_grid.hpp"
#include "physics/scheme.hpp"
#include "physics/tait_eos.hpp"

namespace nappe {

using Metrics = std::map<std::string, double>;

struct ProbeContext {
  const Case& c;
  const Scene& scene;
  const Particles& ps;
  const NeighbourGrid& grid;
  const SchemeParams& sp;
  const TaitEOS& eos;
  double t = 0;
  long step = 0;
  const MassLedger* flows = nullptr;  // open boundaries' mass balance (null outside a run)
};

class Probe {
 public:
  explicit Probe(TypedTable spec) : spec_(std::move(spec)) {}
  virtual ~Probe() = default;
  const std::string& name() const { return spec_.name; }
  virtual std::vector<std::string> columns() const { return {}; }
  virtual void sample(const ProbeContext&, std::vector<double>& /*row*/) {}
  virtual void after_step(const ProbeContext&) {}  // cheap per-step observation
  virtual void finish(const ProbeContext&, Metrics&) {}
  virtual void write_files(const std::string& /*dir*/) const {}
  // Checkpoint/restart (run/checkpoint): a probe that remembers something across steps (a
  // running maximum, an accumulated volume) returns it here and takes it back on --resume,
  // so that a resumed run ends with the same metrics. Probes that only read the current
  // state keep the defaults.
  virtual std::vector<double> save_state() const { return {}; }
  virtual void load_state(const std::vector<double>& /*state*/) {}
  // What is wrong with a restart file's state for this probe at time t ("" when nothing): the
  // checks load_state() needs before it may read the state (counts, identities, flags) and the
  // ranges it must keep (sample times in [0, t]). The run (run/) asks it before load_state(),
  // then refuses a state that save_state() does not give back unchanged (a layout the probe
  // does not write), so that a forged state never reaches a metric.
  virtual std::string state_problem(const std::vector<double>& /*state*/, double /*t*/) const { return ""; }

 protected:
  TypedTable spec_;
};

std::unique_ptr<Probe> make_probe(const TypedTable& spec, const Case& c);

// For state_problem(): a time a run at time t can have recorded: finite, in [0, t].
inline bool recorded_by(double time, double t) { return std::isfinite(time) && time >= 0 && time <= t * (1 + 1e-12); }
// A count or identity stored as a double: a whole number in [0, most].
inline bool whole_in(double v, double most) { return v >= 0 && v <= most && v == std::floor(v); }

// Each probe's own checks of its keys (its type's factory), when the case is read, so that
// `nappe check` refuses what `nappe run` would; a factory's CaseError gets the file and the
// table in front where it does not name them.
void check_probes(const Case& c);

// SPH interpolation of a field at a point from fluid particles (Shepard-normalised):
// returns false where no fluid particle is within the support.
bool interpolate_fluid(const ProbeContext& ctx, double x, double y, const std::vector<double>& field, double& out);

}  // namespace nappe
