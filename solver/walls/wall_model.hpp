#pragma once
// A wall treatment (scheme.wall), declared once in its own file (walls/*_wall.cpp): its name,
// its documentation, the [wall] keys it reads (unit, default, range, meaning), how the scene
// builds it, and its right-hand side (the pair loop instantiated with its contact policy,
// physics/pair_loop.hpp). The file adds it with `static const Registrar<WallModel> reg{...}`;
// the case reader, case.toml, `nappe keys` and summary.json read it from the registry.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "key_decl.hpp"
#include "physics/scheme.hpp"
#include "registry.hpp"

namespace nappe {

struct Particles;
class NeighbourGrid;
struct TaitEOS;
struct StageFields;
struct Rates;

// What a wall's "0: ..." defaults may depend on: numbers of the scene, not the case file.
struct WallScene {
  double water_height = 0;  // H: top of the water minus its lowest point (m)
};

struct WallModel {
  std::string name, doc;
  bool is_default = false;
  std::vector<KeyDecl> params;    // keys of the [wall] table this wall reads
  bool dummy_layers = true;       // dummy layers behind the interface layer (false: the interface layer only)
  bool evolving_density = false;  // wall density follows continuity from a hydrostatic start (else rho0)
  // Gives the "0: ..." defaults of this wall's keys their value from the scene (may be null).
  void (*resolve)(const WallScene&, WallParams&) = nullptr;
  // The right-hand side with this wall (evaluate_rates below), and the wall state alone.
  std::uint64_t (*evaluate)(Particles&, const NeighbourGrid&, const SchemeParams&, const TaitEOS&, StageFields&,
                            Rates&) = nullptr;
  void (*update_wall_state)(Particles&, const NeighbourGrid&, const SchemeParams&, const TaitEOS&,
                            StageFields&) = nullptr;
};

// Evaluates the rates at the current state of `ps` with the case's wall (sp.wall). Updates
// ps.p (fluid: Tait; walls: the wall treatment's pressure, and rho for Adami walls). Returns
// the number of interacting pairs seen from fluid particles (i, j within the support).
std::uint64_t evaluate_rates(Particles& ps, const NeighbourGrid& grid, const SchemeParams& sp, const TaitEOS& eos,
                             StageFields& sf, Rates& out);

// Brings wall pressures up to date with the fluid (for output), without computing rates.
void update_wall_state(Particles& ps, const NeighbourGrid& grid, const SchemeParams& sp, const TaitEOS& eos,
                       StageFields& sf);

inline const Registry<WallModel>& wall_models() { return Registry<WallModel>::get(); }

// A wall key's value: sp.wall_params, else the model's declared default.
double wall_param(const SchemeParams& sp, const WallModel& model, std::string_view key);

}  // namespace nappe
