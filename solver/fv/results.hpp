#pragma once
// From a finished (or stopped) interFoam case to the run folder: the weir metrics with the
// SPH's names and definitions (fv/measure.hpp for the FV side of each), summary.json,
// rating.csv, rehbock_curve.csv, nappe_profile(s).csv, free_surface.csv, reservoir_pressure.csv,
// fv_probes.csv.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "fv/foam_case.hpp"
#include "fv/grid.hpp"
#include "fv/plan.hpp"
#include "model/case.hpp"

namespace nappe::fv {

// Lattice index of each OpenFOAM cell, from the cell centres in <foam_dir>/0/C.
std::vector<std::size_t> read_cell_map(const std::filesystem::path& foam_dir, const Grid& g);

struct RunInfo {
  std::string status = "completed";  // completed | failed | mesh_only
  std::string diagnosis;
  std::size_t cells = 0;
  long steps = 0;
  double wall_seconds = 0, cpu_seconds = 0;
  int np = 1;
  std::string openfoam_version;
};

// Computes the metrics and writes the files; returns the metrics.
std::map<std::string, double> write_results(const Case& c, const Grid& g, const Plan& plan, const FoamSettings& s,
                                            const std::vector<std::size_t>& cells,
                                            const std::filesystem::path& foam_dir, const std::filesystem::path& out_dir,
                                            const RunInfo& info);

}  // namespace nappe::fv
