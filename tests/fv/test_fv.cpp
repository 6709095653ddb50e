// Unit tests of the FV side (solver/fv) that need no OpenFOAM: the lattice and its solids,
// the sampling plan, the measurements on cell values, the readers of OpenFOAM's ASCII files
// and the case writer.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "fv/foam_case.hpp"
#include "fv/foam_io.hpp"
#include "fv/grid.hpp"
#include "fv/measure.hpp"
#include "fv/plan.hpp"
#include "fv/results.hpp"
#include "input/case_file.hpp"

namespace fs = std::filesystem;
using namespace nappe;
using namespace nappe::fv;

namespace {

Case weir() { return load_case(std::string(NAPPE_SOURCE_DIR) + "/validation/weir/case.toml"); }

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("nappe_fv_test_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void write(const fs::path& f, const std::string& text) {
  fs::create_directories(f.parent_path());
  std::ofstream(f) << text;
}

}  // namespace

TEST(FvGrid, WeirLatticeFollowsTheGeometry) {
  const Case c = weir();
  const Grid g = make_grid(c, 0.01);
  EXPECT_NEAR(g.x0, -0.1, 1e-12);
  EXPECT_NEAR(g.y0, -0.1, 1e-12);
  EXPECT_EQ(g.nx, 660);
  EXPECT_EQ(g.ny, 210);  // up to the domain top, 2.0 m
  EXPECT_NEAR(g.y1(), 2.0, 1e-9);
  // Plate 2.4 <= x <= 2.43, y <= 0.3: three columns of 30 cells.
  EXPECT_FALSE(g.is_fluid(g.column(2.405), g.row(0.295)));
  EXPECT_FALSE(g.is_fluid(g.column(2.425), g.row(0.005)));
  EXPECT_TRUE(g.is_fluid(g.column(2.405), g.row(0.305)));
  EXPECT_TRUE(g.is_fluid(g.column(2.435), g.row(0.005)));
  EXPECT_TRUE(g.is_fluid(g.column(2.395), g.row(0.005)));
  // Floor and walls are solid.
  EXPECT_FALSE(g.is_fluid(g.column(1.0), g.row(-0.005)));
  EXPECT_FALSE(g.is_fluid(g.column(-0.005), g.row(0.4)));
  // Flume interior (640 x 80 less the plate's 90) and the air above the walls (660 x 120).
  EXPECT_EQ(g.fluid_cells(), std::size_t(640 * 80 - 90 + 660 * 120));
  // Water: the reservoir, 240 x 60 cells.
  EXPECT_EQ(std::count(g.water.begin(), g.water.end(), 1), 240 * 60);
}

TEST(FvGrid, TopOptionAndCoarseCellsKeepThePlate) {
  const Case c = weir();
  const Grid g = make_grid(c, 0.04, 1.0);
  EXPECT_NEAR(g.y1(), 1.0, 1e-9);
  const auto counts = solid_cell_counts(c, g);
  ASSERT_EQ(counts.size(), 2u);
  EXPECT_GT(counts[1], 0u);  // the 3 cm plate still removes cells at 4 cm
}

TEST(FvGrid, SealedPocketsAreLeftOut) {
  // A closed ring: its inside cannot be reached from the top.
  const Case c = parse_case_string(R"(
name = "ring"
[domain]
box = [0.0, 0.0, 1.0, 1.0]
[[solid]]
name = "ring"
polygon = [[0.2, 0.2], [0.8, 0.2], [0.8, 0.8], [0.2, 0.8], [0.2, 0.3], [0.7, 0.3], [0.7, 0.7], [0.3, 0.7], [0.3, 0.3], [0.2, 0.3]]
[[solid]]
name = "floor"
rect = [0.0, 0.0, 1.0, 0.1]
[[water]]
name = "pool"
rect = [0.0, 0.1, 0.15, 0.15]
)",
                                   "ring.toml");
  const Grid g = make_grid(c, 0.05);
  EXPECT_FALSE(g.is_fluid(g.column(0.5), g.row(0.5)));  // inside the ring: sealed
  EXPECT_TRUE(g.is_fluid(g.column(0.9), g.row(0.5)));
}

TEST(FvPlan, WeirColumnsZonesAndTimes) {
  const Case c = weir();
  const Grid g = make_grid(c, 0.02);
  const Plan p = make_plan(c, g, 1.0);
  ASSERT_TRUE(p.has_weir);
  ASSERT_EQ(p.contacts.size(), 2u);  // t_impact (the body holding the reservoir) and t_first_contact
  EXPECT_EQ(p.contacts[0].body, "point");
  EXPECT_EQ(p.contacts[1].body, "any");
  EXPECT_NEAR(p.body_fields_until, 0.5, 1e-12);
  const Column* sec = p.column("section");
  ASSERT_NE(sec, nullptr);
  EXPECT_NEAR(g.xc(sec->i), 2.41, 1e-9);
  EXPECT_NEAR(g.yc(sec->rows.front()), 0.31, 1e-9);    // the first cell above the crest
  EXPECT_NEAR(g.xc(p.column("wall")->i), 0.03, 1e-9);  // 1.5 dx inside the wall at x = 0
  EXPECT_EQ(p.zones.size(), 4u);
  EXPECT_EQ(p.field_times.size(), 7u);  // 0.14 ... 1.0, t_end among them
  EXPECT_NEAR(p.field_times.back(), 1.0, 1e-12);
  EXPECT_TRUE(std::is_sorted(p.field_times.begin(), p.field_times.end()));
}

TEST(FvMeasure, LevelDischargePressure) {
  std::vector<double> y, a, u, p;
  const double dy = 0.01, rho = 1000, g = 9.81;
  for (int k = 0; k < 100; ++k) {
    y.push_back((k + 0.5) * dy);
    a.push_back(y.back() < 0.6 ? 1.0 : 0.0);
    u.push_back(2.0);
    p.push_back(y.back() < 0.6 ? rho * g * (0.6 - y.back()) : 0.0);
  }
  EXPECT_NEAR(level(y, a, dy), 0.6, 1e-12);
  a[60] = 0.5;  // half a cell of water above 0.6
  EXPECT_NEAR(level(y, a, dy), 0.605, 1e-12);
  a[60] = 0.0;
  EXPECT_NEAR(discharge(a, u, dy), 2.0 * 0.6, 1e-12);
  EXPECT_NEAR(pressure_error(y, p, 0.6, 0.0, 0.6, rho, 0.0, g, dy), 0.0, 1e-12);
  for (auto& x : p) x += 0.01 * rho * g * 0.6;  // 1 % offset
  EXPECT_NEAR(pressure_error(y, p, 0.6, 0.0, 0.6, rho, 0.0, g, dy), 0.01, 1e-9);
  EXPECT_TRUE(std::isnan(level(y, std::vector<double>(100, 0.0), dy)));
}

TEST(FvMeasure, ProfileAndContourOfASlab) {
  // An open box (floor only) with a horizontal slab of water 0.3 <= y < 0.5 and a pool below.
  const Case c = parse_case_string(R"(
name = "slab"
[domain]
box = [0.0, 0.0, 1.0, 1.0]
[[solid]]
name = "floor"
rect = [-0.1, -0.1, 1.1, 0.0]
[[water]]
name = "slab"
rect = [0.0, 0.3, 1.0, 0.5]
)",
                                   "slab.toml");
  const Grid g = make_grid(c, 0.1);
  Lattice a(std::size_t(g.nx) * g.ny, NAN);
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i)
      if (g.is_fluid(i, j)) a[g.index(i, j)] = (g.yc(j) > 0.3 && g.yc(j) < 0.5) || g.yc(j) < 0.1 ? 1.0 : 0.0;
  const auto rows = nappe_profile(g, a, 0.0, 1.0);
  ASSERT_EQ(rows.size(), std::size_t(g.nx));
  EXPECT_NEAR(rows[3].y_upper, 0.5, 1e-12);
  EXPECT_NEAR(rows[3].y_lower, 0.3, 1e-12);
  const auto seg = contour(g, a);
  int at_05 = 0;
  for (const auto& s : seg)
    if (std::abs(s[1] - 0.5) < 1e-12 && std::abs(s[3] - 0.5) < 1e-12) ++at_05;
  EXPECT_EQ(at_05, g.nx - 1);  // one segment per pair of columns on the slab's top
  EXPECT_NEAR(water_volume(g, a, 0.0, 1.0), 0.3, 1e-12);
}

TEST(FvFoamIo, FieldsAndSeries) {
  const fs::path d = scratch("io");
  write(d / "0.1/alpha.water",
        foam_header("volScalarField", "alpha.water") +
            "dimensions [0 0 0 0 0 0 0];\ninternalField nonuniform List<scalar>\n3\n(\n0\n0.5\n1\n)\n;\n"
            "boundaryField { walls { type zeroGradient; } }\n");
  write(d / "0.1/U", foam_header("volVectorField", "U") +
                         "dimensions [0 1 -1 0 0 0 0];\ninternalField nonuniform List<vector> 2((1 2 3)(4 5 6));\n"
                         "boundaryField { walls { type noSlip; } top { type fixedValue; value uniform (0 0 0); } }\n");
  write(d / "0/p", foam_header("volScalarField", "p") + "internalField uniform 7;\nboundaryField {}\n");
  EXPECT_EQ(read_internal_field(d / "0.1/alpha.water"), (std::vector<double>{0, 0.5, 1}));
  EXPECT_EQ(read_internal_field(d / "0.1/U"), (std::vector<double>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(read_internal_field(d / "0/p", 2), (std::vector<double>{7, 7}));
  EXPECT_EQ(time_dirs(d).size(), 2u);
  EXPECT_EQ(time_dir(d, 0.1).filename(), "0.1");
  // A restarted function object: the second start overrides what the first wrote later.
  write(d / "postProcessing/columns/0/U", "# Probe 0 (0 0 0)\n# Time\n0.01 (1 0 0)\n0.02 (2 0 0)\n0.03 (9 9 9)\n");
  write(d / "postProcessing/columns/0.02/U", "# Time\n0.03 (3 0 0)\n");
  const Series s = read_series(d, "columns", "U");
  ASSERT_EQ(s.t.size(), 3u);
  EXPECT_DOUBLE_EQ(s.t[2], 0.03);
  EXPECT_DOUBLE_EQ(s.rows[2][0], 3.0);
  EXPECT_DOUBLE_EQ(s.rows[1][0], 2.0);  // the sample at the restart time is kept
}

TEST(FvFoamCase, WritesTheDictionaries) {
  const Case c = weir();
  const Grid g = make_grid(c, 0.05);
  const Plan p = make_plan(c, g, 0.3);
  const fs::path d = scratch("case");
  FoamSettings s;
  s.max_co = 0.4;
  write_case(d, c, g, p, s);
  const auto passes = subset_passes(g);
  ASSERT_EQ(passes.size(), 1u);  // no open boundary: one pass, the fluid cells -> walls
  EXPECT_EQ(passes[0].patch, "walls");
  write_cell_set(d, passes[0]);
  for (const char* f :
       {"system/blockMeshDict", "system/controlDict", "system/fvSchemes", "system/fvSolution", "system/topoSetDict",
        "system/decomposeParDict", "constant/g", "constant/hRef", "constant/transportProperties",
        "constant/turbulenceProperties", "constant/polyMesh/sets/fluid"})
    EXPECT_TRUE(fs::exists(d / f)) << f;
  std::ifstream in(d / "system/controlDict");
  const std::string cd((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(cd.find("maxCo           0.4"), std::string::npos);
  EXPECT_NE(cd.find("type probes"), std::string::npos);
  // The cellSet lists exactly the fluid cells.
  std::ifstream set(d / "constant/polyMesh/sets/fluid");
  std::string line;
  while (std::getline(set, line) && line.find('}') == std::string::npos) {}
  std::size_t n = 0;
  set >> n;
  EXPECT_EQ(n, g.fluid_cells());
}

// write_results on function-object output written here by hand (what OpenFOAM would write
// for a still reservoir 0.5 m deep with u = 1 m/s everywhere): checks the probe order, the
// zone volumes per unit width, the window means and the first-contact time.
TEST(FvResults, MetricsFromSyntheticSamples) {
  Case c = weir();
  c.dx = 0.05;
  c.t_end = 0.2;  // the window (0.1 s) then holds the samples 0.1 ... 0.2
  const Grid g = make_grid(c, c.dx);
  const Plan p = make_plan(c, g, c.t_end);
  const fs::path d = scratch("results"), foam = d / "openfoam";
  FoamSettings s;
  // 0/C: the cell centres, in lattice order.
  std::vector<std::size_t> cells;
  std::string C;
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i)
      if (g.is_fluid(i, j)) {
        cells.push_back(g.index(i, j));
        C += "(" + std::to_string(g.xc(i)) + " " + std::to_string(g.yc(j)) + " 0)\n";
      }
  write(foam / "0/C", foam_header("volVectorField", "C") + "internalField nonuniform List<vector> " +
                          std::to_string(cells.size()) + "\n(\n" + C + ")\n;\n");
  EXPECT_EQ(read_cell_map(foam, g), cells);
  const double eta = 0.5, gr = c.gravity, top = g.y1();
  std::string a, U, P, vd, vr, vc;
  for (int k = 1; k <= 20; ++k) {
    const double t = 0.01 * k;
    a += std::to_string(t);
    U += std::to_string(t);
    P += std::to_string(t);
    for (const auto& col : p.columns)
      for (int j : col.rows) {
        const double y = g.yc(j);
        a += y < eta ? " 1" : " 0";
        U += " (1 0 0)";
        P += " " + std::to_string(y < eta ? s.rho_air * gr * (top - eta) + c.rho0 * gr * (eta - y)
                                          : s.rho_air * gr * (top - y));
      }
    a += "\n";
    U += "\n";
    P += "\n";
    vd += std::to_string(t) + " " + std::to_string(0.2 * t * g.dx) + "\n";
    vr += std::to_string(t) + " " + std::to_string((eta * 2.4) * g.dx) + "\n";
  }
  for (int k = 1; k <= 20; ++k) vc += std::to_string(0.005 * k) + (k >= 10 ? " 1\n" : " 0\n");
  write(foam / "postProcessing/columns/0/alpha.water", "# Time\n" + a);
  write(foam / "postProcessing/columns/0/U", "# Time\n" + U);
  write(foam / "postProcessing/columns/0/p", "# Time\n" + P);
  write(foam / "postProcessing/downstream/0/volFieldValue.dat", "# Time volIntegrate(alpha.water)\n" + vd);
  write(foam / "postProcessing/reservoir/0/volFieldValue.dat", "# Time volIntegrate(alpha.water)\n" + vr);
  write(foam / "postProcessing/contact/0/volFieldValue.dat", "# Time max(alpha.water)\n" + vc);
  write(foam / "postProcessing/contact1/0/volFieldValue.dat", "# Time max(alpha.water)\n" + vc);
  // The body fields: at 0.05 s a drop in the floor band, not joined to the reservoir; at 0.1 s
  // water everywhere (the reservoir's region reaches the band).
  const auto field = [&](const fs::path& f, auto alpha_of) {
    std::string v;
    for (std::size_t k : cells) v += alpha_of(k) ? "1\n" : "0\n";
    write(f, foam_header("volScalarField", "alpha.water") + "internalField nonuniform List<scalar> " +
                 std::to_string(cells.size()) + "\n(\n" + v + ")\n;\n");
  };
  const std::size_t drop = g.index(g.column(3.0), g.row(0.025));
  field(foam / "0.05/alpha.water", [&](std::size_t k) { return g.water[k] || k == drop; });
  field(foam / "0.1/alpha.water", [](std::size_t) { return true; });
  std::string alpha;
  for (std::size_t k : cells) alpha += g.water[k] ? "1\n" : "0\n";
  write(foam / "0.2/alpha.water", foam_header("volScalarField", "alpha.water") +
                                      "internalField nonuniform List<scalar> " + std::to_string(cells.size()) +
                                      "\n(\n" + alpha + ")\n;\n");
  RunInfo info;
  const auto m = write_results(c, g, p, s, cells, foam, d, info);
  EXPECT_NEAR(m.at("h0"), 0.2, 1e-9);
  EXPECT_NEAR(m.at("q"), 0.2, 1e-9);  // four cells of 5 cm from the crest to 0.5 m, u = 1
  EXPECT_NEAR(m.at("q_volume"), 0.2, 1e-4);
  EXPECT_NEAR(m.at("h0_volume"), 0.2, 1e-6);
  EXPECT_NEAR(m.at("reservoir_pressure_error"), 0.0, 1e-6);
  EXPECT_NEAR(m.at("t_first_contact"), 0.05, 1e-12);  // the first alpha >= 0.5 in the band
  EXPECT_NEAR(m.at("t_impact"), 0.1, 1e-12);          // the reservoir's connected region there
  EXPECT_NEAR(m.at("q_error"), 0.2 / m.at("q_rehbock") - 1, 1e-12);
  for (const char* f :
       {"summary.json", "rating.csv", "nappe_profile.csv", "free_surface.csv", "reservoir_pressure.csv"})
    EXPECT_TRUE(fs::exists(d / f)) << f;
}
