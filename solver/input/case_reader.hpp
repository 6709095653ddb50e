#pragma once
// The case reader's TOML table reader (input/case_file.cpp): every read checks type and range,
// remembers the key (so that the rest can be reported as unknown), documents it (KeyDoc) and,
// when asked, writes the value it leaves in the Case back out as TOML, so that the same code
// reads a case, writes `nappe keys` and writes the resolved case.toml (input/resolved_toml.cpp).
#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <span>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <toml++/toml.h>

#include "input/case_file.hpp"
#include "registry.hpp"

namespace nappe::case_reader {

constexpr double kInf = std::numeric_limits<double>::infinity();

inline std::string where(const toml::node* n) {
  if (!n) return "";
  const auto& s = n->source();
  return s.begin.line ? fmt::format(" (line {})", s.begin.line) : "";
}

inline std::string join_names(std::span<const std::string_view> names) {
  std::string s;
  for (auto n : names) s += (s.empty() ? "" : ", ") + std::string(n);
  return s;
}

inline std::string show(const toml::node& n) {
  if (n.is_table()) return "a table";
  if (n.is_array()) return "an array";
  if (auto s = n.as_string()) return fmt::format("\"{}\"", s->get());
  if (auto i = n.as_integer()) return fmt::format("{}", i->get());
  if (auto f = n.as_floating_point()) return fmt::format("{}", f->get());
  if (auto b = n.as_boolean()) return b->get() ? "true" : "false";
  return "a date or time";
}

// Reads one table, remembering which keys were used so that the rest can be reported as
// unknown. Every read also records a KeyDoc, so that the same code documents the keys, and
// with a `resolved` table every read writes the value it leaves (the given one, else the Case's
// own) to it, under the key's full name ("physics.rho0": table physics, key rho0).
class Reader {
 public:
  Reader(std::string file, std::vector<KeyDoc>* docs, toml::table* resolved = nullptr)
      : file_(std::move(file)), docs_(docs), resolved_(resolved) {}

  [[noreturn]] void fail(const std::string& key, const toml::node* n, const std::string& what) const {
    throw CaseError(fmt::format("{}: key '{}'{}: {}", file_, key, where(n), what));
  }

  const toml::node* find(const toml::table& t, const std::string& prefix, const std::string& key) {
    used_.insert(prefix + key);
    return t.get(key);
  }

  void number(const toml::table& t, const std::string& prefix, const std::string& key, double& out, const char* unit,
              double lo, double hi, bool lo_open, const std::string& doc) {
    const std::string full = prefix + key;
    record(full, "number", unit, fmt::format("{}", out), range_text(lo, hi, lo_open), doc);
    const toml::node* n = find(t, prefix, key);
    if (n) out = read_number(*n, full, unit, lo, hi, lo_open);
    emit(full, out);
  }

  // A name out of `names`; returns its index (the current one when the key is absent).
  template <class Names>
  std::size_t choice(const toml::table& t, const std::string& prefix, const std::string& key, std::size_t current,
                     const Names& names, const std::string& doc) {
    const std::string full = prefix + key;
    std::vector<std::string_view> list(std::begin(names), std::end(names));
    const std::string allowed = join_names(list);
    record(full, "string", "-", std::string(list[current]), allowed, doc);
    const toml::node* n = find(t, prefix, key);
    const std::size_t chosen = n ? read_choice(*n, full, list, allowed) : current;
    emit(full, std::string(list[chosen]));
    return chosen;
  }
  template <class E, class Names>
  void choice(const toml::table& t, const std::string& prefix, const std::string& key, E& out, const Names& names,
              const std::string& doc) {
    out = static_cast<E>(choice(t, prefix, key, static_cast<std::size_t>(out), names, doc));
  }
  // A member of a registry (registry.hpp), by name; each member is documented on a line of its own.
  template <class Entry>
  void member(const toml::table& t, const std::string& prefix, const std::string& key, const Entry*& out,
              const Registry<Entry>& reg, const std::string& doc) {
    const auto& all = reg.all();
    const std::size_t current = std::find(all.begin(), all.end(), out) - all.begin();
    out = all[choice(t, prefix, key, current, reg.names(), doc)];
    for (const Entry* e : all) record(fmt::format("{}{} = {}", prefix, key, e->name), "choice", "-", "", "", e->doc);
  }

  void boolean(const toml::table& t, const std::string& prefix, const std::string& key, bool& out, const char* doc) {
    const std::string full = prefix + key;
    record(full, "bool", "-", out ? "true" : "false", "true, false", doc);
    if (const toml::node* n = find(t, prefix, key)) {
      auto b = n->as_boolean();
      if (!b) fail(full, n, fmt::format("found {}, expected true or false", show(*n)));
      out = b->get();
    }
    emit(full, out);
  }

  void string(const toml::table& t, const std::string& prefix, const std::string& key, std::string& out,
              const char* doc) {
    const std::string full = prefix + key;
    record(full, "string", "-", out.empty() ? "\"\"" : out, "any text", doc);
    if (const toml::node* n = find(t, prefix, key)) {
      auto s = n->as_string();
      if (!s) fail(full, n, fmt::format("found {}, expected a string", show(*n)));
      out = s->get();
    }
    emit(full, out);
  }

  std::vector<double> numbers(const toml::node* n, const std::string& full, std::size_t want, const char* what) {
    auto a = n ? n->as_array() : nullptr;
    if (!a) fail(full, n, fmt::format("found {}, expected {}", n ? show(*n) : "nothing", what));
    std::vector<double> v;
    for (const auto& e : *a) {
      if (auto f = e.as_floating_point()) v.push_back(f->get());
      else if (auto i = e.as_integer()) v.push_back(static_cast<double>(i->get()));
      else fail(full, &e, fmt::format("found {} in the array, expected {}", show(e), what));
      if (!std::isfinite(v.back())) fail(full, &e, "found a non-finite number");
    }
    if (want && v.size() != want) fail(full, n, fmt::format("found {} numbers, expected {}", v.size(), what));
    return v;
  }

  void number_list(const toml::table& t, const std::string& prefix, const std::string& key, std::vector<double>& out,
                   std::size_t want, const char* unit, const char* what, const char* doc) {
    const std::string full = prefix + key;
    record(full, "array", unit, fmt::format("[{}]", fmt::join(out, ", ")), what, doc);
    const toml::node* n = find(t, prefix, key);
    if (n) out = numbers(n, full, want, what);
    if (resolved_ && !(want > 0 && out.empty())) {  // a fixed-size list left empty was not given (domain.box)
      toml::array a;
      for (double x : out) a.push_back(x);
      emit(full, std::move(a));
    }
  }

  // Keys present in t (under prefix) but never read.
  void reject_unknown(const toml::table& t, const std::string& prefix, const std::string& allowed_hint) const {
    for (const auto& [k, node] : t) {
      const std::string full = prefix + std::string(k.str());
      if (!used_.count(full)) fail(full, &node, fmt::format("unknown key; allowed here: {}", allowed_hint));
    }
  }

  std::string allowed_under(const std::string& prefix) const {
    std::string s;
    for (const auto& u : used_)
      if (u.rfind(prefix, 0) == 0 && u.find('.', prefix.size()) == std::string::npos)
        s += (s.empty() ? "" : ", ") + u.substr(prefix.size());
    return s;
  }

  const std::string& file() const { return file_; }
  // A key read by hand (e.g. an array of strings), documented like the keys read above.
  void document(const std::string& key, const char* type, const char* unit, std::string dflt, std::string allowed,
                const std::string& doc) {
    record(key, type, unit, std::move(dflt), std::move(allowed), doc);
  }
  // A line of `nappe keys` for one member of a family (a value a key may take).
  void record_member(const std::string& what, std::string_view doc) {
    record(what, "choice", "-", "", "", std::string(doc));
  }

 private:
  double read_number(const toml::node& node, const std::string& full, const char* unit, double lo, double hi,
                     bool lo_open) const {
    double v;
    if (auto f = node.as_floating_point()) v = f->get();
    else if (auto i = node.as_integer()) v = static_cast<double>(i->get());
    else
      fail(full, &node,
           fmt::format("found {}, expected a number in {} ({})", show(node), range_text(lo, hi, lo_open), unit));
    if (!std::isfinite(v) || v < lo || v > hi || (lo_open && v == lo))
      fail(full, &node, fmt::format("found {}, allowed {} ({})", v, range_text(lo, hi, lo_open), unit));
    return v;
  }
  std::size_t read_choice(const toml::node& node, const std::string& full, const std::vector<std::string_view>& list,
                          const std::string& allowed) const {
    auto s = node.as_string();
    if (!s) fail(full, &node, fmt::format("found {}, expected one of: {}", show(node), allowed));
    for (std::size_t i = 0; i < list.size(); ++i)
      if (list[i] == s->get()) return i;
    fail(full, &node, fmt::format("found \"{}\", allowed: {}", s->get(), allowed));
  }
  static std::string range_text(double lo, double hi, bool lo_open) {
    const std::string l = lo == -kInf ? "(-inf" : fmt::format("{}{}", lo_open ? "(" : "[", lo);
    const std::string h = hi == kInf ? "inf)" : fmt::format("{}]", hi);
    return l + ", " + h;
  }
  void record(const std::string& key, const char* type, const char* unit, std::string dflt, std::string allowed,
              const std::string& doc) {
    if (docs_) docs_->push_back({key, type, unit, std::move(dflt), std::move(allowed), doc});
  }

  // The value a read leaves, written to the resolved table under its full key (tables made as needed).
  template <class V> void emit(const std::string& full, V&& value) {
    if (!resolved_) return;
    toml::table* t = resolved_;
    std::size_t start = 0;
    for (std::size_t dot; (dot = full.find('.', start)) != std::string::npos; start = dot + 1) {
      const std::string part = full.substr(start, dot - start);
      if (!t->get(part)) t->insert(part, toml::table{});
      t = t->get(part)->as_table();
    }
    t->insert_or_assign(full.substr(start), std::forward<V>(value));
  }

  std::string file_;
  std::vector<KeyDoc>* docs_;
  toml::table* resolved_;
  std::set<std::string> used_;
};

}  // namespace nappe::case_reader
