#pragma once
// Closed polygons for solids and water regions. Stored counter-clockwise, so that the
// outward normal of edge a->b is (b - a) rotated by -90 degrees.
#include <array>
#include <vector>

namespace nappe {

using Vec2 = std::array<double, 2>;

struct Polygon {
  std::vector<Vec2> v;  // vertices, counter-clockwise, last edge closes to v[0]

  static Polygon rectangle(double x0, double y0, double x1, double y1);
  static Polygon circle(double cx, double cy, double r, int segments);

  double signed_area() const;
  void make_counter_clockwise();
  bool contains(double x, double y) const;  // crossing test (boundary: either way)
  double distance_to_boundary(double x, double y) const;
  // Negative inside, positive outside.
  double signed_distance(double x, double y) const {
    const double d = distance_to_boundary(x, y);
    return contains(x, y) ? -d : d;
  }
  void bounds(double& x0, double& y0, double& x1, double& y1) const;
  // Widens the box [x0, x1] x [y0, y1] to take in this polygon's bounding box.
  void extend_bounds(double& x0, double& y0, double& x1, double& y1) const;
};

// An axis-aligned rectangle, [x0, x1) x [y0, y1).
struct Rect {
  double x0, y0, x1, y1;
  bool contains(double x, double y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
};

// Distance from point p to segment a-b.
double segment_distance(const Vec2& p, const Vec2& a, const Vec2& b);
// Whether segments p-q and a-b cross (proper or touching).
bool segments_intersect(const Vec2& p, const Vec2& q, const Vec2& a, const Vec2& b);

}  // namespace nappe
