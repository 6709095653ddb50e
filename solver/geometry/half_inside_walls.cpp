#include "geometry/half_inside_walls.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/lattice.hpp"
#include "geometry/point_hash.hpp"
#include "walls/wall_model.hpp"

namespace nappe {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The outward normal of the edge of `p` nearest to (x, y); the mean of the nearest edges' where
// two are equally near (a corner's bisector); zero where they face opposite ways (the middle of
// a plate).
Vec2 nearest_edge_normal(const Polygon& p, double x, double y, double tol) {
  double best = kInf;
  const std::size_t m = p.v.size();
  for (std::size_t k = 0; k < m; ++k) best = std::min(best, segment_distance({x, y}, p.v[k], p.v[(k + 1) % m]));
  double nx = 0, ny = 0;
  for (std::size_t k = 0; k < m; ++k) {
    const Vec2& a = p.v[k];
    const Vec2& b = p.v[(k + 1) % m];
    const double len = std::hypot(b[0] - a[0], b[1] - a[1]);
    if (len <= 0 || segment_distance({x, y}, a, b) > best + tol) continue;
    nx += (b[1] - a[1]) / len;  // counter-clockwise: outward
    ny += -(b[0] - a[0]) / len;
  }
  const double nn = std::hypot(nx, ny);
  return nn > 0.5 ? Vec2{nx / nn, ny / nn} : Vec2{0.0, 0.0};
}

struct WallPoint {
  Kind kind;
  double x, y, nx, ny, gate_shift;
};
using NormalsAt = std::unordered_map<long long, std::vector<Vec2>>;

// Whether one of the particles at a lattice point faces along n (serves the surface of normal n).
bool faces(const NormalsAt& at, long long key, const Vec2& n) {
  const auto it = at.find(key);
  if (it == at.end()) return false;
  for (const Vec2& m : it->second)
    if (m[0] * n[0] + m[1] * n[1] > 0.5) return true;
  return false;
}

// Whether every particle at a lattice point faces away from n (a thin solid's far side), or the
// point was left to its sides (`opposite`).
bool faces_away(const NormalsAt& at, const std::unordered_map<long long, char>& opposite, long long key,
                const Vec2& n) {
  if (opposite.count(key)) return true;
  const auto it = at.find(key);
  if (it == at.end()) return false;
  for (const Vec2& m : it->second)
    if (m[0] * n[0] + m[1] * n[1] >= -0.5) return false;
  return true;
}

// A thin solid's sides (docs/method.md section 4): each edge's layers to the full depth behind
// it, where the layers of the nearest-edge pass serve the opposite face or stand nowhere (past
// the solid's far face). Each such particle has the edge's normal and its depth behind the edge
// as gate_shift, so that only fluid in front of that edge sees it.
void add_thin_solid_sides(const Case& c, const Scene& s, std::size_t solid, double depth, NormalsAt& at,
                          const std::unordered_map<long long, char>& opposite, std::vector<WallPoint>& out) {
  const auto [ox, oy] = c.particle_origin();
  const double dx = c.dx, reach = s.support + dx;
  const Polygon& poly = s.solids[solid];
  const std::size_t m = poly.v.size();
  for (std::size_t e = 0; e < m; ++e) {
    const Vec2 a = poly.v[e], b = poly.v[(e + 1) % m];
    const double len = std::hypot(b[0] - a[0], b[1] - a[1]);
    if (len <= 0) continue;
    const Vec2 t{(b[0] - a[0]) / len, (b[1] - a[1]) / len}, n{t[1], -t[0]};
    const Polygon strip{{a, b, {b[0] - depth * n[0], b[1] - depth * n[1]}, {a[0] - depth * n[0], a[1] - depth * n[1]}}};
    for_each_lattice_point_around(strip, ox, oy, dx, [&](long i, long j, double x, double y) {
      const double d = (a[0] - x) * n[0] + (a[1] - y) * n[1], along = (x - a[0]) * t[0] + (y - a[1]) * t[1];
      if (d <= 0 || d >= depth * (1 - 1e-9) || along < 0 || along > len) return;
      if (s.outside_strip(x) || !s.cells.reached_within(x, y, reach, n, d)) return;  // no fluid in front of e
      const long long key = lattice_key(i, j);
      if (faces(at, key, n)) return;
      if (poly.contains(x, y)) {
        if (!faces_away(at, opposite, key, n)) return;  // a corner's points serve both its edges
      } else if (s.penetrated(x, y)) {
        return;  // another solid's points
      }
      at[key].push_back(n);
      out.push_back({d < dx ? Kind::wall_interface : Kind::wall_dummy, x, y, n[0], n[1], d});
    });
  }
}

}  // namespace

void add_walls_half_inside(const Case& c, Scene& s, std::unordered_map<long long, char>& used) {
  const auto [ox, oy] = c.particle_origin();
  const double dx = c.dx;
  const double reach = s.support + dx;
  const double depth = (s.dummy_layers + 1) * dx;
  struct Point {
    long long key;
    double x, y, nx, ny;
  };
  std::vector<Point> iface, dummies;
  std::unordered_map<long long, char> opposite;  // points midway between opposite faces
  for (const auto& poly : s.solids)
    for_each_lattice_point_around(poly, ox, oy, dx, [&](long i, long j, double x, double y) {
      if (!poly.contains(x, y) || s.outside_strip(x)) return;
      const double d = poly.distance_to_boundary(x, y);
      if (d >= depth * (1 - 1e-9) || !s.cells.reached_within(x, y, reach)) return;
      const long long k = lattice_key(i, j);
      if (used.count(k)) return;  // two solids overlap here: one particle
      used[k] = 1;
      if (d >= dx) {
        dummies.push_back({k, x, y, 0, 0});
        return;
      }
      const Vec2 n = nearest_edge_normal(poly, x, y, 1e-9 * dx);
      if (n[0] == 0 && n[1] == 0) opposite[k] = 1;
      else iface.push_back({k, x, y, n[0], n[1]});
    });
  const PointIndex index(iface, dx);
  std::vector<WallPoint> walls;
  NormalsAt at;
  for (const Point& q : iface) {
    walls.push_back({Kind::wall_interface, q.x, q.y, q.nx, q.ny, 0.0});
    at[q.key].push_back({q.nx, q.ny});
  }
  for (const Point& q : dummies) {
    const std::size_t near = index.nearest(q.x, q.y, depth);
    if (near == PointHash::npos) continue;  // no wet surface within the kernel's reach
    walls.push_back({Kind::wall_dummy, q.x, q.y, iface[near].nx, iface[near].ny, 0.0});
    at[q.key].push_back({iface[near].nx, iface[near].ny});
  }
  for (std::size_t k = 0; k < s.solids.size(); ++k) add_thin_solid_sides(c, s, k, depth, at, opposite, walls);
  Particles& ps = s.particles;
  std::stable_partition(walls.begin(), walls.end(), [](const WallPoint& w) { return w.kind == Kind::wall_interface; });
  for (const WallPoint& w : walls) ps.add(w.kind, w.x, w.y, 0, 0, c.rho0, c.rho0 * dx * dx, w.nx, w.ny, w.gate_shift);
}

}  // namespace nappe
