// The OpenFOAM case files (foam_case.hpp). Dictionaries follow interFoam's laminar damBreak
// tutorial of OpenFOAM v1912 (PIMPLE, 3 pressure correctors, MULES with 2 alpha correctors,
// vanLeer for alpha), with this case's box, phases, gravity and sampling.
#include "fv/foam_case.hpp"
#include "io/checked_file.hpp"

#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

namespace fs = std::filesystem;

namespace nappe::fv {

namespace {

void put(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  write_file(file.string(), text);
}

std::string dict(const std::string& object, const std::string& body, const std::string& location = "system") {
  return foam_header("dictionary", object, location) + body;
}

// The block's walls, and with open boundaries its inlet (the left face) and outlet (no face
// yet: subsetMesh's first pass gives it the faces towards the outflow cells).
std::string wall_patches(const Grid& g) {
  std::string p =
      fmt::format("    walls        {{ type wall;  faces ( {}(2 6 5 1) (1 5 4 0) ); }}\n", g.inlet ? "" : "(0 4 7 3) ");
  if (g.inlet) p += "    inlet        { type patch; faces ( (0 4 7 3) ); }\n";
  if (g.has_outlet()) p += "    outlet       { type patch; faces ( ); }\n";
  return p;
}

std::string block_mesh(const Grid& g) {
  const double z = 0.5 * g.dx, x1 = g.x1(), y1 = g.y1();
  return dict("blockMeshDict", fmt::format(R"(convertToMeters 1;

vertices
(
    ({0:.17g} {1:.17g} {4:.17g}) ({2:.17g} {1:.17g} {4:.17g}) ({2:.17g} {3:.17g} {4:.17g}) ({0:.17g} {3:.17g} {4:.17g})
    ({0:.17g} {1:.17g} {5:.17g}) ({2:.17g} {1:.17g} {5:.17g}) ({2:.17g} {3:.17g} {5:.17g}) ({0:.17g} {3:.17g} {5:.17g})
);

// One block: cell (i, j) is cell number i + nx j.
blocks ( hex (0 1 2 3 4 5 6 7) ({6} {7} 1) simpleGrading (1 1 1) );

edges ();

boundary
(
{8}    atmosphere   {{ type patch; faces ( (3 7 6 2) ); }}
    frontAndBack {{ type empty; faces ( (0 3 2 1) (4 5 6 7) ); }}
);

mergePatchPairs ();
)",
                                           g.x0, g.y0, x1, y1, -z, z, g.nx, g.ny, wall_patches(g)));
}

const char* kSchemes = R"(ddtSchemes      { default Euler; }
gradSchemes     { default Gauss linear; }
divSchemes
{
    div(rhoPhi,U)   Gauss linearUpwind grad(U);
    div(phi,alpha)  Gauss vanLeer;
    div(phirb,alpha) Gauss linear;
    div(((rho*nuEff)*dev2(T(grad(U))))) Gauss linear;
}
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes   { default corrected; }
)";

const char* kSolution = R"(solvers
{
    "alpha.water.*"
    {
        nAlphaCorr      2;
        nAlphaSubCycles 1;
        cAlpha          1;
        MULESCorr       yes;
        nLimiterIter    3;
        solver          smoothSolver;
        smoother        symGaussSeidel;
        tolerance       1e-8;
        relTol          0;
    }
    "pcorr.*"    { solver PCG; preconditioner DIC; tolerance 1e-5; relTol 0; }
    p_rgh        { solver GAMG; smoother DIC; tolerance 1e-7; relTol 0.05; }
    p_rghFinal   { $p_rgh; relTol 0; }
    "U.*"        { solver smoothSolver; smoother symGaussSeidel; tolerance 1e-6; relTol 0; }
}

PIMPLE
{
    momentumPredictor no;
    nOuterCorrectors 1;
    nCorrectors     3;
    nNonOrthogonalCorrectors 0;
}

relaxationFactors { equations { ".*" 1; } }
)";

std::string topo_set(const Plan& plan) {
  std::string body = "actions\n(\n";
  for (const auto& z : plan.zones)
    body += fmt::format(
        "    {{ name {0}; type cellSet; action new; source boxToCell; sourceInfo {{ box ({1:.17g} {2:.17g} -1) "
        "({3:.17g} {4:.17g} 1); }} }}\n"
        "    {{ name {0}; type cellZoneSet; action new; source setToCellZone; sourceInfo {{ set {0}; }} }}\n",
        z.name, z.x0, z.y0, z.x1, z.y1);
  return dict("topoSetDict", body + ");\n");
}

std::string functions(const Grid& g, const Plan& plan, const FoamSettings& s) {
  std::string f = "functions\n{\n";
  if (!plan.columns.empty()) {
    f += fmt::format(
        "    columns\n    {{\n        type probes; libs (\"libsampling.so\");\n"
        "        writeControl adjustableRunTime; writeInterval {:.17g};\n"
        "        fixedLocations true; interpolationScheme cell;\n        fields (alpha.water U p);\n"
        "        probeLocations\n        (\n",
        s.sample_interval);
    for (const auto& c : plan.columns)
      for (int j : c.rows) f += fmt::format("            ({:.17g} {:.17g} 0)\n", g.xc(c.i), g.yc(j));
    f += "        );\n    }\n";
  }
  for (const auto& z : plan.zones)
    f += fmt::format(
        "    {0}\n    {{\n        type volFieldValue; libs (\"libfieldFunctionObjects.so\");\n"
        "        {1}\n        writeFields false; log false;\n"
        "        regionType cellZone; name {0}; operation {2}; fields (alpha.water);\n    }}\n",
        z.name,
        z.every_step ? "writeControl timeStep; writeInterval 1;"
                     : fmt::format("writeControl adjustableRunTime; writeInterval {:.17g};", s.sample_interval),
        z.operation);
  for (const auto& [patch, used] : {std::pair{"inlet", g.inlet}, std::pair{"outlet", g.has_outlet()}})
    if (used)  // the water's volume flux through the patch, every time step (the mass balance)
      f += fmt::format(
          "    {0}Flux\n    {{\n        type surfaceFieldValue; libs (\"libfieldFunctionObjects.so\");\n"
          "        writeControl timeStep; writeInterval 1; writeFields false; log false;\n"
          "        regionType patch; name {0}; operation sum; fields (alphaPhi0.water);\n    }}\n",
          patch);
  if (plan.body_fields_until > 0)  // alpha alone, for the connected body of a first_contact probe
    f += fmt::format(
        "    bodyFields\n    {{\n        type writeObjects; libs (\"libutilityFunctionObjects.so\");\n"
        "        objects (alpha.water); writeOption anyWrite;\n"
        "        writeControl adjustableRunTime; writeInterval {:.17g};\n        timeStart 0; timeEnd {:.17g};\n    "
        "}}\n",
        s.contact_interval, plan.body_fields_until + 0.5 * s.contact_interval);
  return f + "}\n";
}

}  // namespace

std::string foam_header(const std::string& cls, const std::string& object, const std::string& location) {
  return fmt::format(
      "/* Written by nappe fv (solver/fv): OpenFOAM v1912, interFoam. */\n"
      "FoamFile\n{{\n    version 2.0;\n    format ascii;\n    class {};\n{}    object {};\n}}\n\n",
      cls, location.empty() ? "" : fmt::format("    location \"{}\";\n", location), object);
}

void write_case(const fs::path& dir, const Case& c, const Grid& g, const Plan& plan, const FoamSettings& s) {
  put(dir / "system/blockMeshDict", block_mesh(g));
  put(dir / "system/fvSchemes", dict("fvSchemes", kSchemes));
  put(dir / "system/fvSolution", dict("fvSolution", kSolution));
  put(dir / "system/topoSetDict", topo_set(plan));
  put(dir / "system/decomposeParDict",
      // Slices along x (the flume is long and low); Debian's scotch decomposition is a stub.
      dict("decomposeParDict", fmt::format("numberOfSubdomains {0};\nmethod simple;\n"
                                           "simpleCoeffs {{ n ({0} 1 1); delta 0.001; }}\n",
                                           std::max(1, s.np))));
  write_control_dict(dir, g, plan, s, 0.0, plan.field_times.empty() ? c.t_end : plan.field_times.front());
  put(dir / "constant/g", foam_header("uniformDimensionedVectorField", "g", "constant") +
                              fmt::format("dimensions [0 1 -2 0 0 0 0];\nvalue (0 {:.17g} 0);\n", -c.gravity));
  // p is gauge pressure from the top of the mesh: p = p_rgh + rho g (hRef - y).
  put(dir / "constant/hRef", foam_header("uniformDimensionedScalarField", "hRef", "constant") +
                                 fmt::format("dimensions [0 1 0 0 0 0 0];\nvalue {:.17g};\n", g.y1()));
  put(dir / "constant/transportProperties",
      dict("transportProperties",
           fmt::format("phases (water air);\n\nwater {{ transportModel Newtonian; nu {:.17g}; rho {:.17g}; }}\n"
                       "air   {{ transportModel Newtonian; nu {:.17g}; rho {:.17g}; }}\n\nsigma 0;\n",
                       s.nu_water, c.rho0, s.nu_air, s.rho_air),
           "constant"));
  put(dir / "constant/turbulenceProperties", dict("turbulenceProperties", "simulationType laminar;\n", "constant"));
}

std::vector<SubsetPass> subset_passes(const Grid& g) {
  std::vector<SubsetPass> passes;
  std::vector<std::size_t> kept;  // lattice index of each cell of the current mesh
  for (std::size_t k = 0; k < g.fluid.size(); ++k) kept.push_back(k);
  const auto pass = [&](const std::string& set, const std::string& patch, auto keep) {
    SubsetPass p{set, patch, {}};
    std::vector<std::size_t> next;
    for (std::size_t label = 0; label < kept.size(); ++label)
      if (keep(kept[label])) {
        p.cells.push_back(label);
        next.push_back(kept[label]);
      }
    passes.push_back(std::move(p));
    kept = std::move(next);
  };
  if (g.has_outlet()) pass("open", "outlet", [&](std::size_t k) { return !g.outflow[k]; });
  pass("fluid", "walls", [&](std::size_t k) { return g.fluid[k] != 0; });
  return passes;
}

void write_cell_set(const fs::path& dir, const SubsetPass& p) {
  std::string set;
  for (std::size_t label : p.cells) set += std::to_string(label) + "\n";
  put(dir / "constant/polyMesh/sets" / p.set,
      foam_header("cellSet", p.set, "constant/polyMesh/sets") + fmt::format("{}\n(\n{})\n", p.cells.size(), set));
}

void write_control_dict(const fs::path& dir, const Grid& g, const Plan& plan, const FoamSettings& s, double start,
                        double end) {
  put(dir / "system/controlDict",
      dict("controlDict", fmt::format(R"(application     interFoam;
startFrom       latestTime;
startTime       0;
stopAt          endTime;
endTime         {0:.17g};
deltaT          {1:.17g};
writeControl    adjustableRunTime;
writeInterval   {2:.17g};
purgeWrite      0;
writeFormat     ascii;
writePrecision  10;
writeCompression off;
timeFormat      general;
timePrecision   10;
runTimeModifiable no;
adjustTimeStep  yes;
maxCo           {3:.17g};
maxAlphaCo      {4:.17g};
maxDeltaT       {5:.17g};

)",
                                      end, std::min(1e-4, s.max_dt), end - start, s.max_co, s.max_alpha_co, s.max_dt) +
                              functions(g, plan, s)));
}

namespace {

// One field's boundaryField: the closed box's patches and, where the mesh has them, the open
// boundaries' (`inlet`, `outlet` entries; empty strings where absent).
std::string boundary_field(const Grid& g, const std::string& walls, const std::string& atmosphere,
                           const std::string& inlet, const std::string& outlet) {
  std::string b = "boundaryField\n{\n    walls        { " + walls + " }\n    atmosphere   { " + atmosphere + " }\n";
  if (g.inlet) b += "    inlet        { " + inlet + " }\n";
  if (g.has_outlet()) b += "    outlet       { " + outlet + " }\n";
  return b + "    frontAndBack { type empty; }\n}\n";
}

}  // namespace

// The open boundaries. The inlet is OpenFOAM's open-channel pair, as its interFoam
// weirOverflow tutorial uses it: a flow rate whose velocity profile follows alpha
// (variableHeightFlowRateInletVelocity) and an alpha that is zero-gradient within [0, 1]
// (variableHeightFlowRate), so the inflow depth follows the level beside it as the SPH inlet's
// does. The outlet, under a free nappe rather than a tailwater: atmospheric pressure
// (prghPressure, p = 0: the nappe falls through it at the atmosphere's pressure), water leaves
// freely and only air may come back in.
void write_initial_fields(const fs::path& dir, const Case& c, const Grid& g, const std::vector<std::size_t>& cells) {
  const TypedTable* in = inlet_of(c);
  const double flow_rate = in ? in->get("q") * g.dx : 0.0;  // m^3/s through the slab dx thick
  std::string alpha;
  alpha.reserve(cells.size() * 2);
  for (std::size_t k : cells) alpha += g.water[k] ? "1\n" : "0\n";
  put(dir / "0/alpha.water",
      foam_header("volScalarField", "alpha.water", "0") +
          fmt::format("dimensions [0 0 0 0 0 0 0];\n\ninternalField nonuniform List<scalar>\n{}\n(\n{});\n\n",
                      cells.size(), alpha) +
          boundary_field(g, "type zeroGradient;", "type inletOutlet; inletValue uniform 0; value uniform 0;",
                         "type variableHeightFlowRate; lowerBound 0; upperBound 1; value uniform 0;",
                         "type inletOutlet; inletValue uniform 0; value uniform 0;"));
  put(dir / "0/U", foam_header("volVectorField", "U", "0") +
                       "dimensions [0 1 -1 0 0 0 0];\n\ninternalField uniform (0 0 0);\n\n" +
                       boundary_field(g, "type noSlip;", "type pressureInletOutletVelocity; value uniform (0 0 0);",
                                      fmt::format("type variableHeightFlowRateInletVelocity; flowRate constant "
                                                  "{:.17g}; alpha alpha.water; value uniform (0 0 0);",
                                                  flow_rate),
                                      "type pressureInletOutletVelocity; value uniform (0 0 0);"));
  put(dir / "0/p_rgh",
      foam_header("volScalarField", "p_rgh", "0") + "dimensions [1 -1 -2 0 0 0 0];\n\ninternalField uniform 0;\n\n" +
          boundary_field(
              g, "type fixedFluxPressure; value uniform 0;", "type totalPressure; p0 uniform 0; value uniform 0;",
              "type fixedFluxPressure; value uniform 0;", "type prghPressure; p uniform 0; value uniform 0;"));
}

}  // namespace nappe::fv
