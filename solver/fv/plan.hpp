#pragma once
// What the FV run samples, derived from the case's probes so that SPH and FV measure the
// same things at the same places:
//   weir_rating  -> probe columns at section_x (cells from the crest up: q = sum alpha u dy),
//                   at gauge_x (level: the alpha = 0.5 crossing) and 1.5 dx inside the wall
//                   at wall_x (p against hydrostatic); cell zones downstream of plate_x and
//                   over the reservoir (their water volume, volIntegrate alpha);
//   first_contact -> a cell zone over the region's band (max alpha every time step); with a
//                   body ("point"/"largest"), also alpha.water every contact_interval up to
//                   `until`, in which the connected alpha >= 0.5 region holding the point (or
//                   the largest) must reach the band;
//   jet_profile  -> the times at which whole fields are written (profile and contour);
//   [steady]     -> the weir columns it watches, and field times every window (the segments
//                   after which the run looks whether the flow is steady).
// Probe types without an FV counterpart are listed in `skipped`.
#include <string>
#include <vector>

#include "fv/grid.hpp"
#include "model/case.hpp"

namespace nappe::fv {

struct Column {
  std::string name;
  int i = 0;              // lattice column
  std::vector<int> rows;  // fluid rows sampled, bottom up
};

struct Zone {
  std::string name;
  double x0, y0, x1, y1;    // cells whose centre lies in [x0, x1) x [y0, y1)
  std::string operation;    // OpenFOAM volFieldValue operation on alpha.water
  bool every_step = false;  // sampled every time step (else every sample interval)
};

struct WeirPlan {
  std::string name;
  double crest = 0, section_x = 0, plate_x = 0, gauge_x = 0, res0 = 0, res1 = 0, window = 0.1;
  double wall_x = 0, floor = 0, q_reference = 0;
  bool has_q_reference = false;
};

struct ContactPlan {
  std::string name, metric, zone;
  std::string body = "any";               // any, point, largest (as the SPH probe)
  double px = 0, py = 0;                  // body = point: a place inside the body
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // the band: cells whose centre lies in [x0, x1] x [y0, y1)
};

struct Plan {
  std::vector<Column> columns;  // probed in this order (their cell centres are the probe points)
  std::vector<Zone> zones;
  bool has_weir = false;
  WeirPlan weir;
  std::vector<ContactPlan> contacts;
  double body_fields_until = 0;       // > 0: alpha.water is written every contact_interval up to this time
  std::vector<double> profile_times;  // jet_profile times
  double profile_x0 = 0, profile_x1 = 0;
  std::vector<double> field_times;   // times at which whole fields are written (sorted, <= t_end)
  std::vector<std::string> skipped;  // probe types with no FV counterpart
  // [steady]: its metrics as weir columns (q_section, h0_gauge, q_volume, h0_volume, q_rehbock);
  // the run goes in segments of one window from 2 windows on, and stops at the first steady one.
  std::vector<std::string> steady_columns;
  const Column* column(const std::string& name) const;
};

// Throws CaseError for a [steady] metric that is not a weir_rating column the FV side samples.
Plan make_plan(const Case& c, const Grid& g, double t_end);

}  // namespace nappe::fv
