// Kernel normalisation (docs/method.md sections 3 and 8, "Kernel normalisation"): for every kernel
//   * int W dA = 1, by GSL adaptive quadrature of the radial integral 2 pi int_0^{kh} r W dr;
//   * int grad W dA = 0 (2D nested quadrature of dW/dx over the disc) and the gradient moment
//     int (x' - x) (x) grad_x W dA' = I (radially: -pi int r^2 W'(r) dr = 1);
//   * W >= 0 inside the support and W = 0 (with a zero gradient) beyond k h;
//   * lattice sums at the kernel's default h on a square lattice of spacing D:
//     sum_j D^2 W_ij ~ 1 and sum_j D^2 (x_j - x_i) (x) grad_i W_ij ~ I;
//   * grad_factor and dw_dr agree with a central finite difference of w;
//   * the tabulated forms (w_fast, grad_factor_fast and -r grad_factor_fast: the pair loop's) agree
//     with the exact ones to 1e-6 of the peak below the last table interval (the Gaussian;
//     Wendland C2 and the cubic spline, not smooth in q^2 at 0, to 1e-2 in F), and are exactly 0
//     beyond the support (the neighbour lists reach past it).
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <numbers>
#include <string>
#include <type_traits>

#include "kernels/kernels.hpp"
#include "physics/scheme.hpp"

namespace {

using namespace nappe;
constexpr double kPi = std::numbers::pi;

// Adaptive quadrature (QAGS) of fn over [a, b]; asserts GSL converged.
double integrate(const std::function<double(double)>& fn, double a, double b, double epsabs = 1e-13) {
  struct Thunk {
    static double call(double x, void* p) { return (*static_cast<const std::function<double(double)>*>(p))(x); }
  };
  gsl_function F{&Thunk::call, const_cast<std::function<double(double)>*>(&fn)};
  gsl_integration_workspace* ws = gsl_integration_workspace_alloc(1000);
  double result = 0.0, abserr = 0.0;
  gsl_set_error_handler_off();
  const int status = gsl_integration_qags(&F, a, b, epsabs, 1e-12, 1000, ws, &result, &abserr);
  gsl_integration_workspace_free(ws);
  // GSL_SUCCESS means its error estimate is within max(epsabs, 1e-12 |result|).
  EXPECT_EQ(status, GSL_SUCCESS) << gsl_strerror(status) << ", error estimate " << abserr;
  return result;
}

template <class Shape> class KernelTest : public ::testing::Test {};
// Every kernel of the family's list (kernels.hpp KernelShapes): a new kernel is tested here
// without an edit.
template <class List> struct AsTestTypes;
template <class... Ts> struct AsTestTypes<std::tuple<Ts...>> { using type = ::testing::Types<Ts...>; };
using Shapes = AsTestTypes<KernelShapes>::type;
struct ShapeNames {
  template <class T> static std::string GetName(int) { return std::string(T::name); }
};
TYPED_TEST_SUITE(KernelTest, Shapes, ShapeNames);

std::string sci(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3e", v);
  return b;
}

// A smoothing length that is not 1, so that h-scaling errors show.
constexpr double kH = 0.037;

TYPED_TEST(KernelTest, IntegralOfWIsOne) {
  const Kernel<TypeParam> k(kH);
  EXPECT_DOUBLE_EQ(k.support, TypeParam::k * kH);
  const double I = integrate([&](double r) { return 2.0 * kPi * r * k.w(r); }, 0.0, k.support);
  this->RecordProperty("int_W_minus_1", sci(I - 1.0));
  EXPECT_NEAR(I, 1.0, 1e-10);
}

TYPED_TEST(KernelTest, GradientMomentIsIdentity) {
  // int x dW/dx dA = pi int_0^kh r^2 W'(r) dr = -int W dA = -1 (W vanishes at the support edge),
  // i.e. int (x' - x) (x) grad_x W(x - x') dA' = +I, the continuum form of the lattice sum below.
  const Kernel<TypeParam> k(kH);
  const double M = integrate([&](double r) { return kPi * r * r * k.dw_dr(r); }, 0.0, k.support);
  this->RecordProperty("gradient_moment_plus_1", sci(M + 1.0));
  EXPECT_NEAR(M, -1.0, 1e-10);
  // int_0^kh W'(r) dr = W(kh) - W(0) = -W(0): the gradient is the derivative of this W.
  const double D = integrate([&](double r) { return k.dw_dr(r); }, 0.0, k.support, 1e-10 * k.w(0.0));
  EXPECT_NEAR(D / k.w(0.0), -1.0, 1e-10);
}

TYPED_TEST(KernelTest, IntegralOfGradientVanishes) {
  // 2D nested quadrature over the support disc: int dW/dx dA over the whole disc is 0, and over
  // the half disc x > 0 it is -int W(0, y) dy (W = 0 on the rim); scaled by h so both are O(1).
  const Kernel<TypeParam> k(kH);
  const double s = k.support;
  const auto dWdx = [&](double x, double y) { return x * k.grad_factor(x * x + y * y); };
  const auto strip = [&](double y, double x0) {
    const double half = std::sqrt(std::max(0.0, s * s - y * y));
    return integrate([&](double x) { return dWdx(x, y); }, x0 < 0 ? -half : 0.0, half, 1e-12 / (kH * kH));
  };
  const double full = integrate([&](double y) { return strip(y, -1.0); }, -s, s, 1e-12 / kH);
  const double half = integrate([&](double y) { return strip(y, 0.0); }, -s, s, 1e-12 / kH);
  const double line = integrate([&](double y) { return k.w(std::abs(y)); }, -s, s, 1e-12 / kH);
  this->RecordProperty("int_gradW_x", sci(full * kH));
  EXPECT_NEAR(full * kH, 0.0, 1e-10);
  EXPECT_NEAR(half * kH, -line * kH, 1e-10);
  EXPECT_GT(line * kH, 0.1);  // the half-disc check is not trivially 0 = 0
}

TYPED_TEST(KernelTest, NonNegativeInsideZeroOutside) {
  const Kernel<TypeParam> k(kH);
  for (int n = 0; n <= 3000; ++n) {
    const double r = k.support * n / 3000.0;
    ASSERT_GE(k.w(r), 0.0) << "r/h = " << r / kH;
    ASSERT_EQ(k.w(r), k.w_r2(r * r)) << "w and w_r2 disagree at r/h = " << r / kH;
    ASSERT_LE(k.dw_dr(r), 0.0) << "W increases at r/h = " << r / kH;  // monotone profiles
  }
  EXPECT_GT(k.w(0.999 * k.support), 0.0);
  // At r^2 = support2 (the pair loop's cut-off, r2 >= support2 skips the pair) W is already 0.
  EXPECT_EQ(k.w_r2(k.support2), 0.0);
  EXPECT_EQ(k.w(k.support), 0.0);
  for (double f : {1.0 + 1e-12, 1.001, 1.5, 3.0, 100.0}) {
    const double r = f * k.support;
    EXPECT_EQ(k.w(r), 0.0) << "W beyond the support at r = " << f << " kh";
    EXPECT_EQ(k.w_r2(r * r), 0.0);
    EXPECT_EQ(k.grad_factor(r * r), 0.0);
  }
  // W(0) = sigma / h^2 f(0): the peak is where the normalisation says.
  EXPECT_NEAR(k.w(0.0), TypeParam::sigma() * TypeParam::f(0.0) / (kH * kH), 1e-12 * k.w(0.0));
}

TYPED_TEST(KernelTest, TabulatedFormsMatchTheExactOnesAndVanishOutside) {
  const Kernel<TypeParam> k(kH);
  const double w0 = std::abs(k.w(0.0)), g0 = std::abs(k.grad_factor(1e-6 * k.support2));
  double g_peak = 0.0;  // the largest |dW/dr| (the gradient of W at 0 is 0)
  for (int n = 1; n < 4000; ++n) g_peak = std::max(g_peak, std::abs(k.dw_dr(k.support * n / 4000.0)));
  const double last = k.support2 * (1.0 - 1.0 / ShapeTable<TypeParam>::N);  // start of the last interval
  double ew = 0, eg = 0, ed = 0;
  for (int n = 0; n < 20000; ++n) {
    const double r2 = last * n / 20000.0;
    ew = std::max(ew, std::abs(k.w_fast(r2) - k.w_r2(r2)) / w0);
    eg = std::max(eg, std::abs(k.grad_factor_fast(r2) - k.grad_factor(r2)) / g0);
    ed = std::max(ed, std::abs(-std::sqrt(r2) * k.grad_factor_fast(r2) - (-k.dw_dr(std::sqrt(r2)))) / g_peak);
  }
  // The tables are linear in q^2: the Gaussian is smooth in q^2 and meets 1e-6; Wendland C2 and
  // the cubic spline go as q (= sqrt(q^2)) near 0, where F is off by up to 0.8 % (Wendland)
  // and 0.4 % (cubic) of its value at 0 and -dW/dr by up to 5e-4 / 1.6e-4 of its peak (measured).
  const bool smooth_in_q2 = std::is_same_v<TypeParam, ModifiedGaussian>;
  std::cout << TypeParam::name << ": table error |W| " << sci(ew) << " of W(0), |F| " << sci(eg) << " of F(0), |dW/dr| "
            << sci(ed) << " of its peak\n";
  EXPECT_LT(ew, smooth_in_q2 ? 1e-6 : 5e-6) << "w_fast";
  EXPECT_LT(eg, smooth_in_q2 ? 1e-6 : 1e-2) << "grad_factor_fast";
  EXPECT_LT(ed, smooth_in_q2 ? 1e-6 : 1e-3) << "-dW/dr as the pair loop forms it, -r grad_factor_fast";
  // In the last interval the tables fall to 0 at the support: never beyond the exact magnitude
  // there, plus the interpolation error.
  for (int n = 0; n <= 100; ++n) {
    const double r2 = last + (k.support2 - last) * n / 100.0;
    EXPECT_LE(std::abs(k.grad_factor_fast(r2)), std::abs(k.grad_factor(last)) * (1 + 1e-9)) << n;
  }
  for (double f : {1.0 + 1e-12, 1.1, 1.5, 4.0, 1e3}) {
    const double r2 = f * f * k.support2;
    EXPECT_EQ(k.w_fast(r2), 0.0) << f;
    EXPECT_EQ(k.grad_factor_fast(r2), 0.0) << f;
  }
}

TYPED_TEST(KernelTest, GradientMatchesFiniteDifference) {
  const Kernel<TypeParam> k(kH);
  const double e = 1e-6 * kH;
  double worst = 0.0;
  for (int n = 1; n < 400; ++n) {
    const double r = k.support * n / 400.0;
    if (std::abs(r - kH) < 2 * e || std::abs(r - k.support) < 2 * e) continue;  // spline knots
    const double fd = (k.w(r + e) - k.w(r - e)) / (2 * e);
    const double scale = std::abs(k.dw_dr(0.5 * kH)) + 1.0 / kH;
    worst = std::max(worst, std::abs(k.dw_dr(r) - fd) / scale);
    // grad_i W_ij = x_ij grad_factor(r^2): check the 2D components at an oblique direction.
    const double x = r * 0.6, y = -r * 0.8;
    const double fdx = (k.w(std::hypot(x + e, y)) - k.w(std::hypot(x - e, y))) / (2 * e);
    const double fdy = (k.w(std::hypot(x, y + e)) - k.w(std::hypot(x, y - e))) / (2 * e);
    worst = std::max(worst, std::abs(x * k.grad_factor(r * r) - fdx) / scale);
    worst = std::max(worst, std::abs(y * k.grad_factor(r * r) - fdy) / scale);
  }
  // Measured: 1.5e-10 .. 3.5e-10 relative (round-off eps W / e of the difference; truncation ~1e-12).
  this->RecordProperty("fd_worst_relative", sci(worst));
  EXPECT_LT(worst, 1e-7);
}

// Lattice sums at (x0, y0) (in units of D) on the square lattice {(i D, j D)}.
struct LatticeSums {
  double w;
  std::array<double, 4> m;
};  // m = (xx, xy, yx, yy)
template <class Shape> LatticeSums lattice_sums(double D, double x0, double y0) {
  const Kernel<Shape> k(Shape::default_h_over_dx * D);
  const int n = static_cast<int>(std::ceil(k.support / D)) + 2;
  LatticeSums s{0.0, {0, 0, 0, 0}};
  const double xi = x0 * D, yi = y0 * D;
  for (int a = -n; a <= n; ++a)
    for (int b = -n; b <= n; ++b) {
      const double xj = a * D, yj = b * D;
      const double dx = xi - xj, dy = yi - yj, r2 = dx * dx + dy * dy;  // x_ij
      if (r2 >= k.support2) continue;
      const double F = k.grad_factor(r2);
      s.w += D * D * k.w_r2(r2);
      // (x_j - x_i) (x) grad_i W_ij = -x_ij (x) x_ij F
      s.m[0] += D * D * (-dx) * dx * F;
      s.m[1] += D * D * (-dx) * dy * F;
      s.m[2] += D * D * (-dy) * dx * F;
      s.m[3] += D * D * (-dy) * dy * F;
    }
  return s;
}

// Residuals measured (printed by the test) at a lattice node, at (0.31, 0.17) D, at the cell
// centre (0.5, 0.5) D; identical for D = 1 and D = 0.01 (the sums are scale free):
//   modified_gaussian (h = D):    |sum W - 1| 1.8e-4, 2.2e-5, 2.5e-4;  |M - I| 3.3e-3, 1.3e-3, 2.9e-3
//   wendland_c2 (h = 1.5 D):      |sum W - 1| 5.1e-3, 9.4e-6, 3.1e-3;  |M - I| 2.6e-3, 2.3e-3, 9.3e-4
//   cubic_spline (h = 1.5 D):     |sum W - 1| 3.4e-3, 2.5e-4, 3.8e-3;  |M - I| 6.7e-3, 1.5e-3, 1.0e-2
// For the Gaussian at h = D this is the aliasing Poisson summation predicts: 4 exp(-pi^2) = 2.1e-4
// for sum W, and (2 pi^2 - 1) times that order for the moment. Tolerances: about 2x the worst.
template <class Shape> struct LatticeTol;
template <> struct LatticeTol<ModifiedGaussian> { static constexpr double w = 5e-4, m = 6e-3; };
template <> struct LatticeTol<WendlandC2> { static constexpr double w = 1e-2, m = 5e-3; };
template <> struct LatticeTol<CubicSpline> { static constexpr double w = 7.5e-3, m = 2e-2; };

TYPED_TEST(KernelTest, LatticeSumsAtDefaultH) {
  for (double D : {1.0, 0.01}) {
    for (auto [x0, y0] : {std::pair{0.0, 0.0}, std::pair{0.31, 0.17}, std::pair{0.5, 0.5}}) {
      const LatticeSums s = lattice_sums<TypeParam>(D, x0, y0);
      const double rw = std::abs(s.w - 1.0);
      const double rm = std::max({std::abs(s.m[0] - 1.0), std::abs(s.m[3] - 1.0), std::abs(s.m[1]), std::abs(s.m[2])});
      std::cout << TypeParam::name << " D=" << D << " at (" << x0 << "," << y0 << ") D: |sum W - 1| = " << rw
                << ", |M - I|_max = " << rm << "\n";
      EXPECT_LT(rw, LatticeTol<TypeParam>::w) << "sum_j D^2 W_ij = " << s.w;
      EXPECT_LT(rm, LatticeTol<TypeParam>::m)
          << "M = [" << s.m[0] << " " << s.m[1] << "; " << s.m[2] << " " << s.m[3] << "]";
      // The tensor is symmetric and, on a square lattice, isotropic: M_xx = M_yy at the node.
      EXPECT_NEAR(s.m[1], s.m[2], 1e-12);
      if (x0 == 0.0 && y0 == 0.0) {
        EXPECT_NEAR(s.m[0], s.m[3], 1e-12);
        EXPECT_NEAR(s.m[1], 0.0, 1e-12);
        this->RecordProperty("lattice_sumW_residual", sci(rw));
        this->RecordProperty("lattice_moment_residual", sci(rm));
      }
    }
  }
}

TEST(KernelDispatch, WithKernelPicksTheNamedShape) {
  for (std::size_t k = 0; k < kKernelNames.size(); ++k) {
    const KernelKind kind{k};
    const double h = 0.02;
    const double support = with_kernel(kind, h, [](const auto& kern) { return kern.support; });
    EXPECT_DOUBLE_EQ(support, kernel_support_factor(kind) * h);
    const std::string_view name =
        with_kernel(kind, h, [](const auto& kern) { return std::decay_t<decltype(kern)>::shape::name; });
    EXPECT_EQ(name, name_of(kind));
  }
}

}  // namespace
