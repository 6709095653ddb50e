#include "geometry/half_inside_walls.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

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
  s.dummy_layers = !c.wall->dummy_layers ? 0 : static_cast<int>(std::ceil((s.support - dx) / dx - 1e-9));
  const double depth = (s.dummy_layers + 1) * dx;
  struct Point {
    double x, y, d, nx, ny;
  };
  std::vector<Point> iface, dummies;
  for (const auto& poly : s.solids) {
    double x0, y0, x1, y1;
    poly.bounds(x0, y0, x1, y1);
    const long i0 = static_cast<long>(std::floor((x0 - ox) / dx)), i1 = static_cast<long>(std::ceil((x1 - ox) / dx));
    const long j0 = static_cast<long>(std::floor((y0 - oy) / dx)), j1 = static_cast<long>(std::ceil((y1 - oy) / dx));
    for (long j = j0; j <= j1; ++j)
      for (long i = i0; i <= i1; ++i) {
        const double x = ox + i * dx, y = oy + j * dx;
        if (!poly.contains(x, y) || s.outside_strip(x)) continue;
        const double d = poly.distance_to_boundary(x, y);
        if (d >= depth * (1 - 1e-9) || !s.cells.reached_within(x, y, reach)) continue;
        const long long k = (static_cast<long long>(i) << 32) ^ (j & 0xffffffffLL);
        if (used.count(k)) continue;  // two solids overlap here: one particle
        used[k] = 1;
        const Vec2 n = d < dx ? nearest_edge_normal(poly, x, y, 1e-9 * dx) : Vec2{0.0, 0.0};
        (d < dx ? iface : dummies).push_back({x, y, d, n[0], n[1]});
      }
  }
  const PointIndex index(iface, dx);
  Particles& ps = s.particles;
  for (const Point& q : iface) ps.add(Kind::wall_interface, q.x, q.y, 0, 0, c.rho0, c.rho0 * dx * dx, q.nx, q.ny);
  for (const Point& q : dummies) {
    const std::size_t near = index.nearest(q.x, q.y, depth);
    if (near == PointHash::npos) continue;  // no wet surface within the kernel's reach
    ps.add(Kind::wall_dummy, q.x, q.y, 0, 0, c.rho0, c.rho0 * dx * dx, iface[near].nx, iface[near].ny);
  }
}

}  // namespace nappe
