// Inlet buffer (docs/open_boundaries.md section 2): columns of fluid particles upstream of the
// inlet line x1, at least a kernel support deep, that move downstream with the inflow velocity
// U; a buffer particle that crosses x1 becomes fluid of the domain, and a new buffer particle
// takes its place one buffer length behind it (the buffer's lattice is translated, as in
// SPHinXsys's EmitterInflowInjection and the inflow buffers of Federico et al. 2012, Eur. J.
// Mech. B 34, and Tafuni et al. 2018, CMAME 342). Two modes:
//   discharge: q per unit width is prescribed; the depth follows the fluid's level just inside
//              the inlet (N rows of particles), and U = q / (N dx), so that the buffer delivers
//              exactly q in particle volume (each row carries dx of depth);
//   level:     the level is fixed (a constant-head tank), U is the fluid's mean velocity next to
//              the buffer (never negative).
// Buffer pressure: hydrostatic from the buffer's level, p = rho0 g (eta - y), eta = y0 +
// (N + 1/2) dx; why not extrapolated from the fluid: docs/open_boundaries.md section 3.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "boundaries/open_boundary.hpp"
#include "model/case_error.hpp"

namespace nappe {

namespace {

// The buffer as the particles fill it. Its rect is drawn on the lattice's lines (x1 and y0 on
// lattice_origin + k dx); in the half-inside layout the particles stand dx/2 off those lines
// (Case::particle_origin), so its columns stand at x1 + dx/2 - k dx and its rows at
// y0 + dx/2 + (k - 1) dx: the rect is the particles' one shifted by (+dx/2, -dx/2) in x and y0,
// the first column of the domain at x1 + dx/2 and the buffer's cells tiling [x0, x1] x [y0, ...).
Rect buffer_rect(const Rect& drawn, const Case& c) {
  if (!c.walls_half_inside) return drawn;
  const double s = 0.5 * c.dx;
  return {drawn.x0 + s, drawn.y0 - s, drawn.x1 + s, drawn.y1};
}

class Inlet final : public OpenBoundary {
 public:
  Inlet(const TypedTable& spec, const Case& c, std::uint8_t zone)
      : OpenBoundary(spec, zone), r_(buffer_rect(rect_of(spec), c)), dx_(c.dx),
        by_level_(spec.get_str("mode") == "level"), q_(spec.get("q")),
        cols_(std::max(1L, std::lround((r_.x1 - r_.x0) / c.dx))),
        max_rows_(std::max(1L, static_cast<long>(std::floor((r_.y1 - r_.y0) / c.dx - 0.5 + 1e-9)))) {
    const std::string mode = spec.get_str("mode");
    const auto fail = [&](const std::string& key, const std::string& what) {
      throw CaseError(
          fmt::format("{}: key 'boundary[{}].{}' (inlet '{}'): {}", c.source_path, zone - 1, key, spec.name, what));
    };
    if (mode != "discharge" && mode != "level")
      fail("mode", fmt::format("found \"{}\", allowed: discharge, level", mode));
    if (!by_level_ && !(q_ > 0))
      fail("q", fmt::format("found {} m^2/s: the prescribed discharge per unit width must be > 0", q_));
    const double level = spec.get("level");
    if (!(level >= r_.y0 + 1.5 * dx_ && level <= r_.y1 + 1e-9))
      fail("level", fmt::format("found {} m: the inflow's level must lie between the bed + 1.5 dx ({} m) and the top "
                                "of the buffer rect ({} m)",
                                level, r_.y0 + 1.5 * dx_, r_.y1));
    rows_ = rows_for_level(level);
    u_ = by_level_ ? 0.0 : q_ / (rows_ * dx_);
  }

  void populate(Particles& ps, const BoundaryContext& ctx) override {
    for (long col = 1; col <= cols_; ++col)
      for (long row = 1; row <= rows_; ++row) add(ps, ctx, r_.x1 - col * dx_, row);
  }

  void impose(const Particles&, std::size_t i, Rates& r) const override {
    r.dx[i] = u_;  // the buffer moves as one, downstream, its state held
    r.dy[i] = r.du[i] = r.dv[i] = r.drho[i] = 0.0;
  }

  bool exchange(Particles& ps, const BoundaryContext& ctx) override {
    bool changed = backflow(ps, ctx);
    changed = (by_level_ ? follow_velocity(ps) : follow_level(ps, ctx)) || changed;
    return cross(ps, ctx) || changed;
  }

  std::vector<double> save_state() const override { return {double(rows_), u_}; }
  // Rows a whole number the buffer can hold; U the discharge's q / (N dx), or (level mode) >= 0.
  std::string state_problem(const std::vector<double>& s) const override {
    if (s.size() != 2) return fmt::format("{} numbers, not 2 (rows, velocity)", s.size());
    if (!(s[0] >= 1 && s[0] <= double(max_rows_) && s[0] == std::floor(s[0])))
      return fmt::format("{} rows; the buffer holds 1 to {}", s[0], max_rows_);
    const double u = by_level_ ? s[1] : q_ / (s[0] * dx_);
    if (!(std::isfinite(s[1]) && s[1] >= 0 && s[1] == u))
      return fmt::format("velocity {} m/s{}", s[1], by_level_ ? "" : fmt::format(", not q / (N dx) = {} m/s", u));
    return "";
  }
  void load_state(const std::vector<double>& s) override {
    if (s.size() == 2) {
      rows_ = static_cast<long>(s[0]);
      u_ = s[1];
    }
  }

 private:
  long rows_for_level(double eta) const { return std::clamp(std::lround((eta - r_.y0) / dx_ - 0.5), 1L, max_rows_); }
  double eta() const { return r_.y0 + (rows_ + 0.5) * dx_; }

  void add(Particles& ps, const BoundaryContext& ctx, double x, long row) const {
    const double y = r_.y0 + row * dx_;
    const double rho = hydrostatic_density(ctx.eos, ctx.c.rho0, ctx.c.gravity, eta(), y);
    ps.insert(static_cast<std::uint32_t>(ctx.ledger.next_id++), zone_, x, y, u_, 0.0, rho, rho * dx_ * dx_);
  }

  // Sums over the domain's fluid beside the inlet with the hat weight w(s) = (1 - |s|/L)/L,
  // s = x - (x1 + L), L = 3 dx: on a lattice of spacing dx its samples sum to 1/dx exactly
  // (linear B-splines are a partition of unity), so sum V w / dx is the number of rows of
  // particles, whatever the lattice's offset. Returns sum V w, and sum V u w in vu.
  double beside(const Particles& ps, double& vu) const {
    const double L = 3.0 * dx_, xm = r_.x1 + L;
    double v = 0;
    vu = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
      if (ps.kind[i] != Kind::fluid || ps.zone[i] != 0 || ps.y[i] < r_.y0) continue;
      const double s = std::abs(ps.x[i] - xm);
      if (s >= L) continue;
      const double w = (1.0 - s / L) / L * ps.m[i] / ps.rho[i];
      v += w;
      vu += w * ps.u[i];
    }
    return v;
  }

  // Discharge mode: the depth follows the fluid's level beside the inlet, with a hysteresis of
  // 3/4 of a row (a row more or less changes U by 1/N). Returns whether the buffer changed.
  bool follow_level(Particles& ps, const BoundaryContext& ctx) {
    double vu;
    const double rows_measured = beside(ps, vu) / dx_;
    if (std::abs(rows_measured - double(rows_)) <= 0.75) return false;
    const long rows = std::clamp(std::lround(rows_measured), 1L, max_rows_);
    if (rows == rows_) return false;
    rows_ = rows;
    u_ = q_ / (rows_ * dx_);
    reshape(ps, ctx);
    return true;
  }

  // Level mode: U is the fluid's mean velocity beside the inlet.
  bool follow_velocity(Particles& ps) {
    double vu;
    const double v = beside(ps, vu);
    u_ = v > 0 ? std::max(0.0, vu / v) : 0.0;
    for (std::size_t i = 0; i < ps.size(); ++i)
      if (ps.zone[i] == zone_) ps.u[i] = u_;
    return false;
  }

  // The buffer with rows_ rows: rows above removed, missing rows added to each column (a column
  // is known by its first row), every buffer particle at U and the new level's hydrostatic density.
  void reshape(Particles& ps, const BoundaryContext& ctx) {
    std::vector<std::uint8_t> keep(ps.size(), 1);
    std::vector<double> columns;
    std::vector<long> top;
    for (std::size_t i = 0; i < ps.size(); ++i) {
      if (ps.zone[i] != zone_) continue;
      const long row = std::lround((ps.y[i] - r_.y0) / dx_);
      if (row > rows_) {
        keep[i] = 0;
        continue;
      }
      ps.u[i] = u_;
      ps.rho[i] = hydrostatic_density(ctx.eos, ctx.c.rho0, ctx.c.gravity, eta(), ps.y[i]);
      if (row == 1) {
        columns.push_back(ps.x[i]);
        top.push_back(1);
      }
    }
    for (std::size_t i = 0; i < ps.size(); ++i) {
      if (ps.zone[i] != zone_ || !keep[i]) continue;
      const long row = std::lround((ps.y[i] - r_.y0) / dx_);
      for (std::size_t k = 0; k < columns.size(); ++k)
        if (std::abs(ps.x[i] - columns[k]) < 0.5 * dx_) top[k] = std::max(top[k], row);
    }
    ps.compact(keep);
    for (std::size_t k = 0; k < columns.size(); ++k)
      for (long row = top[k] + 1; row <= rows_; ++row) add(ps, ctx, columns[k], row);
  }

  // Fluid of the domain that went back upstream, more than dx/2 behind the inlet line (over the
  // buffer's top, when the level beside it stands above the buffer's): it would run over the
  // buffer and off its rear end. Removed, and booked as negative inflow (mass_in is net).
  bool backflow(Particles& ps, const BoundaryContext& ctx) const {
    return remove_where(ps, [&](std::size_t i) {
      if (ps.kind[i] != Kind::fluid || ps.zone[i] != 0 || ps.x[i] >= r_.x1 - 0.5 * dx_ || ps.y[i] < r_.y0) return false;
      ctx.ledger.mass_in -= ps.m[i];
      return true;
    });
  }

  // Buffer particles past x1 join the domain (booked as mass in); each is replaced one buffer
  // length upstream, and the new column gets the rows the level asks for.
  bool cross(Particles& ps, const BoundaryContext& ctx) {
    const std::size_t n = ps.size();
    long top = 0;
    double x_new = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (ps.zone[i] != zone_ || ps.x[i] < r_.x1) continue;
      ps.zone[i] = 0;
      ctx.ledger.mass_in += ps.m[i];
      const long row = std::lround((ps.y[i] - r_.y0) / dx_);
      x_new = ps.x[i] - cols_ * dx_;
      if (row <= rows_) add(ps, ctx, x_new, row);
      top = std::max(top, row);
    }
    if (top == 0) return false;
    for (long row = top + 1; row <= rows_; ++row) add(ps, ctx, x_new, row);
    return true;
  }

  const Rect r_;
  const double dx_;
  const bool by_level_;
  const double q_;
  const long cols_, max_rows_;
  long rows_ = 1;
  double u_ = 0;
};

std::unique_ptr<OpenBoundary> make(const TypedTable& s, const Case& c, std::uint8_t zone) {
  return std::make_unique<Inlet>(s, c, zone);
}

const BoundaryType kType{
    .name = "inlet",
    .doc =
        "inflow buffer upstream of the inlet line x1 (flow in +x): prescribed discharge q (depth follows the level "
        "beside it) or prescribed level; hydrostatic buffer pressure",
    .keys = {required("rect", ParamKind::vector, "m",
                      "[x0, y0, x1, y1]: the buffer (x1 - x0 >= kernel support), x1 the inlet line, y0 the bed, y1 the "
                      "highest level the inflow may reach; x1 and y0 on the particle lattice"),
             optional_key("mode", ParamKind::string, "-",
                          "discharge: q prescribed, the depth follows the level; level: the "
                          "level prescribed, the velocity follows the fluid",
                          std::string("discharge")),
             optional_key("q", ParamKind::number, "m^2/s", "discharge per unit width (mode = discharge; > 0)", 0.0),
             required("level", ParamKind::number, "m",
                      "free-surface elevation of the inflow: its start (discharge) or its fixed value (level)")},
    .make = &make,
    .role = BoundaryRole::inlet,
};
const Registrar<BoundaryType> reg{kType};

}  // namespace

}  // namespace nappe
