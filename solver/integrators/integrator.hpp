#pragma once
// Time integrators for dU/dt = L(U), U = (x, y, u, v, rho) of every particle (walls have zero
// rates except the density of dynamic walls). Each keeps the state at the start of its last
// step, so that a step that blew up can be undone and the last good state written.
#include <functional>
#include <memory>

#include "exec/thread_team.hpp"
#include "particles/particles.hpp"
#include "physics/rates.hpp"
#include "physics/scheme.hpp"
#include "registry.hpp"

namespace nappe {

using RateFn = std::function<void(Particles&, Rates&)>;

// A copy of the state fields of a store (kStateFields, particles/particles.hpp).
struct StateCopy : ParticleState {
  void save(const Particles& ps) {
    const std::size_t n = ps.size();
    for (const auto& f : kStateFields) (this->*f.member).resize(n);
    parallel_for(n, [&](std::size_t i) {
      for (const auto& f : kStateFields) (this->*f.member)[i] = (ps.*f.member)[i];
    });
  }
  void restore(Particles& ps) const {
    for (const auto& f : kStateFields) ps.*f.member = this->*f.member;
  }
};

class Integrator {
 public:
  virtual ~Integrator() = default;
  virtual void step(Particles& ps, double dt, const RateFn& rates) = 0;
  virtual int evaluations_per_step() const = 0;
  void restore_start(Particles& ps) const { start_.restore(ps); }

 protected:
  StateCopy start_;
};

// A time integrator (scheme.integrator), declared once beside its implementation
// (integrators.cpp) and added to the registry there.
struct IntegratorModel {
  std::string name, doc;
  bool is_default = false;
  double default_cfl;  // scheme.cfl = 0: this CFL number (README "Time step")
  int order;           // of accuracy (tests/unit/test_rk4_order.cpp measures it on every integrator)
  std::unique_ptr<Integrator> (*make)();
};

inline const Registry<IntegratorModel>& integrators() { return Registry<IntegratorModel>::get(); }

// The integrator a case names (Case::integrator), e.g. make_integrator(*integrators().find("rk4")).
inline std::unique_ptr<Integrator> make_integrator(const IntegratorModel& kind) { return kind.make(); }

}  // namespace nappe
