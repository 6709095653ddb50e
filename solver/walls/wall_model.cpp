#include "walls/wall_model.hpp"

#include <stdexcept>

namespace nappe {

const WallModel& default_wall_model() { return wall_models().default_entry(); }

// The wall model instantiates the pair loop with its contact policy (physics/pair_loop.hpp).
std::uint64_t evaluate_rates(Particles& ps, const NeighbourGrid& grid, const SchemeParams& sp, const TaitEOS& eos,
                             StageFields& sf, Rates& out) {
  return sp.wall->evaluate(ps, grid, sp, eos, sf, out);
}

void update_wall_state(Particles& ps, const NeighbourGrid& grid, const SchemeParams& sp, const TaitEOS& eos,
                       StageFields& sf) {
  sp.wall->update_wall_state(ps, grid, sp, eos, sf);
}

double wall_param(const SchemeParams& sp, const WallModel& model, std::string_view key) {
  if (const auto it = sp.wall_params.find(std::string(key)); it != sp.wall_params.end()) return it->second;
  for (const KeyDecl& d : model.params)
    if (d.name == key) return d.default_number();
  throw std::logic_error("wall '" + model.name + "' reads the undeclared key " + std::string(key));
}

}  // namespace nappe
