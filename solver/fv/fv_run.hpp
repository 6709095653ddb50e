#pragma once
// `nappe fv`: the case's scene in OpenFOAM's interFoam (VOF), measured like the SPH run.
// Pipeline in the run folder's openfoam/ subfolder:
//   blockMesh -> [subsetMesh: drop a sink's or outlet's cells; exposed faces -> patch outlet]
//   -> subsetMesh (drop the solid cells; exposed faces -> patch walls) -> checkMesh
//   -> topoSet (measurement zones) -> postProcess writeCellCentres (maps OpenFOAM's cells to
//   the lattice) -> initial fields -> [decomposePar] -> interFoam, in segments that end at
//   each time whose whole field is needed (snapshots, profiles, t_end) and, with [steady],
//   every window, stopping at the first steady one -> [reconstructPar]
// then the run folder gets summary.json (the SPH's weir metric names, plus the cost: cells,
// steps, wall and CPU seconds), rating.csv, rehbock_curve.csv, nappe_profile(s).csv, free_surface.csv
// (the alpha = 0.5 contour at each field time), reservoir_pressure.csv and fv_probes.csv.
#include <cmath>
#include <optional>
#include <string>

#include "model/case.hpp"

namespace nappe::fv {

struct FvOptions {
  std::string out_dir;  // run folder
  int np = 1;           // MPI ranks (decomposePar + mpirun) ; 1: serial
  double max_co = 0.5, max_alpha_co = 0.5;
  double top = NAN;        // top of the mesh (the atmosphere patch); NaN: the domain top
  bool mesh_only = false;  // stop after checkMesh and the initial fields
  bool progress = true;
  bool force = false;  // a folder of another run (SPH or FV): its files moved aside, not refused
};

// Exit codes beyond ExitCode's: OpenFOAM not installed (2, like bad input), or, with the
// caller's --skip-missing, ctest's skip code.
constexpr int kFoamMissing = 2;
constexpr int kFoamFailed = 4;  // an OpenFOAM tool failed (its log is named)
constexpr int kSkip = 77;

// How to run OpenFOAM's tools from /bin/sh: a prefix that sets up its environment ("" when
// the environment is already set), or nullopt when OpenFOAM is not installed. Looks at
// $NAPPE_OPENFOAM_BASHRC, an already-sourced environment, Debian's package (tools in
// /usr/bin, project files in /usr/share/openfoam) and OpenCFD's packages in /usr/lib/openfoam.
std::optional<std::string> find_openfoam();

// What to say when it is missing.
std::string openfoam_install_hint();

// Runs the case (c.dx and c.t_end already overridden); returns an exit code.
int run_fv(const Case& c, const FvOptions& opt);

}  // namespace nappe::fv
