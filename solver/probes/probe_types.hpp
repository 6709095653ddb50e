#pragma once
// The probe types a case file may declare ([[probe]] type = "..."): each probe's file
// (probes/*.cpp) declares its type once, beside the implementation: name, documentation, keys
// (kind, unit, meaning, required or default) and factory, and adds it to the registry with
// `static const Registrar<ProbeType> reg{...}`. The case reader validates [[probe]] tables
// against it, fills the declared defaults in (TypedTable::defaults) and `nappe keys` lists it.
#include <memory>
#include <string>
#include <vector>

#include "key_decl.hpp"
#include "model/case.hpp"
#include "registry.hpp"

namespace nappe {

class Probe;

struct ProbeType {
  std::string name, doc;
  std::vector<KeyDecl> keys;
  std::unique_ptr<Probe> (*make)(const TypedTable&, const Case&);
  bool is_default = false;  // no probe type is a default; the registry lists them by name
};

inline const Registry<ProbeType>& probe_types() { return Registry<ProbeType>::get(); }

}  // namespace nappe
