#include "walls/wall_model.hpp"

#include <stdexcept>

namespace nappe {

const WallModel& default_wall_model() { return wall_models().default_entry(); }

double wall_param(const SchemeParams& sp, const WallModel& model, std::string_view key) {
  if (const auto it = sp.wall_params.find(std::string(key)); it != sp.wall_params.end()) return it->second;
  for (const KeyDecl& d : model.params)
    if (d.name == key) return d.default_number();
  throw std::logic_error("wall '" + model.name + "' reads the undeclared key " + std::string(key));
}

}  // namespace nappe
