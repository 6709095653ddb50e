#pragma once
// A run whose fluid mostly left the domain (a scene without side walls, a domain box too
// small) has measured little of what its case is about: its summary.json ("warnings") and
// its printed table say so. Half of the initial fluid particles is the threshold: a weir or
// a dam break that spills a few particles over an edge is not flagged; a column of water
// that spreads off a floor without walls is. The same threshold, on mass, for fluid that open
// boundaries took out.
#include <cstddef>
#include <string>

#include <fmt/format.h>

namespace nappe {

inline constexpr double kFluidLossWarning = 0.5;  // fraction of the initial fluid particles

// The warning, or "" when less than kFluidLossWarning of the fluid was lost.
inline std::string fluid_loss_warning(long lost, std::size_t fluid0) {
  if (fluid0 == 0 || double(lost) < kFluidLossWarning * double(fluid0)) return "";
  return fmt::format("{} of the {} fluid particles ({:.1f} %) left the domain: the results describe what is left", lost,
                     fluid0, 100.0 * double(lost) / double(fluid0));
}

// An open domain whose outlets and sinks took the water out (a sink over the whole pool):
// the warning when the domain's fluid (outside the buffers) ends with less than
// kFluidLossWarning of its initial mass, else "". Masses in kg per metre of width.
inline std::string drained_warning(double mass0, double mass_now, double mass_out) {
  if (!(mass0 > 0) || !(mass_out > 0) || !(mass_now < kFluidLossWarning * mass0)) return "";
  return fmt::format(
      "the open boundaries took the water out: the domain holds {:.1f} % of its initial fluid mass "
      "({:.4g} of {:.4g} kg/m, {:.4g} kg/m out through outlets and sinks): the results describe what is "
      "left",
      100.0 * mass_now / mass0, mass_now, mass0, mass_out);
}

}  // namespace nappe
