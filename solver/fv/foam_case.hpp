#pragma once
// Writes the OpenFOAM (v1912, interFoam) case for a nappe case: the blockMesh box, the cellSets
// of the cells to keep (subsetMesh removes the rest: the solids, exposed faces become the
// patch `walls`; a sink's or outlet's cells, exposed faces become the patch `outlet`), with an
// inlet the patch `inlet` on the box's left face, topoSet's cell zones, laminar two-phase properties (water rho0, air 1
// kg/m3, no surface tension: the SPH has none), gravity, adaptive time stepping (maxCo, maxAlphaCo), the sampling
// function objects, and, once the mesh exists, the initial fields.
#include <filesystem>
#include <string>
#include <vector>

#include "fv/grid.hpp"
#include "fv/plan.hpp"
#include "model/case.hpp"

namespace nappe::fv {

struct FoamSettings {
  double max_co = 0.5, max_alpha_co = 0.5;
  double max_dt = 0.01;             // s, cap on the adaptive step
  double sample_interval = 0.01;    // s, probes and volumes (the case's output_interval)
  double contact_interval = 0.005;  // s, alpha.water for a first_contact probe's connected body
  double rho_air = 1.0, nu_water = 1e-6, nu_air = 1.48e-5;
  int np = 1;  // subdomains (decomposePar, slices in x)
};

// system/ (blockMeshDict, fvSchemes, fvSolution, topoSetDict, decomposeParDict, controlDict
// for the first segment), constant/ (g, hRef, transportProperties, turbulenceProperties).
void write_case(const std::filesystem::path& dir, const Case& c, const Grid& g, const Plan& plan,
                const FoamSettings& s);

// The subsetMesh passes that cut the block down to the lattice's fluid cells. Without outflow
// cells, one: keep the fluid cells, their exposed faces become the patch walls. With them, two:
// first every cell but the outflow cells (exposed faces -> outlet), then the fluid cells
// (-> walls). A pass's labels are in the numbering it sees: blockMesh's (i fastest, then j),
// then the kept cells in their order (subsetMesh keeps it; read_cell_map checks the result
// cell by cell).
struct SubsetPass {
  std::string set, patch;
  std::vector<std::size_t> cells;
};
std::vector<SubsetPass> subset_passes(const Grid& g);

// constant/polyMesh/sets/<pass.set>. Written after blockMesh (which empties
// constant/polyMesh) and before its subsetMesh.
void write_cell_set(const std::filesystem::path& dir, const SubsetPass& pass);

// controlDict for one segment of the run: from the latest time to `end`, writing the fields
// exactly at `end` (adjustableRunTime with writeInterval = end - start).
void write_control_dict(const std::filesystem::path& dir, const Grid& g, const Plan& plan, const FoamSettings& s,
                        double start, double end);

// 0/alpha.water, 0/U, 0/p_rgh. `cells[k]` is the lattice index of OpenFOAM cell k.
// With open boundaries, their patches' conditions too (foam_case.cpp).
void write_initial_fields(const std::filesystem::path& dir, const Case& c, const Grid& g,
                          const std::vector<std::size_t>& cells);

// The standard FoamFile header.
std::string foam_header(const std::string& cls, const std::string& object, const std::string& location = "");

}  // namespace nappe::fv
