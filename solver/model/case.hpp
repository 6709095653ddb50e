#pragma once
// A case, validated and with every default filled in (SI units): the model every room above
// the physics reads. Built from a TOML file by input/case_file; everything downstream reads
// this, never the file.
#include <array>
#include <map>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "key_decl.hpp"
#include "model/outcome_thresholds.hpp"
#include "model/polygon.hpp"
#include "physics/scheme.hpp"

namespace nappe {

struct SolidRegion {
  std::string name;
  Polygon shape;
};

enum class InitialPressure { hydrostatic, zero, strain_disc };

struct WaterRegion {
  std::string name;
  Polygon shape;
  bool is_circle = false;
  double cx = 0, cy = 0, radius = 0;                    // when is_circle
  std::array<double, 2> velocity{0.0, 0.0};             // m/s
  std::array<double, 4> velocity_gradient{0, 0, 0, 0};  // du/dx du/dy dv/dx dv/dy (1/s)
  InitialPressure initial_pressure = InitialPressure::hydrostatic;
};

// A [[probe]] or [[boundary]] table as the case gives it: its type, its name and its keys,
// validated against the keys its type declares (probes/probe_types.hpp,
// boundaries/open_boundary.hpp).
struct TypedTable {
  std::string type, name;
  ParamMap params;    // as the case file gives them, validated against its type's keys
  ParamMap defaults;  // its type's declared defaults (the KeyDecls of key_decl.hpp)
  bool has(const std::string& k) const { return params.count(k) > 0; }
  // A key's value: given, else the declared default; a key with neither is a logic error.
  double get(const std::string& k) const { return std::get<double>(value(k)); }
  std::vector<double> get_vec(const std::string& k) const { return std::get<std::vector<double>>(value(k)); }
  std::string get_str(const std::string& k) const { return std::get<std::string>(value(k)); }
  bool get_bool(const std::string& k) const { return std::get<bool>(value(k)); }
  // For keys whose default depends on the case (the probe's own doc says which).
  double get(const std::string& k, double case_default) const { return has(k) ? get(k) : case_default; }
  std::string get_str(const std::string& k, const std::string& case_default) const {
    return has(k) ? get_str(k) : case_default;
  }

 private:
  const ParamValue& value(const std::string& k) const;
};

// A table's `rect = [x0, y0, x1, y1]` (an open boundary's region).
Rect rect_of(const TypedTable& spec);

// Which set of runs a check belongs to (the report lists them apart):
//   target: the case's own spacing, its figure of merit; evaluated only at the case file's dx
//           or finer (max_dx defaults to that dx);
//   fast:   a loose bound for the coarse fast run, evaluated at any dx (unless min_dx/max_dx);
//   every:  an invariant of every run (nothing lost, nothing inside a wall).
enum class CheckProfile { target, fast, every };
inline constexpr std::string_view kCheckProfileNames[] = {"target", "fast", "every"};

struct CheckSpec {
  std::string metric, unit, label;
  CheckProfile profile = CheckProfile::target;
  bool has_min = false, has_max = false, has_reference = false;
  double min = 0, max = 0, reference = 0, tolerance = 0, rel_tolerance = 0;
  std::vector<std::string> only_wall;  // empty: any wall treatment
  double max_dx = 0;                   // > 0: applies only when dx <= max_dx
  double min_dx = 0;                   // > 0: applies only when dx >= min_dx
  bool gate = true;                    // false: evaluated and reported, but a miss does not fail the run
};

// [steady]: the run stops when these columns of probes.csv (e.g. "weir.h0_gauge") have settled
// by the three rules of run/steady_state.hpp: the means over two consecutive windows agree
// within `tolerance`, the quarter-window means span less than `fluctuation`, and with open
// boundaries the stored fluid changes by less than `storage` of the throughput.
struct SteadySpec {
  std::vector<std::string> metrics;  // empty: the run goes to t_end
  double window = 0.5;               // s
  double tolerance = 0.002;          // relative change of a window mean
  double fluctuation = 0.02;         // span of the quarter-window means over the mean
  double storage = 0.01;             // |dM/dt| over the throughput (open boundaries)
  double min_time = 0.0;             // s: no verdict before this time
};

struct Case {
  std::string name, description;
  std::string source_path;  // the file it was read from
  std::string source_dir;   // its folder (reference data sits beside it)

  // [physics]
  double rho0 = 1000.0, gamma = 7.0, gravity = 9.81, c0 = 0.0, c0_factor = 10.0, u_max = 0.0;
  double nu = 0.0;            // laminar kinematic viscosity (m^2/s), 0: none (physics/laminar_viscosity_morris1997.hpp)
  double body_force_x = 0.0;  // a body force per unit mass along +x beside gravity (m/s^2): drives a channel flow
  // [discretisation]
  double dx = 0.01;
  KernelKind kernel{};     // the first of KernelShapes
  double h_over_dx = 0.0;  // 0: the kernel's default
  // The lattice's origin: a particle's position in the paper's layout; with walls_half_inside a
  // corner of the particles' cells, the particles half a spacing off it (particle_origin()), so
  // that a case drawn on lattice_origin + k dx suits either layout unchanged.
  std::array<double, 2> lattice_origin{0.0, 0.0};
  bool walls_half_inside = false;  // wall layers at dx/2, 3dx/2, ... inside the surface (Adami 2012), not on it
  bool kernel_table = true;
  double neighbour_skin = 0.5;  // in h: neighbour lists reach support + skin (rebuilt when a particle moved skin/2)
  // [scheme] (the registries' defaults; case_file sets them)
  const WallModel* wall = &default_wall_model();
  DensityKind density{};
  const IntegratorModel* integrator = &default_integrator_model();
  double cfl = 0.0;  // 0: the integrator's default
  double delta = 0.1;
  bool diffusion_hydrostatic_correction = false;
  double artificial_viscosity = -1.0;  // < 0: automatic (0.02 with density = none, else 0)
  // [wall]: the keys every wall model declares (walls/wall_model.hpp), as given (defaults filled in)
  WallParams wall_params;
  // [time]
  double t_end = 1.0, output_interval = 0.01, snapshot_interval = 0.0, settle_time = 0.0;
  std::vector<double> snapshot_times;
  // [domain]
  std::array<double, 4> domain{0, 0, 0, 0};  // xmin ymin xmax ymax
  bool domain_auto = true;
  bool periodic_x = false;  // the box's x extent wraps: a particle leaving at xmax enters at xmin
  // [guard]
  double max_density_deviation = 0.3;  // |rho/rho0 - 1| above this stops the run
  // [outcome] (model/outcome_thresholds.hpp: the detectors' stated thresholds; they only observe)
  OutcomeThresholds outcome;

  std::vector<SolidRegion> solids;
  std::vector<WaterRegion> water;
  std::vector<TypedTable> probes;
  std::vector<TypedTable> boundaries;  // [[boundary]]: open boundaries (boundaries/open_boundary.hpp), same key scheme
  std::vector<CheckSpec> checks;
  SteadySpec steady;

  // Derived numbers (filled by resolve()).
  double h() const;
  double effective_cfl() const;
  double effective_alpha() const;
  double water_height() const;  // H: top of water minus lowest water point
  // A point of the particle lattice: lattice_origin, shifted by (dx/2, dx/2) with walls_half_inside.
  std::array<double, 2> particle_origin() const {
    if (!walls_half_inside) return lattice_origin;
    return {lattice_origin[0] + 0.5 * dx, lattice_origin[1] + 0.5 * dx};
  }
  double effective_u_max() const;           // sqrt(2 g H) unless set
  double effective_c0() const;              // c0_factor * u_max unless set
  WallParams resolved_wall_params() const;  // wall_params with each model's "0: ..." defaults resolved
};

}  // namespace nappe
