#pragma once
// One registry per pluggable family (walls, probes, integrators; open boundaries next): each
// member declares its name, documentation, parameters and entry points once, in its own file,
// and adds itself with a static Registrar. The case reader, the resolved case.toml writer,
// `nappe keys` and the run's summary read the registry; nothing else lists the members.
// (The core library is an object library, so that a member's file is linked although no
// other file names it.) Kernels and density treatments are compile-time policies of the pair
// loop: their families are type lists (kernels/kernels.hpp, physics/density_treatments.hpp).
#include <algorithm>
#include <string>
#include <string_view>
#include <vector>

namespace nappe {

// Entry needs `std::string name` and `bool is_default`.
template <class Entry> class Registry {
 public:
  static Registry& get() {
    static Registry r;
    return r;
  }
  // No read of *e here, nor of the other entries: they are other files' globals, which may not
  // be built yet during static initialisation (ASan's strict_init_order flags such reads).
  void add(const Entry* e) {
    entries_.push_back(e);
    sorted_ = false;
  }
  const std::vector<const Entry*>& all() const { return sorted(); }
  const Entry* find(std::string_view name) const {
    for (const Entry* e : sorted())
      if (e->name == name) return e;
    return nullptr;
  }
  const Entry& default_entry() const { return *sorted().front(); }
  std::vector<std::string_view> names() const {
    std::vector<std::string_view> n;
    for (const Entry* e : sorted()) n.push_back(e->name);
    return n;
  }

 private:
  // The default first, then by name: a stable order whatever the link order. Sorted at the
  // first read, which comes after start-up (the registrars only add).
  const std::vector<const Entry*>& sorted() const {
    if (!sorted_) {
      std::sort(entries_.begin(), entries_.end(), [](const Entry* a, const Entry* b) {
        return a->is_default != b->is_default ? a->is_default : a->name < b->name;
      });
      sorted_ = true;
    }
    return entries_;
  }
  mutable std::vector<const Entry*> entries_;
  mutable bool sorted_ = true;
};

// `static const Registrar<WallModel> reg{model};` in the member's file adds it at start-up.
template <class Entry> struct Registrar {
  explicit Registrar(const Entry& e) { Registry<Entry>::get().add(&e); }
};

}  // namespace nappe
