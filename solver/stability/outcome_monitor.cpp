#include "stability/outcome_monitor.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "stability/energy_growth.hpp"
#include "stability/pairing.hpp"
#include "stability/pressure_noise.hpp"

namespace nappe {

OutcomeMonitor::OutcomeMonitor(const Case& c) : Probe(TypedTable{"outcome", "outcome", {}, {}}), limits_(c.outcome) {
  const double u = c.effective_u_max();
  e_ref_ = 0.5 * u * u;
  p_ref_ = c.rho0 * e_ref_;
  dx_ = c.dx;
  solids_ = c.solids.size();
  closed_ = c.boundaries.empty() && c.body_force_x == 0;  // no inflow, outflow or driving force: energy bounded
}

void OutcomeMonitor::see(Outcome o, double t, const Particles& ps, std::size_t i, double value) {
  Sighting& s = seen_[index(o)];
  if (s.seen) return;
  s = Sighting{true, t, ps.x[i], ps.y[i], value, ps.id[i]};
}

void OutcomeMonitor::after_step(const ProbeContext& ctx) {
  const Particles& ps = ctx.ps;
  if (!seen_[index(Outcome::penetrated)].seen)
    for (std::size_t i = 0; i < ps.size(); ++i)
      if (ps.kind[i] == Kind::fluid && ps.penetrated[i]) {
        see(Outcome::penetrated, ctx.t, ps, i, 1);
        break;
      }
  const std::size_t leaked = leaks_.step(ps, ctx.scene.solids);
  if (leaked != LeakTracker::npos) see(Outcome::leaked, ctx.t, ps, leaked, 1);
}

void OutcomeMonitor::sample(const ProbeContext& ctx, std::vector<double>&) {
  const Particles& ps = ctx.ps;
  if (ps.count(Kind::fluid) == 0) return;
  const PressureNoise noise = pressure_noise(ps, ctx.grid, ctx.sp.kernel, ctx.sp.h, ctx.eos);
  const double level = noise.rms / p_ref_;
  noise_max_ = std::max(noise_max_, level);
  if (level > limits_.noise_level) see(Outcome::noisy, ctx.t, ps, noise.worst, level);

  const Pairing pairs = pairing(ps, ctx.grid, limits_.pairing_distance * dx_);
  pairing_max_ = std::max(pairing_max_, pairs.share);
  if (pairs.share > limits_.pairing_share) see(Outcome::clumped, ctx.t, ps, pairs.closest, pairs.share);

  if (closed_) watch_energy(ctx);
}

void OutcomeMonitor::watch_energy(const ProbeContext& ctx) {
  const Particles& ps = ctx.ps;
  const double e = specific_mechanical_energy(ps, ctx.c.gravity);
  if (!have_e0_) {
    have_e0_ = true;
    e0_ = e;
  }
  const double growth = (e - e0_) / e_ref_;
  energy_growth_max_ = std::max(energy_growth_max_, growth);
  if (growth > limits_.energy_growth) {  // the place: the fastest fluid particle
    std::size_t fastest = 0;
    double v2 = -1;
    for (std::size_t i = 0; i < ps.size(); ++i)
      if (ps.kind[i] == Kind::fluid && ps.u[i] * ps.u[i] + ps.v[i] * ps.v[i] > v2) {
        v2 = ps.u[i] * ps.u[i] + ps.v[i] * ps.v[i];
        fastest = i;
      }
    see(Outcome::energy_growth, ctx.t, ps, fastest, growth);
  }
}

void OutcomeMonitor::note_lost(const Particles& ps, const std::vector<std::uint8_t>& keep, double t) {
  if (seen_[index(Outcome::lost)].seen) return;
  long gone = 0;
  std::size_t first = ps.size();
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (!keep[i]) {
      ++gone;
      first = std::min(first, i);
    }
  if (gone) see(Outcome::lost, t, ps, first, double(gone));
}

void OutcomeMonitor::note_blow_up(double t, double x, double y, std::uint32_t particle) {
  Sighting& s = seen_[index(Outcome::blew_up)];
  if (!s.seen) s = Sighting{true, t, x, y, 1, particle};
}

Outcome OutcomeMonitor::verdict() const {
  for (Outcome o : kFailureOutcomes)
    if (seen_[index(o)].seen) return o;
  return Outcome::stable;
}

void OutcomeMonitor::finish(const ProbeContext&, Metrics& m) {
  m["outcome_noise_max"] = noise_max_;
  m["outcome_pairing_share_max"] = pairing_max_;
  m["outcome_energy_growth_max"] =
      closed_ ? energy_growth_max_ : NAN;  // not watched with open boundaries or a body force
}

nlohmann::json OutcomeMonitor::to_json() const {
  using nlohmann::json;
  const auto num = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
  json seen = json::object();
  for (Outcome o : kFailureOutcomes) {
    const Sighting& s = seen_[index(o)];
    seen[std::string(name_of(o))] =
        s.seen ? json{{"t", s.t}, {"x", num(s.x)}, {"y", num(s.y)}, {"particle", s.particle}, {"value", s.value}}
               : json(nullptr);
  }
  return {{"verdict", std::string(name_of(verdict()))},
          {"severity_order", "blew_up, leaked, penetrated, lost, energy_growth, clumped, noisy"},
          {"first_seen", seen},
          {"thresholds",
           {{"noise_level", limits_.noise_level},
            {"noise_reference_pa", p_ref_},
            {"pairing_distance", limits_.pairing_distance},
            {"pairing_share", limits_.pairing_share},
            {"energy_growth", limits_.energy_growth},
            {"energy_growth_watched", closed_},
            {"energy_reference_j_per_kg", e_ref_},
            {"leak_far_side_dot", LeakTracker::kFarSide}}},
          {"levels",
           {{"noise_max", noise_max_},
            {"pairing_share_max", pairing_max_},
            {"energy_growth_max", num(closed_ ? energy_growth_max_ : NAN)}}}};
}

std::vector<double> OutcomeMonitor::save_state() const {
  std::vector<double> s{double(have_e0_), e0_, noise_max_, pairing_max_, energy_growth_max_};
  for (const Sighting& x : seen_) s.insert(s.end(), {double(x.seen), x.t, x.x, x.y, x.value, double(x.particle)});
  const std::vector<double> leaks = leaks_.save();
  s.insert(s.end(), leaks.begin(), leaks.end());
  return s;
}

std::string OutcomeMonitor::state_problem(const std::vector<double>& s, double t) const {
  constexpr std::size_t head = 5, per = 6;
  if (s.size() < head + per * seen_.size() || (s.size() - head - per * seen_.size()) % 4 != 0)
    return fmt::format("{} numbers, not {} and 4 per leak entry", s.size(), head + per * seen_.size());
  if (!whole_in(s[0], 1)) return fmt::format("the energy flag is {}", s[0]);
  for (std::size_t k = 0; k < seen_.size(); ++k) {
    const double* x = &s[head + per * k];
    const std::string_view what = name_of(static_cast<Outcome>(k));
    if (!whole_in(x[0], 1) || !whole_in(x[5], double(UINT32_MAX)))
      return fmt::format("the sighting of '{}' has flag {} and particle {}", what, x[0], x[5]);
    if (x[0] != 0 && (k == index(Outcome::stable) || k == index(Outcome::blew_up) || !recorded_by(x[1], t)))
      return fmt::format("a sighting of '{}' at t = {} s (a restart file is written at t = {} s, before any blow-up)",
                         what, x[1], t);
  }
  for (std::size_t k = head + per * seen_.size(); k + 3 < s.size(); k += 4)
    if (!whole_in(s[k], double(UINT32_MAX)) || !whole_in(s[k + 1], double(solids_) - 1) || !std::isfinite(s[k + 2]) ||
        !std::isfinite(s[k + 3]))
      return fmt::format("a leak-tracker entry (particle {}, solid {})", s[k], s[k + 1]);
  return "";
}

void OutcomeMonitor::load_state(const std::vector<double>& s) {
  constexpr std::size_t head = 5, per = 6;
  if (s.size() < head + per * seen_.size()) return;
  have_e0_ = s[0] != 0;
  e0_ = s[1];
  noise_max_ = s[2];
  pairing_max_ = s[3];
  energy_growth_max_ = s[4];
  for (std::size_t k = 0; k < seen_.size(); ++k) {
    const double* x = &s[head + per * k];
    seen_[k] = Sighting{x[0] != 0, x[1], x[2], x[3], x[4], std::uint32_t(x[5])};
  }
  leaks_.load(std::vector<double>(s.begin() + long(head + per * seen_.size()), s.end()));
}

}  // namespace nappe
