// First contact: the first time any fluid particle enters a region (for the weir: the nappe
// reaching the floor downstream of the plate). Checked after every step, so the time is
// resolved to one time step.
#include <cmath>

#include <fmt/format.h>

#include "io/case_file.hpp"

#include "probes/probe.hpp"
#include "probes/probes.hpp"

namespace nappe {

class FirstContact final : public Probe {
 public:
  using Probe::Probe;
  std::vector<std::string> columns() const override { return {"contact"}; }
  void sample(const ProbeContext&, std::vector<double>& row) override { row.push_back(std::isfinite(t_) ? 1.0 : 0.0); }
  void after_step(const ProbeContext& ctx) override {
    if (std::isfinite(t_)) return;
    const auto r = spec_.get_vec("region");
    const double top = spec_.params.count("band_dx") ? r[1] + spec_.get("band_dx", 0) * ctx.c.dx : r[3];
    for (std::size_t i = 0; i < ctx.ps.size(); ++i)
      if (ctx.ps.kind[i] == Kind::fluid && ctx.ps.x[i] >= r[0] && ctx.ps.x[i] <= r[2] && ctx.ps.y[i] >= r[1] &&
          ctx.ps.y[i] <= top) {
        t_ = ctx.t;
        return;
      }
  }
  void finish(const ProbeContext&, Metrics& m) override { m[spec_.get_str("metric", name())] = t_; }
  std::vector<double> save_state() const override { return {t_}; }
  void load_state(const std::vector<double>& s) override { t_ = s.empty() ? NAN : s[0]; }

 private:
  double t_ = NAN;
};

std::unique_ptr<Probe> make_first_contact(const ProbeSpec& s) {
  if (s.get_vec("region").size() != 4)
    throw CaseError(fmt::format("probe '{}' (first_contact): key 'region': found {} numbers, expected [x0, y0, x1, y1]",
                                s.name, s.get_vec("region").size()));
  return std::make_unique<FirstContact>(s);
}

}  // namespace nappe
