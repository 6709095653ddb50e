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
  // The right-hand side with this wall (physics/rates.hpp evaluate_rates), and the wall state alone.
  std::uint64_t (*evaluate)(Particles&, const NeighbourGrid&, const SchemeParams&, const TaitEOS&, StageFields&,
                            Rates&) = nullptr;
  void (*update_wall_state)(Particles&, const NeighbourGrid&, const SchemeParams&, const TaitEOS&,
                            StageFields&) = nullptr;
};

inline const Registry<WallModel>& wall_models() { return Registry<WallModel>::get(); }

// A wall key's value: sp.wall_params, else the model's declared default.
double wall_param(const SchemeParams& sp, const WallModel& model, std::string_view key);

}  // namespace nappe
