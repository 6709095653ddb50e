#pragma once
// The interchangeable pieces of a WCSPH scheme, each chosen by name in the case file and each
// declared once, next to its implementation: kernels (kernels/kernels.hpp) and density
// treatments (physics/density_treatments.hpp) are type lists of pair-loop policies; walls
// (walls/wall_model.hpp, one file per wall) and integrators (integrators/integrator.hpp) are
// registries (registry.hpp).
#include <map>
#include <string>

#include "kernels/kernels.hpp"
#include "physics/density_treatments.hpp"

namespace nappe {

struct WallModel;
const WallModel& default_wall_model();
struct IntegratorModel;
const IntegratorModel& default_integrator_model();

// Resolved numbers of the wall models, by their [wall] key (walls/wall_model.hpp).
using WallParams = std::map<std::string, double>;

// Numbers the right-hand side needs, resolved from a case (SI units).
struct SchemeParams {
  KernelKind kernel{};
  const WallModel* wall = &default_wall_model();
  DensityKind density{};
  double dx = 0.01;  // initial particle spacing (m)
  double h = 0.01;   // smoothing length (m)
  double rho0 = 1000.0, c0 = 34.0, gamma = 7.0;
  double gx = 0.0, gy = -9.81;                    // gravity vector (m/s^2)
  double delta = 0.1;                             // delta-SPH coefficient (Molteni & Colagrossi 2009)
  bool diffusion_hydrostatic_correction = false;  // diffuse only the dynamic density (Fourtakas 2019)
  bool kernel_table = true;                       // tabulated kernel in the pair loop (kernels.hpp ShapeTable)
  double alpha = 0.0;                             // Monaghan artificial viscosity coefficient
  WallParams wall_params;                         // [wall] keys, every default filled in (Case::resolved_wall_params)
  double nu = 0.0;                                // laminar kinematic viscosity (Morris 1997; m^2/s), 0: none
  double wall_gate = 0.0075;  // fluid sees wall particle s only if (x_a - x_s).n_s > gate_shift_s - wall_gate
  // No-slip by Adami et al. (2012) eqs. 22-23: a dummy particle's velocity in the laminar
  // viscosity is 2 u_wall - (the fluid's velocity interpolated there), so the velocity vanishes
  // on the surface between the fluid and the walls, not on the wall particles. Set with the
  // half-inside layout (discretisation.walls_half_inside), whose wall particles stand inside,
  // when the laminar viscosity is on (nothing else reads the extrapolated velocity).
  bool wall_velocity_extrapolated = false;
  // A driving acceleration along x (m/s^2; physics.body_force_x), in the momentum equation only:
  // in a periodic channel the viscous stress balances it, not the pressure, so the wall
  // pressure (Adami's g term) and the hydrostatic correction leave it out.
  double body_force_x = 0.0;
};

}  // namespace nappe
