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
// two are equally near (a corner's bisector).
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
  return nn > 0 ? Vec2{nx / nn, ny / nn} : Vec2{0.0, 0.0};
}

}  // namespace

void add_walls_half_inside(const Case& c, Scene& s, std::unordered_map<long long, char>& used) {
  const double dx = c.dx, ox = c.lattice_origin[0], oy = c.lattice_origin[1];
  const double reach = s.support + dx;
  const double depth = (s.dummy_layers + 1) * dx;
  struct Point {
    double x, y, nx, ny;
  };
  std::vector<Point> iface;
  std::vector<Vec2> dummies;
  for (const auto& poly : s.solids)
    for_each_lattice_point_around(poly, ox, oy, dx, [&](long i, long j, double x, double y) {
      if (!poly.contains(x, y) || s.outside_strip(x)) return;
      const double d = poly.distance_to_boundary(x, y);
      if (d >= depth * (1 - 1e-9) || !s.cells.reached_within(x, y, reach)) return;
      const long long k = lattice_key(i, j);
      if (used.count(k)) return;  // two solids overlap here: one particle
      used[k] = 1;
      if (d >= dx) {
        dummies.push_back({x, y});
        return;
      }
      const Vec2 n = nearest_edge_normal(poly, x, y, 1e-9 * dx);
      iface.push_back({x, y, n[0], n[1]});
    });
  const PointIndex index(iface, dx);
  Particles& ps = s.particles;
  for (const Point& q : iface) ps.add(Kind::wall_interface, q.x, q.y, 0, 0, c.rho0, c.rho0 * dx * dx, q.nx, q.ny);
  for (const Vec2& q : dummies) {
    const std::size_t near = index.nearest(q[0], q[1], depth);
    if (near == PointHash::npos) continue;  // no wet surface within the kernel's reach
    ps.add(Kind::wall_dummy, q[0], q[1], 0, 0, c.rho0, c.rho0 * dx * dx, iface[near].nx, iface[near].ny);
  }
}

}  // namespace nappe
