#include "probes/probe.hpp"

#include <stdexcept>

#include <fmt/format.h>

#include "model/case_error.hpp"
#include "probes/probe_types.hpp"

namespace nappe {

// The type's factory, from its declaration (probes/probe_types.hpp); the case reader has
// checked the type's name.
std::unique_ptr<Probe> make_probe(const TypedTable& spec, const Case& c) {
  const ProbeType* t = probe_types().find(spec.type);
  if (!t) throw std::logic_error("probe type not in the registry: " + spec.type);
  return t->make(spec, c);
}

void check_probes(const Case& c) {
  for (std::size_t k = 0; k < c.probes.size(); ++k) {
    try {
      make_probe(c.probes[k], c);
    } catch (const CaseError& e) {
      const std::string what = e.what();
      if (what.rfind(c.source_path + ":", 0) == 0) throw;
      throw CaseError(fmt::format("{}: key 'probe[{}]': {}", c.source_path, k, what));
    }
  }
}

bool interpolate_fluid(const ProbeContext& ctx, double x, double y, const std::vector<double>& field, double& out) {
  double num = 0, den = 0;
  with_kernel(ctx.sp.kernel, ctx.sp.h, [&](const auto& kern) {
    ctx.grid.for_each_candidate(x, y, [&](std::uint32_t j) {
      if (ctx.ps.kind[j] != Kind::fluid) return;
      const double dx = x - ctx.ps.x[j], dy = y - ctx.ps.y[j], r2 = dx * dx + dy * dy;
      if (r2 >= kern.support2) return;
      const double wv = kern.w_r2(r2) * ctx.ps.m[j] / ctx.ps.rho[j];
      num += field[j] * wv;
      den += wv;
    });
  });
  if (den <= 0) return false;
  out = num / den;
  return true;
}

}  // namespace nappe
