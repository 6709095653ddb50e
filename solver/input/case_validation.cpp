#include "input/case_validation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "io/limits.hpp"
#include "model/case_error.hpp"

namespace nappe {

namespace {

// A solid thinner than this (in dx) holds no dummy layer of its own and is refused. Measured
// on the weir at dx = 4 cm to 0.5 s (README "Reliability"): a plate 0.1 dx thick let 43 fluid
// particles into it with dummy walls (0 with the hybrid wall); 0.75 dx, the weir's own plate
// at that dx, 1 (and 0).
constexpr double kMinSolidThickness = 0.5;

struct Fail {
  const std::string& file;
  [[noreturn]] void operator()(const std::string& key, const std::string& what) const {
    throw CaseError(fmt::format("{}: key '{}': {}", file, key, what));
  }
};

// The plain-name rule: 1-100 bytes, no '/', '\' or control character, not "." or ".."; a
// table's name also becomes a probes.csv column or a CSV file's name, so no ',' or '"' there.
bool plain_name(const std::string& name, bool csv) {
  bool plain = !name.empty() && name != "." && name != ".." && name.size() <= 100;
  for (unsigned char ch : name)
    plain = plain && ch >= 0x20 && ch != 0x7f && ch != '/' && ch != '\\' && !(csv && (ch == ',' || ch == '"'));
  return plain;
}

void check_name(const std::string& name, const Fail& fail) {
  if (!plain_name(name, false))
    fail("name",
         "must be a plain name (1-100 characters, no '/', '\\', control characters, not \".\" or \"..\"): it "
         "names the run folder runs/<name>");
}

// The names of [[probe]], [[boundary]], [[solid]] and [[water]] tables: a probe's name begins its
// probes.csv columns and names its files (<name>_points.csv in the run folder), and every name
// is written to the resolved case.toml and the messages.
void check_table_names(const Case& c, const Fail& fail) {
  const auto check = [&](const char* table, std::size_t k, const std::string& name) {
    if (!plain_name(name, true))
      fail(fmt::format("{}[{}].name", table, k),
           "must be a plain name (1-100 characters, no '/', '\\', ',', '\"', control characters, not \".\" or "
           "\"..\"): it names files in the run folder and probes.csv columns");
  };
  for (std::size_t k = 0; k < c.probes.size(); ++k) check("probe", k, c.probes[k].name);
  for (std::size_t k = 0; k < c.boundaries.size(); ++k) check("boundary", k, c.boundaries[k].name);
  for (std::size_t k = 0; k < c.solids.size(); ++k) check("solid", k, c.solids[k].name);
  for (std::size_t k = 0; k < c.water.size(); ++k) check("water", k, c.water[k].name);
}

void check_counts(const Case& c, const Fail& fail) {
  const double outputs = c.t_end / c.output_interval;
  if (!(outputs <= limits::kMaxOutputs))
    fail("time.output_interval", fmt::format("t_end / output_interval = {:.3g} output times (rows of probes.csv); at "
                                             "most {:g} are allowed: use a larger interval",
                                             outputs, limits::kMaxOutputs));
  const double snaps =
      (c.snapshot_interval > 0 ? c.t_end / c.snapshot_interval : 0.0) + double(c.snapshot_times.size()) + 1;
  if (!(snaps <= limits::kMaxSnapshots))
    fail(c.snapshot_interval > 0 ? "time.snapshot_interval" : "time.snapshot_times",
         fmt::format("{:.3g} VTK snapshots; at most {:g} are allowed", snaps, limits::kMaxSnapshots));
  const auto tables = [&](const char* key, std::size_t n) {
    if (n > limits::kMaxTables) fail(key, fmt::format("{} tables; at most {} are allowed", n, limits::kMaxTables));
  };
  tables("water", c.water.size());
  tables("solid", c.solids.size());
  tables("probe", c.probes.size());
  tables("check", c.checks.size());
  const auto points = [&](const std::string& key, const Polygon& p) {
    if (p.v.size() > limits::kMaxPolygonPoints)
      fail(key, fmt::format("a polygon of {} points; at most {} are allowed", p.v.size(), limits::kMaxPolygonPoints));
  };
  for (std::size_t k = 0; k < c.water.size(); ++k) points(fmt::format("water[{}].polygon", k), c.water[k].shape);
  for (std::size_t k = 0; k < c.solids.size(); ++k) points(fmt::format("solid[{}].polygon", k), c.solids[k].shape);
}

// steady_nappe_profile (probes/steady_nappe_profile.cpp): a profile that ends after it starts, a
// window > 0, and the rows it keeps (the window's output times x bins of dx) within the limit.
void check_steady_nappe_profile(const Case& c, std::size_t k, const Fail& fail) {
  const TypedTable& p = c.probes[k];
  const double x0 = p.get("x_min"), x1 = p.get("x_max"), window = p.get("window");
  if (!(x1 > x0))
    fail(fmt::format("probe[{}].x_max", k), fmt::format("found {} m; must be greater than x_min = {} m", x1, x0));
  if (!(window > 0)) fail(fmt::format("probe[{}].window", k), fmt::format("found {} s; must be > 0", window));
  const double rows = (window / c.output_interval + 2) * ((x1 - x0) / c.dx + 1);
  if (!(rows <= limits::kMaxProbeRows))
    fail(fmt::format("probe[{}].x_max", k), fmt::format("the profile keeps {:.3g} rows (the window's output times x "
                                                        "bins of dx); at most {:g} are allowed",
                                                        rows, limits::kMaxProbeRows));
}

void check_probes(const Case& c, const Fail& fail) {
  for (std::size_t k = 0; k < c.probes.size(); ++k) {
    const TypedTable& p = c.probes[k];
    for (const auto& [key, value] : p.params)
      if (const auto* v = std::get_if<std::vector<double>>(&value); v && v->size() > limits::kMaxProbeArray)
        fail(fmt::format("probe[{}].{}", k, key),
             fmt::format("{} numbers; at most {} are allowed", v->size(), limits::kMaxProbeArray));
    if (p.type == "steady_nappe_profile") check_steady_nappe_profile(c, k, fail);
    if (p.type == "jet_profile") {  // rows: times x bins of width dx over [x_min, x_max]
      const double rows = double(p.get_vec("times").size()) * ((p.get("x_max", 0) - p.get("x_min", 0)) / c.dx + 1);
      if (!(rows <= limits::kMaxProbeRows))
        fail(fmt::format("probe[{}].x_max", k), fmt::format("the profile has {:.3g} rows (times x bins of dx); at most "
                                                            "{:g} are allowed",
                                                            rows, limits::kMaxProbeRows));
    }
  }
}

// impact_pressure probes name their metrics prefix + name + reading's suffix, not after the
// probe: two with the same prefix and reading would write the same metrics, the second over
// the first.
void check_impact_metric_names(const Case& c, const Fail& fail) {
  std::vector<std::pair<std::string, std::string>> seen;  // (prefix, reading)
  for (std::size_t k = 0; k < c.probes.size(); ++k) {
    const TypedTable& p = c.probes[k];
    if (p.type != "impact_pressure") continue;
    const std::pair<std::string, std::string> names{p.get_str("prefix"), p.get_str("reading")};
    if (std::find(seen.begin(), seen.end(), names) != seen.end())
      fail(fmt::format("probe[{}].prefix", k),
           fmt::format("another impact_pressure probe has prefix \"{}\" and reading \"{}\": their metrics would "
                       "overwrite each other; give each a different prefix",
                       names.first, names.second));
    seen.push_back(names);
  }
}

void check_snapshot_times(const Case& c, const Fail& fail, bool t_end_overridden) {
  if (t_end_overridden) return;  // a shorter --t-end skips the later times
  for (double st : c.snapshot_times)
    if (st > c.t_end * (1 + 1e-12))
      fail("time.snapshot_times",
           fmt::format("found {:g} s, beyond t_end = {:g} s: times must lie in (0, t_end]", st, c.t_end));
}

void check_polygons(const Case& c, const Fail& fail) {
  const auto simple = [&](const std::string& key, const Polygon& p) {
    std::size_t a = 0, b = 0;
    if (self_intersects(p, a, b))
      fail(key, fmt::format("the polygon crosses itself: its edge from point {} to {} meets the edge from point {} to "
                            "{} (points counted counter-clockwise)",
                            a, (a + 1) % p.v.size(), b, (b + 1) % p.v.size()));
  };
  for (std::size_t k = 0; k < c.water.size(); ++k)
    if (!c.water[k].is_circle) simple(fmt::format("water[{}].polygon", k), c.water[k].shape);
  for (std::size_t k = 0; k < c.solids.size(); ++k) {
    const std::string key = fmt::format("solid[{}].polygon", k);
    simple(key, c.solids[k].shape);
    const double t = polygon_thickness(c.solids[k].shape);
    if (t < kMinSolidThickness * c.dx)
      fail(key, fmt::format("solid '{}' is {:.3g} m thick, less than {:g} dx = {:.3g} m: fluid would leak through it; "
                            "make it thicker or use a smaller dx",
                            c.solids[k].name, t, kMinSolidThickness, kMinSolidThickness * c.dx));
  }
}

// Distance along the ray o + t d (t > 0) to segment a-b; infinity when it misses.
double ray_hit(const Vec2& o, const Vec2& d, const Vec2& a, const Vec2& b) {
  const double ex = b[0] - a[0], ey = b[1] - a[1];
  const double den = d[0] * ey - d[1] * ex;
  if (den == 0) return std::numeric_limits<double>::infinity();
  const double wx = a[0] - o[0], wy = a[1] - o[1];
  const double t = (wx * ey - wy * ex) / den, s = (wx * d[1] - wy * d[0]) / den;
  return t > 1e-12 && s >= 0 && s <= 1 ? t : std::numeric_limits<double>::infinity();
}

// Whether segments p-q and a-b cross at a point inside both: touching at a corner, or lying
// along each other (the zero-width slit of a ring drawn as one polygon), is not a crossing.
bool segments_cross(const Vec2& p, const Vec2& q, const Vec2& a, const Vec2& b) {
  const auto orient = [](const Vec2& o, const Vec2& s, const Vec2& t) {
    const double cr = (s[0] - o[0]) * (t[1] - o[1]) - (s[1] - o[1]) * (t[0] - o[0]);
    return (cr > 0) - (cr < 0);
  };
  return orient(p, q, a) * orient(p, q, b) < 0 && orient(a, b, p) * orient(a, b, q) < 0;
}

}  // namespace

bool self_intersects(const Polygon& p, std::size_t& a, std::size_t& b) {
  const std::size_t n = p.v.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      if (j == i + 1 || (i == 0 && j == n - 1)) continue;  // neighbours share a corner
      if (segments_cross(p.v[i], p.v[(i + 1) % n], p.v[j], p.v[(j + 1) % n])) {
        a = i;
        b = j;
        return true;
      }
    }
  return false;
}

// From points at 1/4, 1/2 and 3/4 of every edge, the distance along the inward normal to the
// first other edge (the polygon is counter-clockwise: the inside lies to the left).
double polygon_thickness(const Polygon& p) {
  const std::size_t n = p.v.size();
  double least = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = p.v[i], b = p.v[(i + 1) % n];
    const double len = std::hypot(b[0] - a[0], b[1] - a[1]);
    if (len == 0) continue;
    const Vec2 inward{-(b[1] - a[1]) / len, (b[0] - a[0]) / len};
    for (double f : {0.25, 0.5, 0.75}) {
      const Vec2 o{a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])};
      for (std::size_t j = 0; j < n; ++j)
        if (j != i) least = std::min(least, ray_hit(o, inward, p.v[j], p.v[(j + 1) % n]));
    }
  }
  return least;
}

void validate_case(const Case& c, const std::string& file, bool t_end_overridden) {
  const Fail fail{file};
  check_name(c.name, fail);
  check_table_names(c, fail);
  check_counts(c, fail);
  check_probes(c, fail);
  check_impact_metric_names(c, fail);
  check_snapshot_times(c, fail, t_end_overridden);
  check_polygons(c, fail);
}

}  // namespace nappe
