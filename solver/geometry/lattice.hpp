#pragma once
// The particle lattice of spacing dx through (ox, oy), as the scene walks it (geometry/scene.cpp,
// geometry/half_inside_walls.cpp).
#include <cmath>

#include "model/polygon.hpp"

namespace nappe {

// The key of point (i, j) of a lattice: the scene's maps of taken points, the point hash's cells.
inline long long lattice_key(long i, long j) { return (static_cast<long long>(i) << 32) ^ (j & 0xffffffffLL); }

// fn(i, j, x, y) for every lattice point of the bounding box of `poly` widened to whole cells.
template <class Fn> void for_each_lattice_point_around(const Polygon& poly, double ox, double oy, double dx, Fn&& fn) {
  double x0, y0, x1, y1;
  poly.bounds(x0, y0, x1, y1);
  const long i0 = static_cast<long>(std::floor((x0 - ox) / dx)), i1 = static_cast<long>(std::ceil((x1 - ox) / dx));
  const long j0 = static_cast<long>(std::floor((y0 - oy) / dx)), j1 = static_cast<long>(std::ceil((y1 - oy) / dx));
  for (long j = j0; j <= j1; ++j)
    for (long i = i0; i <= i1; ++i) fn(i, j, ox + i * dx, oy + j * dx);
}

}  // namespace nappe
