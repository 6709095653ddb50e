#pragma once
// The second wall layout (discretisation.walls_half_inside; docs/method.md sections 4 and 9).
#include <unordered_map>

#include "geometry/scene.hpp"
#include "model/case.hpp"

namespace nappe {

// Walls with their layers half a spacing inside the surface (discretisation.walls_half_inside;
// Adami, Hu & Adams 2012), for a lattice whose lines run half a spacing off the surfaces
// (discretisation.lattice_origin): the lattice points inside a solid of which a fluid particle
// in a reachable cell has one within a kernel support; the interface layer those less than dx
// deep, with the outward normal of their nearest edge (a corner's: the mean of its two edges');
// the dummy layers those less than (1 + dummy layers) dx deep, with the normal of their nearest
// interface point (as the first layout's, geometry/scene.cpp). Then each edge's layers are
// completed to that depth where a solid is thinner than it: a point whose particles serve only
// the opposite face, or one past the far face, gets a particle with the edge's normal and its
// depth behind the edge as its gate_shift (particles/particles.hpp), so only the fluid in front
// of that edge sees it. The fluid then stands dx/2 off the surface, its cells ending on it.
// `used`: the lattice points taken (by the fluid, then by these walls); s.dummy_layers: set by
// the caller (geometry/scene.cpp's add_walls).
void add_walls_half_inside(const Case& c, Scene& s, std::unordered_map<long long, char>& used);

}  // namespace nappe
