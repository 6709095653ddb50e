#include "geometry/scene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

#include <fmt/format.h>

#include "boundaries/open_boundary.hpp"
#include "geometry/half_inside_walls.hpp"
#include "geometry/lattice.hpp"
#include "geometry/point_hash.hpp"
#include "model/case_error.hpp"
#include "walls/dynamic_crespo2007.hpp"
#include "walls/wall_model.hpp"

namespace nappe {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct WallPoint {
  double x, y, nx, ny;
};

// The interface layer: points on every exposed solid edge at spacing len / round(len / dx);
// a vertex takes the mean normal of its two edges. Edges shared by two solids are not exposed.
std::vector<WallPoint> interface_layer(const Scene& s, double dx) {
  std::vector<WallPoint> pts;
  std::vector<double> xs, ys;
  PointHash hash(dx);
  for (const auto& poly : s.solids) {
    const std::size_t nv = poly.v.size();
    for (std::size_t e = 0; e < nv; ++e) {
      const Vec2 a = poly.v[e], b = poly.v[(e + 1) % nv], prev = poly.v[(e + nv - 1) % nv];
      const double len = std::hypot(b[0] - a[0], b[1] - a[1]);
      if (len <= 0) continue;
      const double tx = (b[0] - a[0]) / len, ty = (b[1] - a[1]) / len;
      const double enx = ty, eny = -tx;  // outward for counter-clockwise polygons
      const double plen = std::hypot(a[0] - prev[0], a[1] - prev[1]);
      double vnx = enx, vny = eny;
      if (plen > 0) {
        vnx += (a[1] - prev[1]) / plen;
        vny += -(a[0] - prev[0]) / plen;
        const double nn = std::hypot(vnx, vny);
        if (nn > 1e-12) {
          vnx /= nn;
          vny /= nn;
        } else {
          vnx = enx;
          vny = eny;
        }
      }
      const int n = std::max(1, static_cast<int>(std::lround(len / dx)));
      for (int k = 0; k < n; ++k) {
        const double t = len * k / n;
        const double px = a[0] + t * tx, py = a[1] + t * ty;
        const double nx = k == 0 ? vnx : enx, ny = k == 0 ? vny : eny;
        // Exposed? A point just outside this edge must not be inside another solid.
        if (s.inside_solid(px + 0.25 * dx * enx, py + 0.25 * dx * eny, 0.1 * dx)) continue;
        const std::size_t j = hash.nearest(px, py, 0.5 * dx, xs, ys);
        if (j != PointHash::npos) {  // a vertex shared by two solids: one point, mean normal
          double mx = pts[j].nx + nx, my = pts[j].ny + ny;
          const double nn = std::hypot(mx, my);
          if (nn > 1e-12) {
            pts[j].nx = mx / nn;
            pts[j].ny = my / nn;
          }
          continue;
        }
        hash.insert(px, py, pts.size());
        pts.push_back({px, py, nx, ny});
        xs.push_back(px);
        ys.push_back(py);
      }
    }
  }
  return pts;
}

double eta_for_wall(const Case& c, const Scene& s, double x, double y) {
  // Free surface above a wall particle: the highest water region whose span covers x.
  double eta = -kInf;
  for (std::size_t r = 0; r < c.water.size(); ++r) {
    double x0, y0, x1, y1;
    c.water[r].shape.bounds(x0, y0, x1, y1);
    if (x >= x0 - s.support && x <= x1 + s.support && y <= s.water_eta[r]) eta = std::max(eta, s.water_eta[r]);
  }
  return eta;
}

// Refuses geometry whose size the lattice and the neighbour grid cannot take, before any loop
// over it: region corners become lattice indices (a long each, packed into 32 bits for the
// lattice's hash keys), every lattice point of a region's bounding box is visited once, and
// the neighbour grid spans the domain box and the solids with cells of about a kernel support.
// A thin sliver of a polygon or a solid far away passes the particle-count estimate but would
// take hours or tens of GB here.
void check_extents(const Case& c, const Scene& s) {
  constexpr double kMaxIndex = 1e9, kMaxLatticePoints = 1e9, kMaxGridCells = 1e8;
  const double dx = c.dx, ox = c.lattice_origin[0], oy = c.lattice_origin[1];
  const auto fail = [&](const std::string& key, const std::string& what) {
    throw CaseError(fmt::format("{}: {}: {}", c.source_path, key, what));
  };
  const auto region = [&](const std::string& key, const Polygon& p) {
    double x0, y0, x1, y1;
    p.bounds(x0, y0, x1, y1);
    for (double v : {(x0 - ox) / dx, (x1 - ox) / dx, (y0 - oy) / dx, (y1 - oy) / dx})
      if (!(std::abs(v) <= kMaxIndex))
        fail(key, fmt::format("lies more than {:g} dx from discretisation.lattice_origin ({}, {}) at dx = {} m",
                              kMaxIndex, ox, oy, dx));
    const double points = ((x1 - x0) / dx + 1) * ((y1 - y0) / dx + 1);
    if (!(points <= kMaxLatticePoints))
      fail(key, fmt::format("its bounding box holds {:.3g} lattice points at dx = {} m (at most {:g}); use a larger dx",
                            points, dx, kMaxLatticePoints));
  };
  for (std::size_t r = 0; r < c.water.size(); ++r)
    region(fmt::format("water[{}] '{}'", r, c.water[r].name), c.water[r].shape);
  for (std::size_t r = 0; r < c.solids.size(); ++r)
    region(fmt::format("solid[{}] '{}'", r, c.solids[r].name), c.solids[r].shape);
  double X0 = s.domain[0], Y0 = s.domain[1], X1 = s.domain[2], Y1 = s.domain[3];
  for (const auto& p : s.solids) p.extend_bounds(X0, Y0, X1, Y1);
  const double cells = ((X1 - X0) / s.support + 3) * ((Y1 - Y0) / s.support + 3);
  if (!(cells <= kMaxGridCells))
    fail(c.domain_auto ? "domain" : "domain.box",
         fmt::format(
             "the domain box and the solids span {:.4g} m x {:.4g} m: a neighbour grid of {:.3g} cells of {:.3g} m "
             "(at most {:g}); bring the geometry closer together, shrink the domain box or use a larger dx",
             X1 - X0, Y1 - Y0, cells, s.support, kMaxGridCells));
}

}  // namespace

bool Scene::inside_solid(double x, double y, double margin) const {
  for (const auto& p : solids) {
    double x0, y0, x1, y1;
    p.bounds(x0, y0, x1, y1);
    if (x <= x0 || x >= x1 || y <= y0 || y >= y1) continue;
    if (p.contains(x, y) && p.distance_to_boundary(x, y) > margin) return true;
  }
  return false;
}

void Scene::wrap_x(Particles& ps) const {
  if (!periodic_x) return;
  const double x0 = domain[0], length = domain[2] - domain[0];
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] != Kind::fluid) continue;
    if (ps.x[i] < x0) ps.x[i] += length;
    else if (ps.x[i] >= x0 + length) ps.x[i] -= length;
  }
}

double Scene::distance_to_solid(double x, double y) const {
  double d = kInf;
  for (const auto& p : solids) d = std::min(d, p.contains(x, y) ? 0.0 : p.distance_to_boundary(x, y));
  return d;
}

namespace {

// The particles open boundaries add (boundaries/): a buffer full (a particle per dx^2 of its
// region) and the fluid that inlets bring in over the run (discharge: q t_end per unit width;
// level: as much as the domain holds), the domain's fluid no more than the domain box holds.
double open_boundary_particles(const Case& c, double water_area) {
  if (c.boundaries.empty()) return 0;
  double X0 = kInf, Y0 = kInf, X1 = -kInf, Y1 = -kInf, buffers = 0, inflow = 0;
  for (const auto& w : c.water) w.shape.extend_bounds(X0, Y0, X1, Y1);
  for (const auto& s : c.solids) s.shape.extend_bounds(X0, Y0, X1, Y1);
  for (const auto& b : c.boundaries) {
    const Rect r = rect_of(b);
    Polygon::rectangle(r.x0, r.y0, r.x1, r.y1).extend_bounds(X0, Y0, X1, Y1);
    if (!type_of(b).is_buffer()) continue;
    buffers += (r.x1 - r.x0) * (r.y1 - r.y0);
    if (type_of(b).role == BoundaryRole::inlet)
      inflow += b.get_str("mode") == "level" ? kInf : std::abs(b.get("q")) * c.t_end;
  }
  const double box =
      c.domain_auto ? 1.44 * (X1 - X0) * (Y1 - Y0) : (c.domain[2] - c.domain[0]) * (c.domain[3] - c.domain[1]);
  const double domain_fluid = std::min(water_area + inflow, std::max(box, water_area));
  return (buffers + domain_fluid - water_area) / (c.dx * c.dx);
}

}  // namespace

double estimate_particle_count(const Case& c) {
  double area = 0, perimeter = 0;
  for (const auto& w : c.water) area += std::abs(w.shape.signed_area());
  for (const auto& s : c.solids)
    for (std::size_t i = 0; i < s.shape.v.size(); ++i) {
      const auto& a = s.shape.v[i];
      const auto& b = s.shape.v[(i + 1) % s.shape.v.size()];
      perimeter += std::hypot(b[0] - a[0], b[1] - a[1]);
    }
  const double layers = 1.0 + std::ceil(kernel_support_factor(c.kernel) * c.h() / c.dx);
  return area / (c.dx * c.dx) + perimeter / c.dx * layers + open_boundary_particles(c, area);
}

namespace {
// The cell map (geometry/cell_map.hpp): its ceiling is the top of the highest solid, or the
// fluid's highest energy head at the start plus a kernel support and dx if that is higher.
void map_cells(const Case& c, const TaitEOS& eos, Scene& s) {
  double top = -kInf;
  for (const auto& p : s.solids) {
    double x0, y0, x1, y1;
    p.bounds(x0, y0, x1, y1);
    top = std::max(top, y1);
  }
  double head = -kInf;
  const Particles& ps = s.particles;
  for (std::size_t i = 0; i < ps.size(); ++i)
    head = std::max(head, ps.y[i] + eos.tait_pressure(ps.rho[i]) / (c.rho0 * c.gravity) +
                              0.5 * (ps.u[i] * ps.u[i] + ps.v[i] * ps.v[i]) / c.gravity);
  s.reach_ceiling = c.gravity > 0 ? std::max(top, head + s.support + c.dx) : kInf;
  const double box[4] = {s.domain[0], s.domain[1], s.domain[2], s.domain[3]};
  const auto [ox, oy] = c.particle_origin();
  s.cells = CellMap(s.solids, box, c.dx, ox, oy, ps.x, ps.y, s.reach_ceiling);
}

// Walls: the interface layer, then dummy layers on the lattice as deep as the kernel reaches
// from a fluid particle dx off the surface (walls without dummy layers, Lennard-Jones, have the
// interface layer only); of both only the points that a fluid particle in a cell the fluid can
// reach has within a kernel support (that cell's centre within support + dx: the particle can
// stand up to dx/sqrt(2) from it). `used`: the lattice points the fluid took.
void add_walls(const Case& c, const TaitEOS& eos, Scene& s, std::unordered_map<long long, char>& used) {
  if (c.walls_half_inside && c.wall->evolving_density)
    throw CaseError(
        fmt::format("{}: key 'discretisation.walls_half_inside': the {} wall's density evolves from "
                    "a hydrostatic start that this layout does not set; use it with a wall whose "
                    "density does not (hybrid, dummy, penetration, lennard_jones) or set it false",
                    c.source_path, c.wall->name));
  if (s.solids.empty()) return;
  const auto [ox, oy] = c.particle_origin();
  const double dx = c.dx;
  const double reach = s.support + dx;
  s.dummy_layers = !c.wall->dummy_layers ? 0 : static_cast<int>(std::ceil((s.support - dx) / dx - 1e-9));
  if (c.walls_half_inside) return add_walls_half_inside(c, s, used);
  Particles& ps = s.particles;
  std::vector<WallPoint> iface;
  for (const WallPoint& q : interface_layer(s, dx))
    if (s.cells.reached_within(q.x, q.y, reach)) iface.push_back(q);
  const PointIndex index(iface, dx);
  auto wall_rho = [&](double x, double y) {
    if (!c.wall->evolving_density) return c.rho0;
    return dynamic_wall_initial_density(eos, c.rho0, c.gravity, eta_for_wall(c, s, x, y), y);
  };
  for (const auto& q : iface) {
    if (s.outside_strip(q.x)) continue;  // a periodic x: the strip's points only
    const double rho = wall_rho(q.x, q.y);
    ps.add(Kind::wall_interface, q.x, q.y, 0, 0, rho, c.rho0 * dx * dx, q.nx, q.ny);
  }
  if (s.dummy_layers == 0) return;
  const double depth = (s.dummy_layers + 0.5) * dx;
  for (const auto& poly : s.solids)
    for_each_lattice_point_around(poly, ox, oy, dx, [&](long i, long j, double x, double y) {
      if (!poly.contains(x, y) || s.outside_strip(x)) return;
      const long long k = lattice_key(i, j);
      if (used.count(k)) return;  // two solids overlap here: one particle
      const std::size_t near = index.nearest(x, y, depth);
      if (near == PointHash::npos) return;  // deeper than the kernel reaches
      const double d = std::hypot(index.xs[near] - x, index.ys[near] - y);
      if (d < 0.5 * dx * (1 - 1e-9)) return;  // the interface layer stands here
      if (!s.cells.reached_within(x, y, reach)) return;
      used[k] = 1;
      ps.add(Kind::wall_dummy, x, y, 0, 0, wall_rho(x, y), c.rho0 * dx * dx, iface[near].nx, iface[near].ny);
    });
}

// The domain box when the case gives none: the bounding box of the solids, the water and the
// open boundaries' regions (boundaries/), plus 10 % and a kernel support on every side.
std::array<double, 4> bounding_domain(const Case& c, const Scene& s) {
  double X0 = kInf, Y0 = kInf, X1 = -kInf, Y1 = -kInf;
  for (const auto& p : s.solids) p.extend_bounds(X0, Y0, X1, Y1);
  for (const auto& w : c.water) w.shape.extend_bounds(X0, Y0, X1, Y1);
  for (const auto& b : c.boundaries) {
    const Rect r = rect_of(b);
    Polygon::rectangle(r.x0, r.y0, r.x1, r.y1).extend_bounds(X0, Y0, X1, Y1);
  }
  const double px = 0.1 * (X1 - X0) + s.support, py = 0.1 * (Y1 - Y0) + s.support;
  return {X0 - px, Y0 - py, X1 + px, Y1 + py};
}

// The fluid's lattice points of water region r: inside it, at least dx from every solid
// surface (dx/2 with discretisation.walls_half_inside), and not taken by an earlier region
// (`used`, which they join). Refuses a region that lies outside the domain box, overlaps a
// solid or holds no point.
std::vector<std::array<double, 2>> water_lattice_points(const Case& c, const Scene& s, std::size_t r,
                                                        std::unordered_map<long long, char>& used) {
  const WaterRegion& w = c.water[r];
  const auto [ox, oy] = c.particle_origin();
  const double dx = c.dx;
  const std::string key = fmt::format("water[{}] '{}'", r, w.name);
  const auto fail = [&](const std::string& what) {
    throw CaseError(fmt::format("{}: {}: {}", c.source_path, key, what));
  };
  double x0, y0, x1, y1;
  w.shape.bounds(x0, y0, x1, y1);
  if (x0 < s.domain[0] || y0 < s.domain[1] || x1 > s.domain[2] || y1 > s.domain[3])
    fail(fmt::format("lies outside the domain box [{}, {}, {}, {}]", s.domain[0], s.domain[1], s.domain[2],
                     s.domain[3]));
  const long i0 = static_cast<long>(std::ceil((x0 - ox) / dx - 1e-9)),
             i1 = static_cast<long>(std::floor((x1 - ox) / dx + 1e-9));
  const long j0 = static_cast<long>(std::ceil((y0 - oy) / dx - 1e-9)),
             j1 = static_cast<long>(std::floor((y1 - oy) / dx + 1e-9));
  std::vector<std::array<double, 2>> pts;
  double overlap = 0;
  for (long j = j0; j <= j1; ++j)
    for (long i = i0; i <= i1; ++i) {
      const double x = ox + i * dx, y = oy + j * dx;
      const bool in = w.is_circle ? std::hypot(x - w.cx, y - w.cy) <= w.radius * (1 + 1e-12)
                                  : (w.shape.contains(x, y) || w.shape.distance_to_boundary(x, y) < 1e-9 * dx);
      if (!in || s.outside_strip(x)) continue;
      if (s.inside_solid(x, y, 0.5 * dx)) {
        overlap += dx * dx;
        continue;
      }
      if (s.distance_to_solid(x, y) < (c.walls_half_inside ? 0.5 : 1.0) * dx * (1 - 1e-6)) continue;
      const long long k = lattice_key(i, j);
      if (used.count(k)) continue;
      used[k] = 1;
      pts.push_back({x, y});
    }
  if (overlap > 0.01 * std::abs(w.shape.signed_area()) + 2 * dx * dx)
    fail(fmt::format("overlaps a solid over about {:.4g} m^2; water regions must lie outside solids", overlap));
  if (pts.empty())
    fail(fmt::format("holds no particle at dx = {} m (it must be wider than 2 dx and at least dx from solids)", dx));
  return pts;
}

// The free surface of a water region: its highest lattice point plus dx/2 (each lattice
// particle stands for a cell of height dx, docs/method.md section 8).
double free_surface(const std::vector<std::array<double, 2>>& pts, double dx) {
  double eta = -kInf;
  for (const auto& p : pts) eta = std::max(eta, p[1]);
  eta += 0.5 * dx;
  return eta;
}

// The fluid particles of a water region at its lattice points: the initial pressure
// (hydrostatic below its free surface eta, the strain disc's, or zero) taken to a density by
// the Tait equation, the mass of that density over a cell dx^2, the velocity u0 + G x.
void add_fluid(const Case& c, const TaitEOS& eos, const WaterRegion& w, const std::vector<std::array<double, 2>>& pts,
               double eta, Particles& ps) {
  const double dx = c.dx;
  const double A = -w.velocity_gradient[0];
  for (const auto& p : pts) {
    double pr = 0;
    switch (w.initial_pressure) {
      case InitialPressure::hydrostatic:
        pr = c.rho0 * c.gravity * (eta - p[1]);
        break;
      case InitialPressure::strain_disc: {
        const double r2 = (p[0] - w.cx) * (p[0] - w.cx) + (p[1] - w.cy) * (p[1] - w.cy);
        pr = 0.5 * c.rho0 * A * A * (w.radius * w.radius - r2);
        break;
      }
      case InitialPressure::zero:
        break;
    }
    const double rho = eos.tait_density(pr);
    const auto& G = w.velocity_gradient;
    ps.add(Kind::fluid, p[0], p[1], w.velocity[0] + G[0] * p[0] + G[1] * p[1],
           w.velocity[1] + G[2] * p[0] + G[3] * p[1], rho, rho * dx * dx);
  }
}

}  // namespace

Scene build_scene(const Case& c, const TaitEOS& eos) {
  Scene s;
  s.dx = c.dx;
  s.h = c.h();
  s.support = kernel_support_factor(c.kernel) * s.h;
  for (const auto& sol : c.solids) s.solids.push_back(sol.shape);
  // Domain: given, or the bounding box of everything plus 10 % and a kernel support.
  s.domain = c.domain_auto ? bounding_domain(c, s) : c.domain;
  s.periodic_x = c.periodic_x;
  check_extents(c, s);
  // Fluid: lattice points inside each water region, at least dx (or dx/2) from every solid surface.
  std::unordered_map<long long, char> used;  // the lattice points the fluid took (add_walls)
  for (std::size_t r = 0; r < c.water.size(); ++r) {
    const std::vector<std::array<double, 2>> pts = water_lattice_points(c, s, r, used);
    const double eta = free_surface(pts, c.dx);
    s.water_eta.push_back(eta);
    add_fluid(c, eos, c.water[r], pts, eta, s.particles);
  }
  if (!s.solids.empty()) map_cells(c, eos, s);
  add_walls(c, eos, s, used);
  return s;
}

}  // namespace nappe
