#pragma once
// Points hashed by cell, for nearest-point queries while a scene is built (geometry/scene.cpp,
// geometry/half_inside_walls.cpp).
#include <cmath>
#include <cstddef>
#include <unordered_map>
#include <vector>

#include "geometry/lattice.hpp"

namespace nappe {

class PointHash {
 public:
  explicit PointHash(double cell) : cell_(cell) {}
  void insert(double x, double y, std::size_t idx) { map_[key(ix(x), ix(y))].push_back(idx); }
  // Index of the nearest inserted point within radius, or npos.
  template <class Xs, class Ys>
  std::size_t nearest(double x, double y, double radius, const Xs& xs, const Ys& ys) const {
    const long r = static_cast<long>(std::ceil(radius / cell_));
    const long cx = ix(x), cy = ix(y);
    std::size_t best = npos;
    double best_d2 = radius * radius;
    for (long a = cx - r; a <= cx + r; ++a)
      for (long b = cy - r; b <= cy + r; ++b) {
        auto it = map_.find(key(a, b));
        if (it == map_.end()) continue;
        for (std::size_t j : it->second) {
          const double d2 = (xs[j] - x) * (xs[j] - x) + (ys[j] - y) * (ys[j] - y);
          if (d2 <= best_d2) {
            best_d2 = d2;
            best = j;
          }
        }
      }
    return best;
  }
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);

 private:
  long ix(double v) const { return static_cast<long>(std::floor(v / cell_)); }
  static long long key(long a, long b) { return lattice_key(a, b); }
  double cell_;
  std::unordered_map<long long, std::vector<std::size_t>> map_;
};

// A fixed set of points (anything with .x and .y) and their hash, for nearest-point queries.
struct PointIndex {
  std::vector<double> xs, ys;
  PointHash hash;
  template <class Points> PointIndex(const Points& pts, double cell) : hash(cell) {
    for (std::size_t k = 0; k < pts.size(); ++k) {
      xs.push_back(pts[k].x);
      ys.push_back(pts[k].y);
      hash.insert(pts[k].x, pts[k].y, k);
    }
  }
  // Index of the nearest point within radius, or PointHash::npos.
  std::size_t nearest(double x, double y, double radius) const { return hash.nearest(x, y, radius, xs, ys); }
};

}  // namespace nappe
