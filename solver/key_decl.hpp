#pragma once
// One declaration type for every key a family member reads from the case file: a wall's
// [wall] keys (walls/wall_model.hpp), a probe's or an open boundary's table keys
// (probes/probe_types.hpp, boundaries/open_boundary.hpp). The case reader validates a table
// against its member's KeyDecls, fills the declared defaults in, writes them back to the
// resolved case.toml, and `nappe keys` lists them (input/case_file.cpp).
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace nappe {

using ParamValue = std::variant<double, std::string, std::vector<double>, bool>;
using ParamMap = std::map<std::string, ParamValue>;

enum class ParamKind { number, vector, string, boolean };

struct KeyDecl {
  std::string name{};  // the key inside its table, e.g. "repulsion_range" in [wall]
  ParamKind kind = ParamKind::number;
  std::string unit = "-";  // "-" when dimensionless
  std::string doc{};
  bool required = false;
  std::optional<ParamValue> default_value{};  // none: required, or a default that depends on the case (doc says)
  // A number's allowed range [lo, hi] ((lo, hi] when lo_open).
  double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;

  double default_number() const { return std::get<double>(*default_value); }
};

// A number key with a default and a range (the walls' keys).
inline KeyDecl number_key(std::string name, std::string unit, double dflt, double lo, double hi, bool lo_open,
                          std::string doc) {
  return {.name = std::move(name),
          .unit = std::move(unit),
          .doc = std::move(doc),
          .default_value = dflt,
          .lo = lo,
          .hi = hi,
          .lo_open = lo_open};
}
// A key that must be given (the probes' and boundaries' keys).
inline KeyDecl required(std::string name, ParamKind kind, std::string unit, std::string doc) {
  return {.name = std::move(name), .kind = kind, .unit = std::move(unit), .doc = std::move(doc), .required = true};
}
// A key that may be left out, with its default (none: one that the doc describes).
inline KeyDecl optional_key(std::string name, ParamKind kind, std::string unit, std::string doc,
                            std::optional<ParamValue> dflt = std::nullopt) {
  return {.name = std::move(name),
          .kind = kind,
          .unit = std::move(unit),
          .doc = std::move(doc),
          .default_value = std::move(dflt)};
}

// A key's default for `nappe keys`: its value, "required", or "-" (none, or one the doc describes).
std::string default_text(const KeyDecl& k);

}  // namespace nappe
