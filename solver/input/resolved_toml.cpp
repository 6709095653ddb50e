// The resolved configuration, every default filled in, as TOML (nappe check; case.toml of a run).
#include <sstream>

#include <toml++/toml.h>

#include "input/case_file.hpp"
#include "integrators/integrator.hpp"
#include "walls/wall_model.hpp"

namespace nappe {

namespace {
toml::array to_array(const std::vector<double>& v) {
  toml::array a;
  for (double x : v) a.push_back(x);
  return a;
}
toml::array polygon_array(const Polygon& p) {
  toml::array a;
  for (const auto& q : p.v) a.push_back(toml::array{q[0], q[1]});
  return a;
}
}  // namespace

// Long (~90 lines) on purpose: one line per key of the case file, table by table in the order
// the reader reads them, so that the two can be compared side by side.
std::string resolved_toml(const Case& c) {
  toml::table t;
  t.insert("name", c.name);
  t.insert("description", c.description);
  t.insert("physics", toml::table{{"rho0", c.rho0},
                                  {"gamma", c.gamma},
                                  {"gravity", c.gravity},
                                  {"c0", c.effective_c0()},
                                  {"c0_factor", c.c0_factor},
                                  {"u_max", c.effective_u_max()}});
  if (c.nu > 0) t["physics"].as_table()->insert("nu", c.nu);  // only when on: older runs' inputs hash as before
  t.insert("discretisation", toml::table{{"dx", c.dx},
                                         {"kernel", std::string(name_of(c.kernel))},
                                         {"h_over_dx", c.h() / c.dx},
                                         {"kernel_table", c.kernel_table},
                                         {"neighbour_skin", c.neighbour_skin},
                                         {"lattice_origin", toml::array{c.lattice_origin[0], c.lattice_origin[1]}}});
  t.insert("scheme", toml::table{{"wall", c.wall->name},
                                 {"density", std::string(name_of(c.density))},
                                 {"integrator", c.integrator->name},
                                 {"cfl", c.effective_cfl()},
                                 {"delta", c.delta},
                                 {"diffusion_hydrostatic_correction", c.diffusion_hydrostatic_correction},
                                 {"artificial_viscosity", c.effective_alpha()}});
  toml::table wall;  // every wall model's keys (walls/wall_model.hpp), resolved
  for (const auto& [key, value] : c.resolved_wall_params()) wall.insert(key, value);
  t.insert("wall", wall);
  t.insert("time", toml::table{{"t_end", c.t_end},
                               {"output_interval", c.output_interval},
                               {"snapshot_interval", c.snapshot_interval},
                               {"settle_time", c.settle_time},
                               {"snapshot_times", to_array(c.snapshot_times)}});
  if (!c.domain_auto)
    t.insert("domain", toml::table{{"box", toml::array{c.domain[0], c.domain[1], c.domain[2], c.domain[3]}}});
  t.insert("guard", toml::table{{"max_density_deviation", c.max_density_deviation}});
  t.insert("outcome", toml::table{{"noise_level", c.outcome.noise_level},
                                  {"pairing_distance", c.outcome.pairing_distance},
                                  {"pairing_share", c.outcome.pairing_share},
                                  {"energy_growth", c.outcome.energy_growth}});
  toml::array solids, water, probes, checks;
  for (const auto& s : c.solids) solids.push_back(toml::table{{"name", s.name}, {"polygon", polygon_array(s.shape)}});
  for (const auto& w : c.water) {
    toml::table wt{{"name", w.name}};
    if (w.is_circle) wt.insert("circle", toml::array{w.cx, w.cy, w.radius});
    else wt.insert("polygon", polygon_array(w.shape));
    wt.insert("velocity", toml::array{w.velocity[0], w.velocity[1]});
    wt.insert("velocity_gradient", toml::array{w.velocity_gradient[0], w.velocity_gradient[1], w.velocity_gradient[2],
                                               w.velocity_gradient[3]});
    static const char* kP[] = {"hydrostatic", "zero", "strain_disc"};
    wt.insert("initial_pressure", kP[int(w.initial_pressure)]);
    water.push_back(wt);
  }
  const auto typed = [](const TypedTable& p) {  // a [[probe]] or [[boundary]] table
    toml::table pt{{"type", p.type}, {"name", p.name}};
    for (const auto& [k, v] : p.params) {
      if (auto d = std::get_if<double>(&v)) pt.insert(k, *d);
      else if (auto s = std::get_if<std::string>(&v)) pt.insert(k, *s);
      else if (auto b = std::get_if<bool>(&v)) pt.insert(k, *b);
      else pt.insert(k, to_array(std::get<std::vector<double>>(v)));
    }
    return pt;
  };
  for (const auto& p : c.probes) probes.push_back(typed(p));
  toml::array boundaries;
  for (const auto& b : c.boundaries) boundaries.push_back(typed(b));
  for (const auto& ck : c.checks) {
    toml::table ct{{"metric", ck.metric}, {"profile", std::string(kCheckProfileNames[int(ck.profile)])}};
    if (ck.has_min) ct.insert("min", ck.min);
    if (ck.has_max) ct.insert("max", ck.max);
    if (ck.has_reference) ct.insert("reference", ck.reference);
    if (ck.tolerance > 0) ct.insert("tolerance", ck.tolerance);
    if (ck.rel_tolerance > 0) ct.insert("rel_tolerance", ck.rel_tolerance);
    if (!ck.unit.empty()) ct.insert("unit", ck.unit);
    if (!ck.label.empty()) ct.insert("label", ck.label);
    if (ck.max_dx > 0) ct.insert("max_dx", ck.max_dx);
    if (ck.min_dx > 0) ct.insert("min_dx", ck.min_dx);
    if (!ck.gate) ct.insert("gate", false);
    if (!ck.only_wall.empty()) {
      toml::array a;
      for (const auto& w : ck.only_wall) a.push_back(w);
      ct.insert("only_wall", a);
    }
    checks.push_back(ct);
  }
  if (!solids.empty()) t.insert("solid", solids);
  t.insert("water", water);
  if (!probes.empty()) t.insert("probe", probes);
  if (!boundaries.empty()) t.insert("boundary", boundaries);
  if (!c.steady.metrics.empty()) {
    toml::array names;
    for (const auto& m : c.steady.metrics) names.push_back(m);
    t.insert("steady", toml::table{{"metrics", names},
                                   {"window", c.steady.window},
                                   {"tolerance", c.steady.tolerance},
                                   {"min_time", c.steady.min_time}});
  }
  if (!checks.empty()) t.insert("check", checks);
  std::ostringstream os;
  os << "# resolved configuration of " << c.source_path << " (every default filled in)\n" << t << "\n";
  return os.str();
}

}  // namespace nappe
