#pragma once
// Fluid through a solid to its far side (the `leaked` detector of stability/outcome). A fluid
// particle that the run's penetration check found inside a solid (Particles::penetrated) is
// followed: when it is first seen inside, the outward normal n_in of the solid's face nearest
// to it is recorded (the face it came through: it is at most skin/4 deep, the largest move of
// one step); when it is next seen outside that solid, the normal n_out of the face nearest to it
// then is the face it left by. It leaked when n_in . n_out < -1/2: it left by a face turned away
// from the one it came in by (through a plate or a tank wall), not by the same face (pushed back
// out) nor by a neighbouring face at a corner (cut across the corner of a crest).
#include <cstddef>
#include <cstdint>
#include <map>
#include <vector>

#include "model/polygon.hpp"
#include "particles/particles.hpp"

namespace nappe {

// The outward normal of the edge of `p` nearest to (x, y).
Vec2 nearest_face_normal(const Polygon& p, double x, double y);

class LeakTracker {
 public:
  static constexpr double kFarSide = -0.5;  // n_in . n_out below this: the far side
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);

  // After a step: updates the followed particles; returns the first (in store order) particle
  // that leaked in this step, or npos.
  std::size_t step(const Particles& ps, const std::vector<Polygon>& solids);

  // Checkpoint state: id, solid, n_in per followed particle.
  std::vector<double> save() const;
  void load(const std::vector<double>& s);

 private:
  struct Entry {
    int solid = 0;
    Vec2 normal{0.0, 0.0};
  };
  std::map<std::uint32_t, Entry> inside_;  // by particle id, in id order (deterministic)
};

}  // namespace nappe
