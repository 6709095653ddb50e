#pragma once
// Factories of the probe types (one file each), used by make_probe().
#include <array>
#include <memory>

#include "probes/probe.hpp"

namespace nappe {
std::unique_ptr<Probe> make_ellipse_axes(const ProbeSpec&);
std::unique_ptr<Probe> make_hydrostatic(const ProbeSpec&);

// Exact elliptical drop at time t: {A, a, b}.
std::array<double, 3> elliptical_drop_exact(double A0, double R, double t);
}  // namespace nappe
