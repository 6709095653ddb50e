#include "input/case_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <span>
#include <sstream>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <toml++/toml.h>

#include "boundaries/open_boundary.hpp"
#include "input/case_reader.hpp"
#include "input/case_tables.hpp"
#include "input/case_validation.hpp"
#include "integrators/integrator.hpp"
#include "io/input_file.hpp"
#include "io/limits.hpp"
#include "kernels/kernels.hpp"
#include "probes/probe.hpp"
#include "probes/probe_types.hpp"
#include "walls/wall_model.hpp"

namespace nappe {

namespace {

using namespace case_reader;

Polygon read_shape(Reader& r, const toml::table& t, const std::string& prefix, bool allow_circle, bool& is_circle,
                   double& cx, double& cy, double& radius) {
  const toml::node* rect = r.find(t, prefix, "rect");
  const toml::node* poly = r.find(t, prefix, "polygon");
  const toml::node* circ = allow_circle ? r.find(t, prefix, "circle") : nullptr;
  const int given = (rect != nullptr) + (poly != nullptr) + (circ != nullptr);
  const std::string shapes = allow_circle ? "rect, polygon or circle" : "rect or polygon";
  if (given != 1)
    r.fail(prefix + "rect", rect ? rect : (poly ? poly : circ),
           fmt::format("give exactly one shape ({}); found {}", shapes, given));
  is_circle = false;
  if (rect) {
    auto v = r.numbers(rect, prefix + "rect", 4, "[x0, y0, x1, y1] in metres");
    if (!(v[2] > v[0] && v[3] > v[1])) r.fail(prefix + "rect", rect, "needs x1 > x0 and y1 > y0");
    return Polygon::rectangle(v[0], v[1], v[2], v[3]);
  }
  if (circ) {
    auto v = r.numbers(circ, prefix + "circle", 3, "[cx, cy, radius] in metres");
    if (!(v[2] > 0)) r.fail(prefix + "circle", circ, "needs radius > 0");
    is_circle = true;
    cx = v[0];
    cy = v[1];
    radius = v[2];
    return Polygon::circle(cx, cy, radius, 256);
  }
  auto a = poly->as_array();
  if (!a || a->size() < 3) r.fail(prefix + "polygon", poly, "expected an array of at least 3 points [[x, y], ...]");
  Polygon p;
  for (const auto& e : *a) {
    auto xy = r.numbers(&e, prefix + "polygon", 2, "points [x, y] in metres");
    p.v.push_back({xy[0], xy[1]});
  }
  if (std::abs(p.signed_area()) <= 0) r.fail(prefix + "polygon", poly, "has zero area");
  p.make_counter_clockwise();
  return p;
}

const toml::array* array_of_tables(Reader& r, const toml::table& root, const std::string& key) {
  const toml::node* n = r.find(root, "", key);
  if (!n) return nullptr;
  auto a = n->as_array();
  if (!a || !a->is_array_of_tables()) r.fail(key, n, fmt::format("expected [[{}]] tables", key));
  return a;
}

// A number key of a [[probe]] or [[boundary]] table: finite (`q = inf`, `wall_offset = nan`
// mean nothing) and in its declared range.
double typed_number(const Reader& r, const toml::node& node, const std::string& full, const KeyDecl& k) {
  double v = 0;
  if (auto f = node.as_floating_point()) v = f->get();
  else if (auto i = node.as_integer()) v = static_cast<double>(i->get());
  else r.fail(full, &node, fmt::format("found {}, expected a number ({})", show(node), k.unit));
  if (!std::isfinite(v) || v < k.lo || v > k.hi || (k.lo_open && v == k.lo)) {
    const std::string lo = k.lo == -kInf ? "(-inf" : fmt::format("{}{}", k.lo_open ? "(" : "[", k.lo);
    const std::string hi = k.hi == kInf ? "inf)" : fmt::format("{}]", k.hi);
    r.fail(full, &node, fmt::format("found {}, allowed a finite number in {}, {} ({})", v, lo, hi, k.unit));
  }
  return v;
}

// [[probe]] and [[boundary]]: tables typed by their `type`, whose keys the type declares
// (probes/probe_types.hpp, boundaries/open_boundary.hpp). `what` names the family in messages.
template <class Type>
void read_typed_tables(Reader& r, const toml::table& root, const std::string& table, const Registry<Type>& reg,
                       const char* what, std::vector<TypedTable>& out) {
  auto a = array_of_tables(r, root, table);
  if (!a) return;
  const std::string types = join_names(reg.names());
  int idx = 0;
  for (const auto& e : *a) {
    const auto& t = *e.as_table();
    const std::string prefix = fmt::format("{}[{}].", table, idx++);
    TypedTable spec;
    std::string type;
    const toml::node* tn = t.get("type");
    if (!tn || !tn->as_string()) r.fail(prefix + "type", tn ? tn : &e, fmt::format("required; one of: {}", types));
    type = tn->as_string()->get();
    const Type* pt = reg.find(type);
    if (!pt) r.fail(prefix + "type", tn, fmt::format("found \"{}\", allowed: {}", type, types));
    spec.type = type;
    spec.name = type;
    std::string allowed = "type, name";
    for (const auto& k : pt->keys) allowed += ", " + k.name;
    for (const auto& [k, node] : t) {
      const std::string key(k.str());
      if (key == "type") continue;
      if (key == "name") {
        if (!node.as_string()) r.fail(prefix + key, &node, "expected a string");
        spec.name = node.as_string()->get();
        continue;
      }
      const KeyDecl* pk = nullptr;
      for (const auto& cand : pt->keys)
        if (cand.name == key) pk = &cand;
      if (!pk) r.fail(prefix + key, &node, fmt::format("unknown key for a '{}' {}; allowed: {}", type, what, allowed));
      switch (pk->kind) {
        case ParamKind::number:
          spec.params[key] = typed_number(r, node, prefix + key, *pk);
          break;
        case ParamKind::vector:
          spec.params[key] = r.numbers(&node, prefix + key, 0, "an array of numbers");
          break;
        case ParamKind::string:
          if (!node.as_string()) r.fail(prefix + key, &node, "expected a string");
          spec.params[key] = node.as_string()->get();
          break;
        case ParamKind::boolean:
          if (!node.as_boolean()) r.fail(prefix + key, &node, "expected true or false");
          spec.params[key] = node.as_boolean()->get();
          break;
      }
    }
    for (const auto& k : pt->keys) {
      if (k.required && !spec.params.count(k.name))
        r.fail(prefix + k.name, &e, fmt::format("required for a '{}' {}: {} ({})", type, what, k.doc, k.unit));
      if (k.default_value) spec.defaults[k.name] = *k.default_value;
    }
    for (const auto& other : out)
      if (other.name == spec.name)
        r.fail(prefix + "name", &e,
               fmt::format("{} name \"{}\" is used twice; give each {} its own name", what, spec.name, what));
    out.push_back(std::move(spec));
  }
}

// [[boundary]] rects as [x0, y0, x1, y1] (the types' own checks: boundaries/open_boundary.cpp).
void read_boundaries(Reader& r, const toml::table& root, Case& c) {
  read_typed_tables(r, root, "boundary", boundary_types(), "boundary", c.boundaries);
  for (std::size_t k = 0; k < c.boundaries.size(); ++k)
    if (c.boundaries[k].get_vec("rect").size() != 4)
      r.fail(fmt::format("boundary[{}].rect", k), root["boundary"][k]["rect"].node(),
             "expected [x0, y0, x1, y1] in metres");
}

void read_checks(Reader& r, const toml::table& root, double file_dx, Case& c) {
  auto a = array_of_tables(r, root, "check");
  if (!a) return;
  int idx = 0;
  for (const auto& e : *a) {
    const auto& t = *e.as_table();
    const std::string prefix = fmt::format("check[{}].", idx++);
    CheckSpec ck;
    r.string(t, prefix, "metric", ck.metric, "the metric this check reads (a name in summary.json metrics)");
    if (ck.metric.empty()) r.fail(prefix + "metric", &e, "required: the name of a metric");
    r.string(t, prefix, "unit", ck.unit, "unit of the metric, for the report");
    r.string(t, prefix, "label", ck.label, "what the check asserts, in words");
    double v = 0;
    const auto take = [&](const char* key, double& out, bool& flag, const char* doc) {
      if (t.get(key)) {
        flag = true;
        r.number(t, prefix, key, v, "metric's unit", -kInf, kInf, false, doc);
        out = v;
      } else r.find(t, prefix, key);
    };
    bool dummy = false;
    take("min", ck.min, ck.has_min, "the metric must be >= min");
    take("max", ck.max, ck.has_max, "the metric must be <= max");
    if (ck.has_min && ck.has_max && ck.min > ck.max)
      r.fail(prefix + "min", t.get("min"),
             fmt::format("min = {} is above max = {}: the check could never pass", ck.min, ck.max));
    take("reference", ck.reference, ck.has_reference, "reference value");
    take("tolerance", ck.tolerance, dummy, "|metric - reference| <= tolerance");
    take("rel_tolerance", ck.rel_tolerance, dummy, "|metric/reference - 1| <= rel_tolerance");
    r.number(t, prefix, "max_dx", ck.max_dx, "m", 0, kInf, false,
             "the check applies only when dx <= max_dx (0: always)");
    r.number(t, prefix, "min_dx", ck.min_dx, "m", 0, kInf, false,
             "the check applies only when dx >= min_dx (0: always)");
    r.boolean(t, prefix, "gate", ck.gate,
              "false: a known miss, evaluated and reported (pass = false in summary.json) but not failing --strict");
    if (const toml::node* n = r.find(t, prefix, "only_wall")) {
      auto arr = n->as_array();
      if (!arr) r.fail(prefix + "only_wall", n, "expected an array of wall treatment names");
      for (const auto& w : *arr) {
        if (!w.as_string()) r.fail(prefix + "only_wall", &w, "expected wall treatment names");
        if (!wall_models().find(w.as_string()->get()))
          r.fail(prefix + "only_wall", &w,
                 fmt::format("found \"{}\", allowed: {}", w.as_string()->get(), join_names(wall_models().names())));
        ck.only_wall.push_back(w.as_string()->get());
      }
    }
    if (!ck.has_min && !ck.has_max && !ck.has_reference)
      r.fail(prefix + "metric", &e, "a check needs min, max, or reference with tolerance or rel_tolerance");
    if (ck.has_reference && ck.tolerance <= 0 && ck.rel_tolerance <= 0)
      r.fail(prefix + "reference", &e, "a reference needs tolerance > 0 or rel_tolerance > 0");
    r.choice(t, prefix, "profile", ck.profile, kCheckProfileNames,
             "required: target (the case's own dx; applies at that dx or finer), fast (the coarse run's loose "
             "bound; any dx), every (an invariant of every run)");
    r.reject_unknown(t, prefix, r.allowed_under(prefix));
    if (!r.find(t, prefix, "profile"))
      r.fail(prefix + "profile", &e,
             fmt::format("required: the check's profile, one of {}", join_names(kCheckProfileNames)));
    if (ck.profile == CheckProfile::target && ck.max_dx <= 0) ck.max_dx = file_dx;
    c.checks.push_back(std::move(ck));
  }
}

void apply_override(toml::table& root, const std::string& assignment, const std::string& file) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw CaseError(fmt::format("{}: --set '{}': expected key=value, e.g. --set scheme.wall=dummy", file, assignment));
  // Short names for the scheme's interchangeable pieces: --set wall=dummy is scheme.wall.
  static const std::map<std::string, std::string> kShort{{"wall", "scheme.wall"},
                                                         {"density", "scheme.density"},
                                                         {"integrator", "scheme.integrator"},
                                                         {"cfl", "scheme.cfl"},
                                                         {"kernel", "discretisation.kernel"}};
  std::string key = assignment.substr(0, eq);
  const std::string value = assignment.substr(eq + 1);
  // One value, not lines of TOML: a newline would let "--set cfl=1\nname='x'" set a second key.
  for (unsigned char ch : assignment)
    if (ch < 0x20 || ch == 0x7f)
      throw CaseError(
          fmt::format("{}: --set '{}': a control character (newline, tab, ...) in the assignment; give one "
                      "key=value per --set",
                      file, key));
  if (std::count(key.begin(), key.end(), '.') >= limits::kMaxTomlDepth)
    throw CaseError(fmt::format("{}: --set '{}': more than {} dotted parts in the key", file, key.substr(0, 64),
                                limits::kMaxTomlDepth));
  check_toml_depth(value, file + ": --set '" + key + "'");
  if (const auto it = kShort.find(key); it != kShort.end()) key = it->second;
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + value);
  } catch (const toml::parse_error&) {
    parsed = toml::table{{"v", value}};  // a bare word: take it as a string
  }
  toml::table* t = &root;
  std::size_t start = 0;
  for (std::size_t dot; (dot = key.find('.', start)) != std::string::npos; start = dot + 1) {
    const std::string part = key.substr(start, dot - start);
    toml::node* n = t->get(part);
    // `water[0].velocity`: the k-th table of an array of tables that the file has (stability maps).
    if (const auto br = part.find('['); br != std::string::npos && part.back() == ']') {
      toml::node* arr = t->get(part.substr(0, br));
      const long k = std::strtol(part.c_str() + br + 1, nullptr, 10);
      if (!arr || !arr->is_array_of_tables() || k < 0 || std::size_t(k) >= arr->as_array()->size())
        throw CaseError(fmt::format("{}: --set '{}': the file has no table {}", file, assignment, part));
      n = arr->as_array()->get(std::size_t(k));
    }
    if (!n) {
      t->insert(part, toml::table{});
      n = t->get(part);
    }
    if (!n->is_table())
      throw CaseError(
          fmt::format("{}: --set '{}': '{}' is not a table (arrays of tables cannot be set)", file, assignment, part));
    t = n->as_table();
  }
  t->insert_or_assign(key.substr(start), *parsed.get("v"));
}

// [[solid]], [[water]]
void read_regions(Reader& r, const toml::table& root, Case& c) {
  if (auto a = array_of_tables(r, root, "solid")) {
    int idx = 0;
    for (const auto& e : *a) {
      const auto& t = *e.as_table();
      const std::string prefix = fmt::format("solid[{}].", idx++);
      SolidRegion s;
      s.name = fmt::format("solid{}", idx - 1);
      r.string(t, prefix, "name", s.name, "label");
      bool circ;
      double cx, cy, rad;
      s.shape = read_shape(r, t, prefix, false, circ, cx, cy, rad);
      r.reject_unknown(t, prefix, "name, rect, polygon");
      c.solids.push_back(std::move(s));
    }
  }
  if (auto a = array_of_tables(r, root, "water")) {
    int idx = 0;
    for (const auto& e : *a) {
      const auto& t = *e.as_table();
      const std::string prefix = fmt::format("water[{}].", idx++);
      WaterRegion w;
      w.name = fmt::format("water{}", idx - 1);
      r.string(t, prefix, "name", w.name, "label");
      w.shape = read_shape(r, t, prefix, true, w.is_circle, w.cx, w.cy, w.radius);
      std::vector<double> vel{0, 0}, grad{0, 0, 0, 0};
      r.number_list(t, prefix, "velocity", vel, 2, "m/s", "[u, v]", "initial velocity");
      r.number_list(t, prefix, "velocity_gradient", grad, 4, "1/s", "[du/dx, du/dy, dv/dx, dv/dy]",
                    "initial velocity gradient about the origin");
      w.velocity = {vel[0], vel[1]};
      w.velocity_gradient = {grad[0], grad[1], grad[2], grad[3]};
      static constexpr std::string_view kPressures[] = {"hydrostatic", "zero", "strain_disc"};
      r.choice(t, prefix, "initial_pressure", w.initial_pressure, kPressures,
               "hydrostatic: rho0 g (eta - y); zero; strain_disc: Monaghan's exact p = rho0 A^2 (R^2 - r^2)/2 for a "
               "disc under pure strain u = -A x, v = A y");
      if (w.initial_pressure == InitialPressure::strain_disc && !w.is_circle)
        r.fail(prefix + "initial_pressure", t.get("initial_pressure"), "strain_disc needs a circle shape");
      r.reject_unknown(t, prefix, r.allowed_under(prefix));
      c.water.push_back(std::move(w));
    }
  }
}

// domain.periodic_x: the box's width is the period. It must hold a whole number of lattice
// spacings (the lattice tiles the strip) and at least three neighbour cells (support + skin: the
// 3x3 stencil of particles/neighbour_grid.hpp then sees each image once); open boundaries take
// particles out at an x the wrap would bring back.
void check_periodic_x(Reader& r, const toml::table& root, const Case& c) {
  if (!c.periodic_x) return;
  const toml::node* n = root["domain"]["periodic_x"].node();
  if (c.domain_auto) r.fail("domain.periodic_x", n, "needs domain.box: its x extent is the period");
  if (!c.boundaries.empty())
    r.fail("domain.periodic_x", n,
           fmt::format("cannot be combined with open boundaries ([[boundary]] '{}'): a periodic strip has no inflow "
                       "or outflow",
                       c.boundaries[0].name));
  const double width = c.domain[2] - c.domain[0], cells = width / c.dx;
  if (std::abs(cells - std::round(cells)) > 1e-6 * std::max(1.0, cells))
    r.fail("domain.periodic_x", n,
           fmt::format("the box is {} m wide, {:.6g} dx: a periodic width must be a whole number of dx = {} m", width,
                       cells, c.dx));
  const double cell = (kernel_support_factor(c.kernel) + c.neighbour_skin) * c.h();
  if (width < 3 * cell)
    r.fail("domain.periodic_x", n,
           fmt::format("the box is {} m wide: a periodic width must be at least three neighbour cells (3 x (support + "
                       "skin) = {:.4g} m)",
                       width, 3 * cell));
}

Case read(const toml::table& root, const std::string& file, std::vector<KeyDoc>* docs, double file_dx = 0) {
  Reader r(file, docs);
  Case c;
  c.source_path = file;
  read_scalar_tables(r, root, c);
  read_regions(r, root, c);
  read_typed_tables(r, root, "probe", probe_types(), "probe", c.probes);
  read_boundaries(r, root, c);
  read_steady(r, root, c);
  read_checks(r, root, file_dx > 0 ? file_dx : c.dx, c);
  r.reject_unknown(root, "",
                   "name, description, physics, discretisation, scheme, wall, time, domain, guard, "
                   "outcome, solid, water, probe, boundary, steady, check");
  if (!docs) {
    if (c.name.empty()) r.fail("name", nullptr, "required: a case name");
    if (c.water.empty()) r.fail("water", nullptr, "a case needs at least one [[water]] region");
    // c0 = 0 (still water without height under gravity) makes b0 = 0 and the EOS 0/0.
    const double c0 = c.effective_c0();
    if (!(std::isfinite(c0) && c0 > 0))
      r.fail("physics.c0", root["physics"]["c0"].node(),
             fmt::format("the sound speed resolves to {} m/s (c0_factor * u_max, with u_max from the water height "
                         "under gravity and the initial speed): set physics.c0 or physics.u_max",
                         c0));
    check_open_boundaries(c);
    check_periodic_x(r, root, c);
  }
  return c;
}

}  // namespace

Case parse_case_string(const std::string& text, const std::string& file, const std::vector<std::string>& overrides) {
  toml::table root;
  check_toml_depth(text, file);  // before the TOML library recurses into it
  try {
    root = toml::parse(text, file);
  } catch (const toml::parse_error& e) {
    throw CaseError(fmt::format("{}: syntax error at line {}, column {}: {}", file, e.source().begin.line,
                                e.source().begin.column, e.description()));
  }
  const double file_dx = root["discretisation"]["dx"].value_or(0.0);
  bool t_end_overridden = false;
  for (const auto& o : overrides) {
    apply_override(root, o, file);
    t_end_overridden |= o.rfind("time.t_end=", 0) == 0;
  }
  Case c = read(root, file, nullptr, file_dx);
  validate_case(c, file, t_end_overridden);  // input/case_validation: counts, name, polygons, solids
  return c;
}

Case load_case(const std::string& path, const std::vector<std::string>& overrides) {
  Case c = parse_case_string(read_input_file(path, "case file", limits::kMaxTextFileBytes), path, overrides);
  std::error_code ec;
  c.source_dir = std::filesystem::absolute(path, ec).parent_path().string();
  check_probes(c);  // after source_dir: a probe's reference data sits beside the case
  return c;
}

std::vector<KeyDoc> key_docs() {
  std::vector<KeyDoc> docs;
  toml::table empty;
  read(empty, "", &docs);
  static constexpr const char* kKinds[] = {"number", "array", "string", "bool"};
  const auto typed = [&](const char* table, const auto& reg) {  // [[probe]], [[boundary]] keys, by type
    for (const auto* t : reg.all()) {
      docs.push_back({fmt::format("{}.type = {}", table, t->name), "choice", "-", "", "", t->doc});
      for (const KeyDecl& k : t->keys)
        docs.push_back({fmt::format("{}({}).{}", table, t->name, k.name), kKinds[int(k.kind)], k.unit, default_text(k),
                        "", k.doc});
    }
  };
  typed("probe", probe_types());
  typed("boundary", boundary_types());
  return docs;
}

}  // namespace nappe
