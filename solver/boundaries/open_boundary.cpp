#include "boundaries/open_boundary.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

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

// A point of the buffer region (on a dx/2 lattice, dx/4 inside its edges) inside a solid.
bool overlaps_solid(const Case& c, const Rect& r, double& at_x, double& at_y) {
  const double d = 0.5 * c.dx;
  for (double y = r.y0 + 0.5 * d; y < r.y1; y += d)
    for (double x = r.x0 + 0.5 * d; x < r.x1; x += d)
      for (const auto& s : c.solids)
        if (s.shape.contains(x, y) && s.shape.distance_to_boundary(x, y) > 0.25 * c.dx) {
          at_x = x;
          at_y = y;
          return true;
        }
  return false;
}

void check_one(const Case& c, std::size_t k, const BoundaryType& type, const Rect& r, double support) {
  const std::string key = fmt::format("boundary[{}].rect", k);
  const auto fail = [&](const std::string& what) {
    throw CaseError(
        fmt::format("{}: key '{}' ({} '{}'): {}", c.source_path, key, type.name, c.boundaries[k].name, what));
  };
  if (!(r.x1 > r.x0 && r.y1 > r.y0)) fail("needs x1 > x0 and y1 > y0");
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
}

}  // namespace nappe
