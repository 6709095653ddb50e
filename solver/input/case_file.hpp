#pragma once
// Reads a case file (TOML) into a Case. Every key has a type, a unit, a default and a
// meaning (see key_docs()); a case states only what differs. Unknown keys, wrong types and
// out-of-range values throw CaseError naming the file, the key (and line) and what is allowed.
#include <string>
#include <vector>

#include "model/case.hpp"
#include "model/case_error.hpp"

namespace nappe {

struct KeyDoc {
  std::string key, type, unit, default_value, allowed, doc;
};

// `overrides` are "key=value" strings (from --set), applied on top of the file, TOML syntax
// for the value (strings may be given bare).
Case load_case(const std::string& path, const std::vector<std::string>& overrides = {});
Case parse_case_string(const std::string& toml_text, const std::string& display_name,
                       const std::vector<std::string>& overrides = {});

// Every top-level key with its documentation (for `nappe keys` and the README).
std::vector<KeyDoc> key_docs();

// The resolved configuration as TOML text (for `nappe check` and the run folder).
std::string resolved_toml(const Case& c);

}  // namespace nappe
