#pragma once
// The probe types a case file may declare, with their keys: the one table both the case-file
// validator and the probe factory read.
#include <string>
#include <vector>

namespace nappe {

enum class ParamKind { number, vector, string, boolean };

struct ProbeKey {
  std::string name;
  ParamKind kind;
  std::string unit, doc;
  bool required = false;
};

struct ProbeType {
  std::string type, doc;
  std::vector<ProbeKey> keys;
};

const std::vector<ProbeType>& probe_types();
const ProbeType* find_probe_type(const std::string& type);

}  // namespace nappe
