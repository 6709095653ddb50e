#include "model/polygon.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace nappe {

Polygon Polygon::rectangle(double x0, double y0, double x1, double y1) {
  Polygon p;
  p.v = {{std::min(x0, x1), std::min(y0, y1)},
         {std::max(x0, x1), std::min(y0, y1)},
         {std::max(x0, x1), std::max(y0, y1)},
         {std::min(x0, x1), std::max(y0, y1)}};
  return p;
}

Polygon Polygon::circle(double cx, double cy, double r, int segments) {
  Polygon p;
  for (int i = 0; i < segments; ++i) {
    const double a = 2.0 * std::numbers::pi * i / segments;
    p.v.push_back({cx + r * std::cos(a), cy + r * std::sin(a)});
  }
  return p;
}

double Polygon::signed_area() const {
  double a = 0;
  for (std::size_t i = 0, n = v.size(); i < n; ++i) {
    const Vec2& p = v[i];
    const Vec2& q = v[(i + 1) % n];
    a += p[0] * q[1] - q[0] * p[1];
  }
  return 0.5 * a;
}

void Polygon::make_counter_clockwise() {
  if (signed_area() < 0) std::reverse(v.begin(), v.end());
}

bool Polygon::contains(double x, double y) const {
  bool in = false;
  for (std::size_t i = 0, n = v.size(), j = n - 1; i < n; j = i++) {
    const double xi = v[i][0], yi = v[i][1], xj = v[j][0], yj = v[j][1];
    if ((yi > y) != (yj > y) && x < (xj - xi) * (y - yi) / (yj - yi) + xi) in = !in;
  }
  return in;
}

double segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const double ex = b[0] - a[0], ey = b[1] - a[1];
  const double len2 = ex * ex + ey * ey;
  double t = len2 > 0 ? ((p[0] - a[0]) * ex + (p[1] - a[1]) * ey) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const double dx = p[0] - (a[0] + t * ex), dy = p[1] - (a[1] + t * ey);
  return std::sqrt(dx * dx + dy * dy);
}

namespace {
double orient(const Vec2& a, const Vec2& b, const Vec2& c) {
  return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}
}  // namespace

bool segments_intersect(const Vec2& p, const Vec2& q, const Vec2& a, const Vec2& b) {
  const double d1 = orient(a, b, p), d2 = orient(a, b, q), d3 = orient(p, q, a), d4 = orient(p, q, b);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

double Polygon::distance_to_boundary(double x, double y) const {
  double d = std::numeric_limits<double>::infinity();
  const Vec2 p{x, y};
  for (std::size_t i = 0, n = v.size(); i < n; ++i) d = std::min(d, segment_distance(p, v[i], v[(i + 1) % n]));
  return d;
}

void Polygon::bounds(double& x0, double& y0, double& x1, double& y1) const {
  x0 = y0 = std::numeric_limits<double>::infinity();
  x1 = y1 = -x0;
  for (const auto& p : v) {
    x0 = std::min(x0, p[0]);
    x1 = std::max(x1, p[0]);
    y0 = std::min(y0, p[1]);
    y1 = std::max(y1, p[1]);
  }
}

void Polygon::extend_bounds(double& x0, double& y0, double& x1, double& y1) const {
  double px0, py0, px1, py1;
  bounds(px0, py0, px1, py1);
  x0 = std::min(x0, px0);
  y0 = std::min(y0, py0);
  x1 = std::max(x1, px1);
  y1 = std::max(y1, py1);
}

}  // namespace nappe
