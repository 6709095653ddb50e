// Still water, measured over the whole body (issue 15): the largest speed of any particle grows
// with refinement (more particles, acoustic modes damped ~ h c0 more slowly at finer dx), so it
// is no convergent measure. This probe reports instead, for the fluid:
//   rms speed       u_rms = sqrt(sum m |u|^2 / sum m)  (columns rms_speed, kinetic_energy);
//   kinetic energy  per unit mass, k = u_rms^2 / 2 (J/kg), and its decay rate, the least-
//                   squares slope of ln k against t over [after, t_end] (1/s, negative: decays);
//   coarse rms speed u_c = sqrt(sum_B |P_B|^2 / M_B / sum m), P_B and M_B the momentum and mass
//                   of the fluid in square boxes B of side `box` (m): the motion on scales
//                   fixed in metres (body-wide modes), without the particle-scale noise that
//                   averages out in a box (columns rms_speed_coarse; at t_end and mean after
//                   `after`). Its ratio to u_rms says on which scale the motion is;
//   where the motion is, at t_end: the rms speed and the share of k of the particles near a
//   corner (within `band` dx of solid in x and in y), near a wall (in one direction only), near
//   the free surface (within `band` dx of eta; eta = the top row + dx/2), and in the interior.
// The side tests sample the solid `band` dx to the left/right and below/above, so a "corner"
// is where two walls meet at a right angle, as in a tank.
#include <array>
#include <cmath>
#include <map>
#include <utility>

#include "probes/probe.hpp"
#include "probes/probe_types.hpp"
#include "probes/probes.hpp"

namespace nappe {

class StillWater final : public Probe {
 public:
  using Probe::Probe;
  std::vector<std::string> columns() const override { return {"rms_speed", "kinetic_energy", "rms_speed_coarse"}; }
  void sample(const ProbeContext& ctx, std::vector<double>& row) override {
    const double k = kinetic_energy(ctx);
    row.insert(row.end(), {std::sqrt(2 * k), k, coarse_rms_speed(ctx)});
  }
  // Least-squares sums of (t, ln k) after `after` (every step).
  void after_step(const ProbeContext& ctx) override {
    if (ctx.t < after(ctx)) return;
    const double k = kinetic_energy(ctx);
    if (!(k > 0)) return;
    const double y = std::log(k);
    fit_ = {fit_[0] + 1, fit_[1] + ctx.t, fit_[2] + ctx.t * ctx.t, fit_[3] + y, fit_[4] + ctx.t * y};
    u_rms_sum_ += std::sqrt(2 * k);
    u_coarse_sum_ += coarse_rms_speed(ctx);
  }
  std::vector<double> save_state() const override {
    return {fit_[0], fit_[1], fit_[2], fit_[3], fit_[4], u_rms_sum_, u_coarse_sum_};
  }
  void load_state(const std::vector<double>& s) override {
    if (s.size() != 7) return;
    fit_ = {s[0], s[1], s[2], s[3], s[4]};
    u_rms_sum_ = s[5];
    u_coarse_sum_ = s[6];
  }
  void finish(const ProbeContext& ctx, Metrics& m) override {
    const double k = kinetic_energy(ctx);
    m["rms_speed"] = std::sqrt(2 * k);
    m["kinetic_energy"] = k;
    const double n = fit_[0], det = n * fit_[2] - fit_[1] * fit_[1];
    m["kinetic_energy_decay_rate"] = n >= 3 && det > 0 ? (n * fit_[4] - fit_[1] * fit_[3]) / det : NAN;
    m["rms_speed_mean"] = n > 0 ? u_rms_sum_ / n : NAN;
    m["rms_speed_coarse"] = coarse_rms_speed(ctx);
    m["rms_speed_coarse_mean"] = n > 0 ? u_coarse_sum_ / n : NAN;
    regions(ctx, m);
  }

 private:
  double after(const ProbeContext& ctx) const { return std::min(spec_.get("after"), 0.5 * ctx.c.t_end); }

  static double kinetic_energy(const ProbeContext& ctx) {
    double e = 0, mass = 0;
    for (std::size_t i = 0; i < ctx.ps.size(); ++i)
      if (ctx.ps.kind[i] == Kind::fluid) {
        e += ctx.ps.m[i] * (ctx.ps.u[i] * ctx.ps.u[i] + ctx.ps.v[i] * ctx.ps.v[i]);
        mass += ctx.ps.m[i];
      }
    return mass > 0 ? 0.5 * e / mass : NAN;
  }

  // u_c: the fluid's momentum and mass summed in boxes of side `box` (cell (floor(x/box),
  // floor(y/box))), then sqrt(sum |P_B|^2 / M_B / sum m).
  double coarse_rms_speed(const ProbeContext& ctx) const {
    const double box = spec_.get("box");
    std::map<std::pair<long, long>, std::array<double, 3>> boxes;  // P_x, P_y, M
    double mass = 0;
    for (std::size_t i = 0; i < ctx.ps.size(); ++i) {
      if (ctx.ps.kind[i] != Kind::fluid) continue;
      auto& b = boxes[{std::lround(std::floor(ctx.ps.x[i] / box)), std::lround(std::floor(ctx.ps.y[i] / box))}];
      b[0] += ctx.ps.m[i] * ctx.ps.u[i];
      b[1] += ctx.ps.m[i] * ctx.ps.v[i];
      b[2] += ctx.ps.m[i];
      mass += ctx.ps.m[i];
    }
    double e = 0;
    for (const auto& [key, b] : boxes) e += (b[0] * b[0] + b[1] * b[1]) / b[2];
    return mass > 0 ? std::sqrt(e / mass) : NAN;
  }

  // 0 corner, 1 wall, 2 surface, 3 interior (a corner or wall particle near the surface counts
  // as corner or wall).
  int region(const ProbeContext& ctx, std::size_t i, double band, double eta) const {
    const double x = ctx.ps.x[i], y = ctx.ps.y[i];
    const bool near_x = ctx.scene.inside_solid(x - band, y) || ctx.scene.inside_solid(x + band, y);
    const bool near_y = ctx.scene.inside_solid(x, y - band) || ctx.scene.inside_solid(x, y + band);
    if (near_x && near_y) return 0;
    if (near_x || near_y) return 1;
    return eta - y <= band ? 2 : 3;
  }

  void regions(const ProbeContext& ctx, Metrics& m) const {
    const double band = spec_.get("band") * ctx.c.dx;
    const double eta = ctx.scene.water_eta.empty() ? INFINITY : ctx.scene.water_eta[0];
    std::array<double, 4> e{}, mass{};
    std::array<long, 4> count{};
    double e_all = 0;
    for (std::size_t i = 0; i < ctx.ps.size(); ++i) {
      if (ctx.ps.kind[i] != Kind::fluid) continue;
      const int r = region(ctx, i, band, eta);
      const double ei = ctx.ps.m[i] * (ctx.ps.u[i] * ctx.ps.u[i] + ctx.ps.v[i] * ctx.ps.v[i]);
      e[r] += ei;
      mass[r] += ctx.ps.m[i];
      ++count[r];
      e_all += ei;
    }
    const char* names[4] = {"corner", "wall", "surface", "interior"};
    long total = 0;
    for (long c : count) total += c;
    for (int r = 0; r < 4; ++r) {
      m[std::string("rms_speed_") + names[r]] = mass[r] > 0 ? std::sqrt(e[r] / mass[r]) : NAN;
      m[std::string("kinetic_energy_share_") + names[r]] = e_all > 0 ? e[r] / e_all : NAN;
      m[std::string("particle_share_") + names[r]] = total > 0 ? double(count[r]) / double(total) : NAN;
    }
  }

  std::array<double, 5> fit_{};  // n, sum t, sum t^2, sum ln k, sum t ln k
  double u_rms_sum_ = 0, u_coarse_sum_ = 0;
};

namespace {
const ProbeType kType{
    "still_water",
    "motion of water at rest over the whole body: rms speed and kinetic energy per unit mass against time, "
    "their decay rate, and where the motion is (corner, wall, surface, interior bands)",
    {optional_key("after", ParamKind::number, "s",
                  "the decay rate and mean rms speed are fitted after this time (capped at t_end/2)", 1.0),
     optional_key("band", ParamKind::number, "-", "width of the corner, wall and surface bands in dx", 3.0),
     optional_key("box", ParamKind::number, "m", "side of the boxes of the coarse rms speed", 0.1)},
    [](const TypedTable& s, const Case&) -> std::unique_ptr<Probe> { return std::make_unique<StillWater>(s); }};
const Registrar<ProbeType> reg{kType};
}  // namespace

}  // namespace nappe
