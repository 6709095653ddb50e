// The resolved configuration, every default filled in, as TOML (nappe check; case.toml of a run).
// The tables of single keys are written by the reader's own calls (input/case_tables.cpp), so
// that a key is declared once; the arrays of tables are written as the case lists them.
#include <sstream>

#include <toml++/toml.h>

#include "input/case_file.hpp"
#include "input/case_tables.hpp"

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

// Every key of the tables of single keys, as the run uses it: the reader's calls with a Reader
// that writes back, over the case with its derived values filled in (c0, u_max, h_over_dx, cfl,
// artificial_viscosity, the walls' "0: ..." keys).
toml::table scalar_tables(const Case& c) {
  Case shown = c;
  shown.c0 = c.effective_c0();
  shown.u_max = c.effective_u_max();
  shown.h_over_dx = c.h() / c.dx;
  shown.cfl = c.effective_cfl();
  shown.artificial_viscosity = c.effective_alpha();
  shown.wall_params = c.resolved_wall_params();
  toml::table t;
  const toml::table none;
  case_reader::Reader writer(c.source_path, nullptr, &t);
  case_reader::read_scalar_tables(writer, none, shown);
  case_reader::read_steady(writer, none, shown);
  if (!(c.nu > 0)) t["physics"].as_table()->erase("nu");  // only when on: older runs' inputs hash as before
  if (c.steady.metrics.empty()) t.erase("steady");
  else {
    toml::array names;
    for (const auto& m : c.steady.metrics) names.push_back(m);
    t["steady"].as_table()->insert("metrics", names);
  }
  return t;
}

toml::table water_table(const WaterRegion& w) {
  toml::table wt{{"name", w.name}};
  if (w.is_circle) wt.insert("circle", toml::array{w.cx, w.cy, w.radius});
  else wt.insert("polygon", polygon_array(w.shape));
  wt.insert("velocity", toml::array{w.velocity[0], w.velocity[1]});
  const auto& G = w.velocity_gradient;
  wt.insert("velocity_gradient", toml::array{G[0], G[1], G[2], G[3]});
  static const char* kP[] = {"hydrostatic", "zero", "strain_disc"};
  wt.insert("initial_pressure", kP[int(w.initial_pressure)]);
  return wt;
}

// A [[probe]] or [[boundary]] table: its type, name and the keys the case gives.
toml::table typed_table(const TypedTable& p) {
  toml::table pt{{"type", p.type}, {"name", p.name}};
  for (const auto& [k, v] : p.params) {
    if (auto d = std::get_if<double>(&v)) pt.insert(k, *d);
    else if (auto s = std::get_if<std::string>(&v)) pt.insert(k, *s);
    else if (auto b = std::get_if<bool>(&v)) pt.insert(k, *b);
    else pt.insert(k, to_array(std::get<std::vector<double>>(v)));
  }
  return pt;
}

// A [[check]]: the keys it gives (a bound, a reference, a tolerance is there only when set).
toml::table check_table(const CheckSpec& ck) {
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
  return ct;
}

template <class Item, class Fn>
void insert_array(toml::table& t, const char* key, const std::vector<Item>& items, Fn&& table_of,
                  bool even_empty = false) {
  toml::array a;
  for (const auto& item : items) a.push_back(table_of(item));
  if (even_empty || !a.empty()) t.insert(key, a);
}

}  // namespace

std::string resolved_toml(const Case& c) {
  toml::table t = scalar_tables(c);
  insert_array(t, "solid", c.solids, [](const SolidRegion& s) {
    return toml::table{{"name", s.name}, {"polygon", polygon_array(s.shape)}};
  });
  insert_array(t, "water", c.water, water_table, true);
  insert_array(t, "probe", c.probes, typed_table);
  insert_array(t, "boundary", c.boundaries, typed_table);
  insert_array(t, "check", c.checks, check_table);
  std::ostringstream os;
  os << "# resolved configuration of " << c.source_path << " (every default filled in)\n" << t << "\n";
  return os.str();
}

}  // namespace nappe
