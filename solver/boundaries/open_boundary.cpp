#include "boundaries/open_boundary.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "io/limits.hpp"
#include "kernels/kernels.hpp"
#include "model/case_error.hpp"

namespace nappe {

std::vector<std::unique_ptr<OpenBoundary>> make_open_boundaries(const Case& c) {
  std::vector<std::unique_ptr<OpenBoundary>> out;
  if (c.boundaries.size() > 254)
    throw CaseError(
        fmt::format("{}: key 'boundary': {} open boundaries, at most 254", c.source_path, c.boundaries.size()));
  for (std::size_t k = 0; k < c.boundaries.size(); ++k)
    out.push_back(type_of(c.boundaries[k]).make(c.boundaries[k], c, static_cast<std::uint8_t>(k + 1)));
  return out;
}

void impose_open_boundaries(const std::vector<std::unique_ptr<OpenBoundary>>& bs, const Particles& ps, Rates& r) {
  if (bs.empty()) return;
  const std::size_t n = ps.size();
  for (std::size_t i = 0; i < n; ++i)
    if (ps.zone[i] != 0) bs[ps.zone[i] - 1]->impose(ps, i, r);
}

const BoundaryType& type_of(const TypedTable& spec) {
  const BoundaryType* t = boundary_types().find(spec.type);
  if (!t) throw std::logic_error("open boundary type not in the registry: " + spec.type);
  return *t;
}

double hydrostatic_density(const TaitEOS& eos, double rho0, double g, double eta, double y) {
  return eos.tait_density(rho0 * g * std::max(0.0, eta - y));
}

namespace {

// A point of region r (on a dx/2 lattice, dx/4 inside its edges) for which inside(x, y) holds.
template <class Inside> bool region_point(const Case& c, const Rect& r, Inside inside, double& at_x, double& at_y) {
  const double d = 0.5 * c.dx;
  for (double y = r.y0 + 0.5 * d; y < r.y1; y += d)
    for (double x = r.x0 + 0.5 * d; x < r.x1; x += d)
      if (inside(x, y)) {
        at_x = x;
        at_y = y;
        return true;
      }
  return false;
}

// Inside one of the polygons by more than dx/4 (a region that only touches it is clear).
bool deep_inside(const Case& c, const Polygon& p, double x, double y) {
  return p.contains(x, y) && p.distance_to_boundary(x, y) > 0.25 * c.dx;
}

bool overlaps_solid(const Case& c, const Rect& r, double& at_x, double& at_y) {
  return region_point(
      c, r,
      [&](double x, double y) {
        for (const auto& s : c.solids)
          if (deep_inside(c, s.shape, x, y)) return true;
        return false;
      },
      at_x, at_y);
}

void check_one(const Case& c, std::size_t k, const BoundaryType& type, const Rect& r, double support) {
  const std::string key = fmt::format("boundary[{}].rect", k);
  const auto fail = [&](const std::string& what) {
    throw CaseError(
        fmt::format("{}: key '{}' ({} '{}'): {}", c.source_path, key, type.name, c.boundaries[k].name, what));
  };
  if (!(r.x1 > r.x0 && r.y1 > r.y0)) fail("needs x1 > x0 and y1 > y0");
  // Sampled at dx/2 below (overlaps, bed): a region no run could fill is refused before that.
  if (const double cells = (r.x1 - r.x0) / c.dx * ((r.y1 - r.y0) / c.dx); !(cells <= limits::kMaxBoundaryCells))
    fail(fmt::format("the region is {:.3g} dx^2; at most {:g} are allowed (a buffer holds a particle per dx^2)", cells,
                     limits::kMaxBoundaryCells));
  if (!c.domain_auto && (r.x0 < c.domain[0] || r.y0 < c.domain[1] || r.x1 > c.domain[2] || r.y1 > c.domain[3]))
    fail(fmt::format("[{}, {}, {}, {}] lies outside the domain box [{}, {}, {}, {}]", r.x0, r.y0, r.x1, r.y1,
                     c.domain[0], c.domain[1], c.domain[2], c.domain[3]));
  if (!type.is_buffer()) return;
  if (r.x1 - r.x0 < support * (1 - 1e-9))
    fail(
        fmt::format("the buffer is {:.4g} m long in x, thinner than the kernel support {:.4g} m: the fluid beside it "
                    "would see a hole; make it at least {:.4g} m",
                    r.x1 - r.x0, support, support));
  double x = 0, y = 0;
  if (overlaps_solid(c, r, x, y))
    fail(
        fmt::format("the buffer overlaps a solid (at ({:.4g}, {:.4g})); it must lie in the fluid's channel, above its "
                    "floor",
                    x, y));
}

}  // namespace

// An inlet's buffer as the fluid meets it (boundaries/inlet.cpp, docs/open_boundaries.md): its
// inlet line x1 and bed y0 on the lattice's lines (else its columns and rows stand off the
// fluid's, a gap or an overlap at the line), a solid under its bed (its particles stand on it),
// and `q` only in discharge mode (in level mode the velocity follows the fluid).
void check_inlet(const Case& c, std::size_t k, const Rect& r) {
  const TypedTable& b = c.boundaries[k];
  const auto fail = [&](const std::string& key, const std::string& what) {
    throw CaseError(fmt::format("{}: key 'boundary[{}].{}' (inlet '{}'): {}", c.source_path, k, key, b.name, what));
  };
  const auto on_lattice = [&](double v, double origin) {
    const double n = (v - origin) / c.dx;
    return std::abs(n - std::round(n)) <= 1e-6 * std::max(1.0, std::abs(n));
  };
  if (!on_lattice(r.x1, c.lattice_origin[0]) || !on_lattice(r.y0, c.lattice_origin[1]))
    fail("rect", fmt::format("its inlet line x1 = {} m and bed y0 = {} m must lie on the lattice (multiples of "
                             "dx = {} m from discretisation.lattice_origin = [{}, {}])",
                             r.x1, r.y0, c.dx, c.lattice_origin[0], c.lattice_origin[1]));
  for (double x = r.x0 + 0.25 * c.dx; x < r.x1; x += 0.5 * c.dx) {
    bool bed = false;
    for (const auto& s : c.solids) bed = bed || s.shape.contains(x, r.y0 - 0.25 * c.dx);
    if (!bed)
      fail("rect",
           fmt::format("no solid under the buffer's bed y0 = {} m at x = {:.4g} m: the buffer must stand on the "
                       "channel's floor (a [[solid]] whose top is y0)",
                       r.y0, x));
  }
  if (b.get_str("mode") == "level" && b.params.count("q"))
    fail("q",
         "is not read in mode = \"level\" (the level is prescribed, the velocity follows the fluid): remove q, or "
         "use mode = \"discharge\"");
}

// The regions together: no two [[boundary]] regions overlap (a particle would belong to two),
// and no [[water]] region covers a buffer (the buffer's particles would stand on the water's).
void check_layout(const Case& c) {
  const auto fail = [&](std::size_t k, const std::string& what) {
    throw CaseError(fmt::format("{}: key 'boundary[{}].rect' ({} '{}'): {}", c.source_path, k, c.boundaries[k].type,
                                c.boundaries[k].name, what));
  };
  const double eps = 1e-9 * c.dx;
  for (std::size_t k = 0; k < c.boundaries.size(); ++k) {
    const Rect a = rect_of(c.boundaries[k]);
    for (std::size_t j = 0; j < k; ++j) {
      const Rect b = rect_of(c.boundaries[j]);
      if (std::min(a.x1, b.x1) - std::max(a.x0, b.x0) > eps && std::min(a.y1, b.y1) - std::max(a.y0, b.y0) > eps)
        fail(k, fmt::format("overlaps boundary[{}] ({} '{}'): open boundary regions may touch but not overlap", j,
                            c.boundaries[j].type, c.boundaries[j].name));
    }
    if (!type_of(c.boundaries[k]).is_buffer()) continue;
    for (std::size_t w = 0; w < c.water.size(); ++w) {
      double x = 0, y = 0;
      if (region_point(
              c, a, [&](double px, double py) { return deep_inside(c, c.water[w].shape, px, py); }, x, y))
        fail(k, fmt::format("water[{}] '{}' covers the buffer (at ({:.4g}, {:.4g})): the buffer fills itself; let the "
                            "water end at its edge",
                            w, c.water[w].name, x, y));
    }
  }
}

void check_open_boundaries(const Case& c) {
  const double support = kernel_support_factor(c.kernel) * c.h();
  double inlet_x = -INFINITY;
  std::string inlet_name;
  if (c.boundaries.size() > 254)
    throw CaseError(
        fmt::format("{}: key 'boundary': {} open boundaries, at most 254", c.source_path, c.boundaries.size()));
  for (std::size_t k = 0; k < c.boundaries.size(); ++k) {
    const BoundaryType* t = &type_of(c.boundaries[k]);
    const Rect r = rect_of(c.boundaries[k]);
    check_one(c, k, *t, r, support);
    t->make(c.boundaries[k], c, static_cast<std::uint8_t>(k + 1));  // the type's own checks of its keys
    if (t->role == BoundaryRole::inlet) check_inlet(c, k, r);
    if (t->role == BoundaryRole::inlet && r.x1 > inlet_x) {
      inlet_x = r.x1;
      inlet_name = c.boundaries[k].name;
    }
  }
  for (std::size_t k = 0; k < c.boundaries.size(); ++k) {
    const Rect r = rect_of(c.boundaries[k]);
    if (type_of(c.boundaries[k]).role == BoundaryRole::outlet && r.x0 < inlet_x)
      throw CaseError(
          fmt::format("{}: key 'boundary[{}].rect' (outlet '{}'): the outlet starts at x = {} m, upstream of "
                      "the inlet '{}' that ends at x = {} m; the flow runs in +x from inlet to outlet",
                      c.source_path, k, c.boundaries[k].name, r.x0, inlet_name, inlet_x));
  }
  check_layout(c);
}

}  // namespace nappe
