// Study files (see study_spec.hpp for the format): read, checked, expanded into variants.
#include "harness/study_spec.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
#include <regex>
#include <set>

#include <sstream>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "input/case_file.hpp"
#include "io/input_file.hpp"
#include "io/limits.hpp"

namespace nappe::harness {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const std::string& file, const std::string& key, const std::string& what) {
  throw StudyError(fmt::format("{}: key '{}': {}", file, key, what));
}

// toml++ breaks a long array over lines; a --set takes one line (case_file refuses control
// characters). A raw newline is never inside a TOML string (toml++ writes the escape \n), so each one
// and the indentation after it become one space.
std::string one_line(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '\n') {
      out += s[i];
      continue;
    }
    while (i + 1 < s.size() && (s[i + 1] == ' ' || s[i + 1] == '\t')) ++i;
    out += ' ';
  }
  return out;
}

// A TOML value as a --set literal (strings quoted, so that "true" stays a string) and for display.
void literal(const toml::node& n, const std::string& file, const std::string& key, std::string& lit, std::string& shown,
             double& number) {
  number = std::numeric_limits<double>::quiet_NaN();
  if (auto s = n.as_string()) {
    shown = s->get();
    lit = "\"" + shown + "\"";
  } else if (auto i = n.as_integer()) {
    number = double(i->get());
    lit = shown = fmt::format("{}", i->get());
  } else if (auto f = n.as_floating_point()) {
    number = f->get();
    lit = fmt::format("{:.17g}", number);
    if (lit.find_first_of(".en") == std::string::npos) lit += ".0";  // stay a float in TOML
    shown = fmt::format("{:g}", number);
  } else if (auto b = n.as_boolean()) {
    lit = shown = b->get() ? "true" : "false";
  } else if (auto a = n.as_array(); a && !a->empty()) {  // a velocity [u, v], a polygon [[x, y], ...]
    std::ostringstream os;
    os << *a;  // TOML syntax; floats stay floats
    lit = shown = one_line(os.str());
    const toml::node* first = a->get(0);
    while (first->is_array() && !first->as_array()->empty()) first = first->as_array()->get(0);
    if (auto f0 = first->as_floating_point()) number = f0->get();
  } else {
    fail(file, key, "expected a number, a string, a boolean or an array");
  }
}

std::vector<std::string> string_list(const toml::table& t, const std::string& key, const std::string& file,
                                     const std::string& where) {
  std::vector<std::string> out;
  const toml::node* n = t.get(key);
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a) fail(file, where + key, "expected an array of strings");
  for (const auto& e : *a) {
    if (!e.is_string()) fail(file, where + key, "expected an array of strings");
    out.push_back(e.as_string()->get());
  }
  return out;
}

double number(const toml::table& t, const std::string& key, double dflt, const std::string& file,
              const std::string& where) {
  const toml::node* n = t.get(key);
  if (!n) return dflt;
  if (auto f = n->as_floating_point()) return f->get();
  if (auto i = n->as_integer()) return double(i->get());
  fail(file, where + key, "expected a number");
}

void reject_unknown(const toml::table& t, const std::set<std::string>& allowed, const std::string& file,
                    const std::string& where) {
  for (const auto& [k, v] : t)
    if (!allowed.count(std::string(k.str()))) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      fail(file, where + std::string(k.str()), "unknown key (allowed: " + list + ")");
    }
}

// [fixed] may use dotted keys (time.t_end = 2) or quoted ones ("time.t_end" = 2): flatten both.
void flatten(const toml::table& t, const std::string& prefix, const std::string& file,
             std::vector<std::pair<std::string, std::string>>& out) {
  for (const auto& [k, v] : t) {
    const std::string key = prefix + std::string(k.str());
    if (auto sub = v.as_table()) {
      flatten(*sub, key + ".", file, out);
      continue;
    }
    std::string lit, shown;
    double num;
    literal(v, file, "fixed." + key, lit, shown, num);
    out.emplace_back(parameter_key(key), lit);
  }
}

// [axis.with]: "key" = [one value per value of the axis] (keys quoted or dotted).
void read_with(const toml::node* n, std::size_t count, const std::string& file, const std::string& where,
               std::vector<std::pair<std::string, std::vector<std::string>>>& out, const std::string& prefix = "") {
  const toml::table* t = n->as_table();
  if (!t) fail(file, where, "expected a table of keys, each an array with one value per value of the axis");
  for (const auto& [k, v] : *t) {
    const std::string key = prefix + std::string(k.str());
    if (v.is_table()) {
      read_with(&v, count, file, where, out, key + ".");
      continue;
    }
    const toml::array* a = v.as_array();
    if (!a || a->size() != count)
      fail(file, where + key, fmt::format("expected an array of {} values, one per value of the axis", count));
    std::vector<std::string> lits;
    for (const auto& e : *a) {
      std::string lit, shown;
      double num;
      literal(e, file, where + key, lit, shown, num);
      lits.push_back(lit);
    }
    out.emplace_back(parameter_key(key), std::move(lits));
  }
}

// Axes given as `scale`: values = factor * the case's resolved value of the key (with the fixed
// overrides applied), e.g. dx = 4, 2, 1 times the case's own spacing.
void resolve_scales(StudySpec& s) {
  std::vector<std::string> fixed;
  for (const auto& [k, v] : s.fixed) fixed.push_back(k + "=" + v);
  std::optional<toml::table> resolved;
  for (auto& a : s.axes) {
    if (a.scale.empty()) continue;
    if (!resolved) resolved = toml::parse(resolved_toml(load_case(s.case_path, fixed)));
    const std::optional<double> base = resolved->at_path(a.key).value<double>();
    if (!base) fail(s.file, a.parameter, fmt::format("scale needs a numeric case value of '{}'", a.key));
    for (double f : a.scale) {
      const double v = f * *base;
      a.numbers.push_back(v);
      a.values.push_back(fmt::format("{:.17g}", v));
      a.shown.push_back(fmt::format("{:.4g}", v));
    }
  }
}

// A study's name names its folder runs/studies/<name>, its Slurm jobs and its tables: the case
// name's rule (input/case_validation.cpp), so that nothing lands outside runs/studies.
void check_study_name(const std::string& name, const std::string& file) {
  bool plain = !name.empty() && name != "." && name != ".." && name.size() <= 100;
  for (unsigned char ch : name) plain = plain && ch >= 0x20 && ch != 0x7f && ch != '/' && ch != '\\';
  if (!plain)
    fail(file, "name",
         "must be a plain name (1-100 characters, no '/', '\\', control characters, not \".\" or \"..\"): it "
         "names the study folder runs/studies/<name>");
}

// A label is one line of text (it reaches the progress lines, study.csv and the Slurm job
// scripts' comments): no control characters (a newline would start a line of the script).
void check_label(const std::string& label, const std::string& file, const std::string& key) {
  for (unsigned char ch : label)
    if (ch < 0x20 || ch == 0x7f)
      fail(file, key,
           fmt::format("the label '{}' holds a control character (a newline, a tab ...); allowed: one line of text",
                       one_line(label)));
}

// Every key is set once: by one axis, one axis's [axis.with] or [fixed]; a key set twice would
// label rows with values that never ran (the last --set wins).
void check_keys_set_once(const StudySpec& s) {
  std::map<std::string, std::string> by;  // key -> where it is set
  const auto claim = [&](const std::string& key, const std::string& where) {
    const auto [at, fresh] = by.emplace(key, where);
    if (!fresh)
      fail(s.file, where, fmt::format("sets '{}', which {} sets already: a key is set once", key, at->second));
  };
  for (std::size_t i = 0; i < s.axes.size(); ++i) {
    const std::string where = fmt::format("axis[{}].", i);
    claim(s.axes[i].key, where + "parameter");
    for (const auto& w : s.axes[i].with) claim(w.first, where + "with." + w.first);
  }
  for (const auto& f : s.fixed) claim(f.first, "fixed." + f.first);
}

void read_slurm(const toml::table& t, const std::string& file, SlurmSpec& out) {
  reject_unknown(t, {"partition", "time", "mem", "cpus_per_task"}, file, "slurm.");
  for (auto [key, field] : {std::pair{"partition", &out.partition}, {"time", &out.time}, {"mem", &out.mem}}) {
    const toml::node* n = t.get(key);
    if (!n) continue;
    if (!n->is_string()) fail(file, std::string("slurm.") + key, "expected a string");
    *field = n->as_string()->get();
    if (const std::string e = slurm_value_error(key, *field); !e.empty()) fail(file, std::string("slurm.") + key, e);
  }
  if (const toml::node* n = t.get("cpus_per_task")) {
    const std::optional<std::int64_t> c = n->value_exact<std::int64_t>();
    if (!c || *c < 1 || *c > 1024) fail(file, "slurm.cpus_per_task", "expected an integer from 1 to 1024");
    out.cpus_per_task = int(*c);
  }
}

}  // namespace

std::string slurm_value_error(const std::string& key, const std::string& v) {
  // The values go into #SBATCH lines: only Slurm's own formats, never a space or a newline.
  static const std::map<std::string, std::pair<std::regex, std::string>> format = {
      {"partition", {std::regex("[A-Za-z0-9_.,-]+"), "a partition name (letters, digits, _ . , -)"}},
      {"time",
       {std::regex("([0-9]+-)?[0-9]+(:[0-9]+){0,2}"),
        "Slurm's time format: minutes, MM:SS, HH:MM:SS, D-HH, D-HH:MM or D-HH:MM:SS"}},
      {"mem", {std::regex("[0-9]+[KMGT]?"), "a size in megabytes or with a unit K, M, G, T (e.g. 4G)"}}};
  const auto& [re, allowed] = format.at(key);
  return std::regex_match(v, re) ? "" : "found '" + v + "', allowed: " + allowed;
}

std::string parameter_key(const std::string& p) {
  static const std::map<std::string, std::string> alias = {{"dx", "discretisation.dx"},
                                                           {"h_over_dx", "discretisation.h_over_dx"},
                                                           {"kernel", "discretisation.kernel"},
                                                           {"cfl", "scheme.cfl"},
                                                           {"wall", "scheme.wall"},
                                                           {"density", "scheme.density"},
                                                           {"integrator", "scheme.integrator"},
                                                           {"t_end", "time.t_end"}};
  auto it = alias.find(p);
  return it == alias.end() ? p : it->second;
}

int StudySpec::dx_axis() const {
  for (std::size_t i = 0; i < axes.size(); ++i)
    if (axes[i].is_dx()) return int(i);
  return -1;
}

namespace {

// The study file read (a regular file, bounded in size and depth) and parsed.
toml::table parse_study_file(const std::string& path) {
  try {
    const std::string text = read_input_file(path, "study file", limits::kMaxTextFileBytes);  // a regular file
    check_toml_depth(text, path);
    return toml::parse(text, path);
  } catch (const CaseError& e) { throw StudyError(e.what()); } catch (const toml::parse_error& e) {
    throw StudyError(fmt::format("{}: line {}: {}", path, e.source().begin.line, e.description()));
  }
}

// One [[axis]] table (where: "axis[i].").
Axis read_axis(const toml::node& node, const std::string& path, const std::string& where) {
  const toml::table* t = node.as_table();
  if (!t) fail(path, "axis", "expected [[axis]] tables");
  reject_unknown(*t, {"parameter", "values", "scale", "labels", "with"}, path, where);
  Axis a;
  a.parameter = (*t)["parameter"].value_or(std::string());
  if (!std::regex_match(a.parameter, std::regex("[A-Za-z_][A-Za-z0-9_.\\[\\]]{0,99}")))
    fail(path, where + "parameter",
         a.parameter.empty()
             ? "missing"
             : "expected a case-file key (letters, digits, _ . [ ]), found '" + one_line(a.parameter) + "'");
  a.key = parameter_key(a.parameter);
  const toml::array* vals = (*t)["values"].as_array();
  const toml::array* scale = (*t)["scale"].as_array();
  if ((vals != nullptr) == (scale != nullptr)) fail(path, where + "values", "give either values or scale");
  if (scale) {  // factors on the case's own value of the key: resolved below, once the case is known
    if (scale->empty()) fail(path, where + "scale", "expected a non-empty array of numbers");
    for (const auto& v : *scale) {
      if (!v.is_number()) fail(path, where + "scale", "expected numbers");
      a.scale.push_back(v.value<double>().value());
      if (!(a.scale.back() > 0)) fail(path, where + "scale", "factors must be positive");
    }
  }
  if (vals && vals->empty()) fail(path, where + "values", "expected a non-empty array: an empty axis gives no runs");
  for (const auto& v : vals ? *vals : toml::array{}) {
    std::string lit, shown;
    double num;
    literal(v, path, where + "values", lit, shown, num);
    a.values.push_back(lit);
    a.shown.push_back(shown);
    a.numbers.push_back(num);
  }
  a.labels = string_list(*t, "labels", path, where);
  const std::size_t n = scale ? a.scale.size() : a.values.size();
  if (const toml::node* w = t->get("with")) read_with(w, n, path, where + "with.", a.with);
  if (!a.labels.empty() && a.labels.size() != n)
    fail(path, where + "labels", fmt::format("{} labels for {} values", a.labels.size(), n));
  if (a.is_dx())
    for (double d : a.numbers)
      if (!(d > 0)) fail(path, where + "values", "dx values must be positive numbers");
  return a;
}

// [error] (the metric a convergence study fits, and its reference) and [convergence].
void read_error_and_convergence(const toml::table& root, const std::string& path, StudySpec& s) {
  if (const toml::table* e = root["error"].as_table()) {
    reject_unknown(*e, {"metric", "reference", "label", "target"}, path, "error.");
    s.error_target = number(*e, "target", s.error_target, path, "error.");
    if (e->get("target") && !(std::isfinite(s.error_target) && s.error_target != 0))
      fail(path, "error.target", "must be a non-zero number");
    s.error_metric = (*e)["metric"].value_or(std::string());
    s.error_reference = (*e)["reference"].value_or(std::string("exact"));
    s.error_label = (*e)["label"].value_or(s.error_metric);
    if (s.error_metric.empty()) fail(path, "error.metric", "missing");
  }
  if (!s.error_metric.empty() && std::find(s.metrics.begin(), s.metrics.end(), s.error_metric) == s.metrics.end())
    s.metrics.push_back(s.error_metric);
  if (const toml::table* c = root["convergence"].as_table()) {
    reject_unknown(*c, {"metrics"}, path, "convergence.");
    s.convergence_metrics = string_list(*c, "metrics", path, "convergence.");
    for (const auto& m : s.convergence_metrics)
      if (std::find(s.metrics.begin(), s.metrics.end(), m) == s.metrics.end()) s.metrics.push_back(m);
  }
}

// [critical_cfl]: the bisection's bracket, tolerance, budget and failure criteria.
void read_critical_cfl(const toml::table* c, const std::string& path, CriticalCflSpec& cc) {
  const std::string w = "critical_cfl.";
  reject_unknown(
      *c, {"low", "high", "tolerance", "max_runs", "max_density_deviation", "energy_growth", "max_seconds", "criteria"},
      path, w);
  cc.low = number(*c, "low", cc.low, path, w);
  cc.high = number(*c, "high", cc.high, path, w);
  cc.tolerance = number(*c, "tolerance", cc.tolerance, path, w);
  const double max_runs = number(*c, "max_runs", cc.max_runs, path, w);  // range-checked before the cast
  cc.max_runs = max_runs >= 2 && max_runs <= limits::kMaxBisectionRuns ? int(max_runs) : 0;
  cc.max_density_deviation = number(*c, "max_density_deviation", cc.max_density_deviation, path, w);
  cc.energy_growth = number(*c, "energy_growth", cc.energy_growth, path, w);
  cc.max_seconds = number(*c, "max_seconds", cc.max_seconds, path, w);
  if (!(cc.max_seconds > 0)) fail(path, w + "max_seconds", "must be positive");
  if (const auto* cr = c->get("criteria")) {
    if (!cr->as_string() || (cr->as_string()->get() != "run" && cr->as_string()->get() != "outcome"))
      fail(path, w + "criteria", "expected \"run\" or \"outcome\"");
    cc.criteria = cr->as_string()->get();
  }
  if (!(cc.low > 0 && cc.high > cc.low)) fail(path, w + "low", "need 0 < low < high");
  if (!(cc.tolerance > 0)) fail(path, w + "tolerance", "must be positive");
  if (cc.max_runs < 2 || cc.max_runs > limits::kMaxBisectionRuns)
    fail(path, w + "max_runs", fmt::format("must be in [2, {}] (2: the bracket)", limits::kMaxBisectionRuns));
  if (!(cc.max_density_deviation > 0 && std::isfinite(cc.max_density_deviation)))
    fail(path, w + "max_density_deviation", "must be a finite number > 0");
  if (!(cc.energy_growth > 0 && std::isfinite(cc.energy_growth)))
    fail(path, w + "energy_growth", "must be a finite number > 0");
  if (!std::isfinite(cc.high) || !std::isfinite(cc.max_seconds)) fail(path, w + "high", "must be finite");
}

}  // namespace

StudySpec load_study(const std::string& path, std::string (*resolve_case)(const std::string&)) {
  StudySpec s;
  s.file = path;
  s.dir = fs::absolute(fs::path(path)).parent_path().string();
  const toml::table root = parse_study_file(path);
  reject_unknown(root,
                 {"name", "description", "case", "mode", "metrics", "axis", "fixed", "error", "convergence",
                  "critical_cfl", "slurm"},
                 path, "");
  s.name = root["name"].value_or(fs::path(path).stem().string());
  s.description = root["description"].value_or(std::string());
  s.mode = root["mode"].value_or(std::string("sweep"));
  if (s.mode != "sweep" && s.mode != "critical_cfl") fail(path, "mode", "expected \"sweep\" or \"critical_cfl\"");
  s.case_arg = root["case"].value_or(std::string());
  if (s.case_arg.empty()) fail(path, "case", "missing: the case file (relative to the study) or a bundled case name");
  const fs::path beside = fs::path(s.dir) / s.case_arg;
  std::error_code ec;  // a symlink loop or a name too long is "not there", not an exception
  s.case_path = fs::exists(beside, ec)
                    ? (fs::is_directory(beside, ec) ? (beside / "case.toml").string() : beside.string())
                    : resolve_case(s.case_arg);
  s.case_exists = fs::is_regular_file(s.case_path, ec);

  s.metrics = string_list(root, "metrics", path, "");
  if (const toml::array* axes = root["axis"].as_array()) {
    for (std::size_t i = 0; i < axes->size(); ++i)
      s.axes.push_back(read_axis((*axes)[i], path, fmt::format("axis[{}].", i)));
  } else if (root.get("axis")) {
    fail(path, "axis", "expected [[axis]] tables");
  }
  if (s.axes.empty() && s.mode == "sweep") fail(path, "axis", "a sweep needs at least one [[axis]]");
  double runs = 1;
  for (const auto& a : s.axes) runs *= double(a.scale.empty() ? a.values.size() : a.scale.size());
  if (runs > limits::kMaxStudyRuns)
    fail(path, "axis",
         fmt::format("the axes give {:g} runs; at most {:g} are allowed in one study", runs, limits::kMaxStudyRuns));
  if (const toml::table* f = root["fixed"].as_table()) flatten(*f, "", path, s.fixed);
  if (s.case_exists) resolve_scales(s);
  check_study_name(s.name, path);
  for (std::size_t i = 0; i < s.axes.size(); ++i) {
    Axis& a = s.axes[i];
    const std::string key = fmt::format("axis[{}].{}", i, a.labels.empty() ? "values" : "labels");
    if (a.labels.empty()) a.labels = a.shown;
    for (const auto& l : a.labels) check_label(l, path, key);
  }
  check_keys_set_once(s);

  read_error_and_convergence(root, path, s);
  if (const toml::table* c = root["critical_cfl"].as_table()) read_critical_cfl(c, path, s.critical);  // else defaults
  if (const toml::node* n = root.get("slurm")) {
    if (!n->is_table()) fail(path, "slurm", "expected a [slurm] table");
    read_slurm(*n->as_table(), path, s.slurm);
  }
  if (s.mode == "critical_cfl")
    for (const auto& a : s.axes)
      if (a.key == "scheme.cfl")
        fail(path, "axis", "mode = \"critical_cfl\" bisects scheme.cfl itself: do not sweep it");
  return s;
}

std::vector<Variant> expand(const StudySpec& s, int skip_axis) {
  std::vector<std::size_t> axes;
  for (std::size_t i = 0; i < s.axes.size(); ++i)
    if (int(i) != skip_axis) axes.push_back(i);
  std::vector<Variant> out;
  for (const auto& a : s.axes)
    if (a.values.empty()) return out;  // a `scale` axis of a case that does not exist
  std::vector<std::size_t> at(s.axes.size(), 0);
  while (true) {
    Variant v;
    v.at = at;
    for (const auto& [k, lit] : s.fixed) v.overrides.push_back(k + "=" + lit);
    for (std::size_t i : axes) {
      const Axis& a = s.axes[i];
      v.overrides.push_back(a.key + "=" + a.values[at[i]]);
      for (const auto& [key, lits] : a.with) v.overrides.push_back(key + "=" + lits[at[i]]);
      const std::string part = a.parameter + "=" + a.labels[at[i]];
      v.label += (v.label.empty() ? "" : ", ") + part;
      if (!a.is_dx()) v.group += (v.group.empty() ? "" : ", ") + part;
    }
    out.push_back(std::move(v));
    // odometer over the axes, the last fastest
    std::size_t k = axes.size();
    while (k > 0) {
      const std::size_t i = axes[k - 1];
      if (++at[i] < s.axes[i].values.size()) break;
      at[i] = 0;
      --k;
    }
    if (k == 0) break;
  }
  return out;
}

}  // namespace nappe::harness
