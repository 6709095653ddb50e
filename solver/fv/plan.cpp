// The FV sampling plan from the case's probes (plan.hpp).
#include "fv/plan.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "model/case_error.hpp"

namespace nappe::fv {

namespace {

Column column_at(const Grid& g, const std::string& name, double x, double y_above) {
  Column col{name, g.column(x), {}};
  for (int j = 0; j < g.ny; ++j)
    if (g.is_fluid(col.i, j) && g.yc(j) > y_above) col.rows.push_back(j);
  return col;
}

// [steady]'s metrics ("<weir probe>.<column>") as the weir columns the FV side samples.
std::vector<std::string> steady_columns(const Case& c, const Plan& p) {
  static const std::vector<std::string> allowed{"q_section", "h0_gauge", "q_volume", "h0_volume", "q_rehbock"};
  std::vector<std::string> cols;
  for (const auto& m : c.steady.metrics) {
    const auto dot = m.find('.');
    const std::string probe = m.substr(0, dot), col = dot == std::string::npos ? "" : m.substr(dot + 1);
    if (!p.has_weir || probe != p.weir.name || std::find(allowed.begin(), allowed.end(), col) == allowed.end()) {
      const std::string watched = p.has_weir ? p.weir.name + ".{q_section, h0_gauge, q_volume, h0_volume, q_rehbock}"
                                             : std::string("(this case has no weir_rating probe)");
      throw CaseError(
          fmt::format("{}: key 'steady.metrics': \"{}\" has no FV counterpart; nappe fv watches the "
                      "weir_rating probe's columns: {}",
                      c.source_path, m, watched));
    }
    cols.push_back(col);
  }
  return cols;
}

}  // namespace

const Column* Plan::column(const std::string& name) const {
  for (const auto& c : columns)
    if (c.name == name) return &c;
  return nullptr;
}

Plan make_plan(const Case& c, const Grid& g, double t_end) {
  Plan p;
  const double big = 1e6;
  for (const auto& pr : c.probes) {
    if (pr.type == "weir_rating" && !p.has_weir) {
      WeirPlan& w = p.weir;
      w.name = pr.name;
      w.crest = pr.get("crest");
      w.section_x = pr.get("section_x");
      w.plate_x = pr.get("plate_x");
      w.gauge_x = pr.get("gauge_x");
      const auto res = pr.get_vec("reservoir");
      w.res0 = res.size() > 0 ? res[0] : 0;
      w.res1 = res.size() > 1 ? res[1] : 0;
      w.window = pr.get("window");
      w.wall_x = pr.get("wall_x");
      w.floor = pr.get("floor");
      w.has_q_reference = pr.has("q_reference");
      w.q_reference = pr.get("q_reference", 0.0);
      p.has_weir = true;
      // Every cell whose upper half is above the crest: where the crest falls inside a cell
      // (coarse lattices), that cell is fluid and carries flow.
      p.columns.push_back(column_at(g, "section", w.section_x, w.crest - 0.5 * g.dx + 1e-9 * g.dx));
      p.columns.push_back(column_at(g, "gauge", w.gauge_x, -big));
      p.columns.push_back(column_at(g, "wall", w.wall_x + 1.5 * g.dx, -big));
      p.zones.push_back({"downstream", w.plate_x, -big, big, big, "volIntegrate", false});
      p.zones.push_back({"reservoir", w.res0, -big, w.res1, big, "volIntegrate", false});
      if (g.inlet || g.has_outlet()) p.zones.push_back({"stored", -big, -big, big, big, "volIntegrate", true});
    } else if (pr.type == "first_contact") {
      const auto r = pr.get_vec("region");
      if (r.size() != 4) continue;
      const double top = pr.has("band_dx") ? r[1] + pr.get("band_dx") * g.dx : r[3];
      ContactPlan k;
      k.name = pr.name;
      k.metric = pr.get_str("metric", pr.name);
      k.zone = p.contacts.empty() ? "contact" : "contact" + std::to_string(p.contacts.size());
      k.body = pr.get_str("body");
      if (pr.has("point")) {
        const auto pt = pr.get_vec("point");
        k.px = pt[0];
        k.py = pt[1];
      }
      // Closed at both ends in x like the SPH probe; in y the cells whose centre is in the band.
      k.x0 = r[0];
      k.y0 = r[1];
      k.x1 = r[2] + 1e-9;
      k.y1 = std::max(top, r[1] + 0.5 * g.dx + 1e-9);
      p.zones.push_back({k.zone, k.x0, k.y0, k.x1, k.y1, "max", true});
      if (k.body != "any") p.body_fields_until = std::max(p.body_fields_until, std::min(t_end, pr.get("until", t_end)));
      p.contacts.push_back(k);
    } else if (pr.type == "jet_profile" && p.profile_times.empty()) {
      p.profile_times = pr.get_vec("times");
      p.profile_x0 = pr.get("x_min", 0);
      p.profile_x1 = pr.get("x_max", 0);
    } else {
      p.skipped.push_back(pr.type + " '" + pr.name + "'");
    }
  }
  std::vector<double> t = c.snapshot_times;
  if (!c.steady.metrics.empty()) {
    p.steady_columns = steady_columns(c, p);
    for (double ts = 2 * c.steady.window; ts < t_end; ts += c.steady.window) t.push_back(ts);
  }
  t.insert(t.end(), p.profile_times.begin(), p.profile_times.end());
  t.push_back(t_end);
  std::sort(t.begin(), t.end());
  for (double x : t)
    if (x > 0 && x <= t_end * (1 + 1e-12) && (p.field_times.empty() || x - p.field_times.back() > 1e-9))
      p.field_times.push_back(x);
  return p;
}

}  // namespace nappe::fv
