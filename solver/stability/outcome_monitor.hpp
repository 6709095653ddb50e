#pragma once
// The outcome detectors of a run (stability/outcome.hpp lists the outcomes). It is a probe
// without columns, so that it sees what probes see, when they see it, and its state travels in
// restart files with theirs; probes.csv is unchanged by it. The run reports the two things no
// probe sees to it directly: the particles leaving the domain (before they are removed) and a
// blow-up. At the end, to_json() is summary.json's "outcome".
//   after every step: penetrated (the first particle flagged by the run's check), leaked
//                     (stability/leak_tracker);
//   at output times:  noisy (stability/pressure_noise), clumped (stability/pairing),
//                     energy_growth (stability/energy_growth), against thresholds.hpp.
#include <array>
#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

#include "probes/probe.hpp"
#include "stability/leak_tracker.hpp"
#include "stability/outcome.hpp"

namespace nappe {

class OutcomeMonitor final : public Probe {
 public:
  explicit OutcomeMonitor(const Case& c);

  void sample(const ProbeContext& ctx, std::vector<double>& row) override;
  void after_step(const ProbeContext& ctx) override;
  void finish(const ProbeContext& ctx, Metrics& m) override;
  std::vector<double> save_state() const override;
  void load_state(const std::vector<double>& s) override;
  // Flags 0 or 1, sightings at times in [0, t] (none of a blow-up: a run that blew up writes no
  // restart file), whole particle ids, the leak tracker's entries of whole ids and solids.
  std::string state_problem(const std::vector<double>& s, double t) const override;

  // Fluid particles with keep[i] == 0 are leaving the domain at time t.
  void note_lost(const Particles& ps, const std::vector<std::uint8_t>& keep, double t);
  // The run blew up at time t; (x, y) and the particle as the guard names them (NaN: no place).
  void note_blow_up(double t, double x, double y, std::uint32_t particle);

  Outcome verdict() const;
  const Sighting& sighting(Outcome o) const { return seen_[index(o)]; }
  nlohmann::json to_json() const;

 private:
  static std::size_t index(Outcome o) { return static_cast<std::size_t>(o); }
  void see(Outcome o, double t, const Particles& ps, std::size_t i, double value);
  // energy_growth: the fluid's specific mechanical energy above its start (energy_growth.hpp).
  void watch_energy(const ProbeContext& ctx);

  OutcomeThresholds limits_;
  // With open boundaries the fluid is not a closed system (an inlet brings energy in, a sink
  // takes the fallen water out), so energy_growth says nothing about the scheme: not watched.
  bool closed_ = true;
  double p_ref_ = 1, e_ref_ = 1, dx_ = 1;
  std::size_t solids_ = 0;          // the case's solids (the leak tracker's entries name one)
  std::array<Sighting, 8> seen_{};  // by Outcome (stable unused)
  bool have_e0_ = false;
  double e0_ = 0;
  double noise_max_ = 0, pairing_max_ = 0, energy_growth_max_ = 0;  // over the output times
  LeakTracker leaks_;
};

}  // namespace nappe
