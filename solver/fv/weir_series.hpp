#pragma once
// The weir's time series on the FV side, from OpenFOAM's function-object output: one sample
// per sample interval (t = 0 from the initial field), with the SPH weir_rating's quantities
// (solver/probes/weir_rating.cpp) and, with open boundaries, the water volume that came in and
// went out up to then (the time integral of the inlet's and outlet's alpha flux, every time
// step). From them: the mass balance, and when the flow became steady by the case's [steady]
// rule (run/steady_state.hpp), which is also how a segmented run knows when to stop.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "fv/foam_case.hpp"
#include "fv/grid.hpp"
#include "fv/plan.hpp"
#include "model/case.hpp"
#include "run/steady_state.hpp"

namespace nappe::fv {

// One weir sample (one line of rating.csv and fv_probes.csv); volumes per unit width (m^2).
struct Sample {
  double t, q, h0, h0v, qr, qv, vol, p_err;
  double vout = 0;       // water that left through the outlet since t = 0
  double vin = 0;        // water that came in through the inlet since t = 0
  double vstored = NAN;  // water in the mesh (open boundaries; NaN without)
};

// The reservoir's pressure column at the last sample.
struct WallColumn {
  std::vector<double> y, p;
  double eta = NAN;
};

// The water volume per unit width through the open boundaries and in the mesh, per time step.
struct Flows {
  std::vector<double> t, in, out, stored;  // in, out: cumulative since t = 0; stored: in the mesh
  bool empty() const { return t.empty(); }
  // `in`, `out`, `stored` at the last step at or before `time` (0 before the first step)
  double at(const std::vector<double>& v, double time) const;
  double out_at(double time) const { return at(out, time); }
};

Flows read_flows(const Grid& g, const std::filesystem::path& foam_dir);

// The samples so far; `wall` (if given) gets the last sample's reservoir column.
std::vector<Sample> weir_samples(const Case& c, const Grid& g, const Plan& plan, const FoamSettings& s,
                                 const std::filesystem::path& foam_dir, const Flows& flows, WallColumn* wall = nullptr);

// [steady] on the samples (run/steady_state.hpp's rules, the stored water from the flows): the
// first time the plan's steady columns settled (NaN if none); last: the readings then, or at
// the last sample.
double weir_steady_time(const Case& c, const Plan& plan, const std::vector<Sample>& samples, SteadyReading& last);

// The mass balance from the first time step to the last: volume_in, volume_out, volume_stored
// (its change) and mass_balance_error = (stored - (in - out)) / (initial + in), as the SPH's.
std::map<std::string, double> mass_balance(const Flows& flows);

}  // namespace nappe::fv
