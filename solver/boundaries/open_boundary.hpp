#pragma once
// Open boundaries ([[boundary]] tables): an inlet buffer that feeds the domain, an outlet
// buffer and a sink region that take fluid out of it (docs/open_boundaries.md). Each type is
// declared once in its own file (boundaries/inlet.cpp, outlet.cpp, sink.cpp): its name, its
// documentation, its keys (kind, unit, meaning, required or default) and its factory, added
// with `static const Registrar<BoundaryType> reg{...}`; the case reader validates the tables
// against it and `nappe keys` lists it, as for probes (probes/probe_types.hpp).
//
// A buffer particle is a fluid particle (Kind::fluid, so that the pair loop and the walls see
// it as fluid) whose `zone` is its boundary's index + 1; its rates are overwritten after every
// evaluation of the right-hand side (impose), so that it moves as the boundary prescribes.
// After each step exchange() moves particles between the domain and the buffers, inserts and
// removes them (in the store's order: deterministic at any thread count) and books every
// crossing in the mass ledger. The run rebuilds the neighbour lists after any change.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "boundaries/mass_ledger.hpp"
#include "key_decl.hpp"
#include "model/case.hpp"
#include "particles/particles.hpp"
#include "physics/rates.hpp"
#include "physics/tait_eos.hpp"
#include "registry.hpp"

namespace nappe {

// What an open boundary needs of the run at an exchange.
struct BoundaryContext {
  const Case& c;
  const TaitEOS& eos;
  double support;  // kernel support (m)
  MassLedger& ledger;
};

class OpenBoundary {
 public:
  OpenBoundary(TypedTable spec, std::uint8_t zone) : spec_(std::move(spec)), zone_(zone) {}
  virtual ~OpenBoundary() = default;
  const std::string& name() const { return spec_.name; }
  std::uint8_t zone() const { return zone_; }
  // Fills the buffer at the start of a run (after the settling phase, if any).
  virtual void populate(Particles& /*ps*/, const BoundaryContext& /*ctx*/) {}
  // The rates of buffer particle i (zone() == ps.zone[i]), after every right-hand side.
  virtual void impose(const Particles& /*ps*/, std::size_t /*i*/, Rates& /*r*/) const {}
  // After a step: crossings, insertions, removals. Returns whether the particle set changed.
  virtual bool exchange(Particles& ps, const BoundaryContext& ctx) = 0;
  // What the boundary remembers across steps, for restart files.
  virtual std::vector<double> save_state() const { return {}; }
  virtual void load_state(const std::vector<double>& /*state*/) {}
  // What is wrong with a restart file's state for this boundary ("" when nothing), asked before
  // load_state(); the run then refuses a state that save_state() does not give back unchanged.
  virtual std::string state_problem(const std::vector<double>& /*state*/) const { return ""; }

 protected:
  TypedTable spec_;
  std::uint8_t zone_;
};

// What a type of open boundary is to the rest of the code (the case checks, `nappe fv`): the
// type declares it; nothing tests a type's name.
enum class BoundaryRole {
  inlet,   // a buffer that feeds the domain (upstream of every outlet; fv: the inflow patch)
  outlet,  // a buffer that takes fluid out (downstream of every inlet; fv: an outflow region)
  sink,    // a region that takes fluid out, no buffer (fv: an outflow region)
};

struct BoundaryType {
  std::string name, doc;
  std::vector<KeyDecl> keys;  // the same declarations as a probe's (key_decl.hpp)
  std::unique_ptr<OpenBoundary> (*make)(const TypedTable&, const Case&, std::uint8_t zone);
  BoundaryRole role;
  bool is_default = false;  // none is; the registry lists them by name
  // A buffer the fluid sees (at least a kernel support deep, clear of solids); not a sink.
  bool is_buffer() const { return role != BoundaryRole::sink; }
};

inline const Registry<BoundaryType>& boundary_types() { return Registry<BoundaryType>::get(); }

// The case's open boundaries, in case order (boundary k has zone k + 1).
std::vector<std::unique_ptr<OpenBoundary>> make_open_boundaries(const Case& c);

// The rates of every buffer particle (after evaluate_rates).
void impose_open_boundaries(const std::vector<std::unique_ptr<OpenBoundary>>& bs, const Particles& ps, Rates& r);

// Checks of the [[boundary]] tables against each other, the solids, the water and the domain
// (the case reader calls it): a region larger than 1e7 dx^2, a buffer overlapping a solid or
// outside the domain box, thinner than the kernel support, an outlet upstream of an inlet, an
// inlet off the particle lattice or with no solid under its bed, `q` given in level mode, two
// regions that overlap, water covering a buffer. Throws CaseError naming the file and key.
void check_open_boundaries(const Case& c);

// The region [x0, y0, x1, y1] of a boundary table (every type has `rect`).

// Removes the particles i for which remove(i) is true, keeping the order of the rest (the
// predicate sees the store before any removal). Returns whether one was removed.
template <class Pred> bool remove_where(Particles& ps, Pred remove) {
  std::vector<std::uint8_t> keep(ps.size(), 1);
  bool removed = false;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (remove(i)) {
      keep[i] = 0;
      removed = true;
    }
  if (removed) ps.compact(keep);
  return removed;
}

// Books fluid particle i as outflow (mass and volume m/rho).
inline void book_outflow(MassLedger& ledger, const Particles& ps, std::size_t i) {
  ledger.mass_out += ps.m[i];
  ledger.volume_out += ps.m[i] / ps.rho[i];
}

// The registered type of a [[boundary]] table (the case reader checked its name).
const BoundaryType& type_of(const TypedTable& spec);

// Hydrostatic density under a free surface at eta: the inverse Tait of rho0 g (eta - y)
// (paper eq. 4), the pressure of a gradually varied open-channel flow.
double hydrostatic_density(const TaitEOS& eos, double rho0, double g, double eta, double y);

}  // namespace nappe
