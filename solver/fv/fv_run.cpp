// `nappe fv` (fv_run.hpp): finds OpenFOAM, writes the case, runs its tools one after the
// other (each with its log in openfoam/log.<tool>), then hands over to fv/results.
#include "fv/fv_run.hpp"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "fv/foam_case.hpp"
#include "fv/grid.hpp"
#include "fv/plan.hpp"
#include "fv/results.hpp"
#include "fv/weir_series.hpp"
#include "input/case_file.hpp"
#include "io/checked_file.hpp"
#include "run/output_lock.hpp"

namespace fs = std::filesystem;

namespace nappe::fv {

namespace {

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char ch : s) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return q + "'";
}

bool on_path(const std::string& tool) {
  const char* path = std::getenv("PATH");
  if (!path) return false;
  std::stringstream ss(path);
  std::string dir;
  while (std::getline(ss, dir, ':'))
    if (!dir.empty() && ::access((fs::path(dir) / tool).c_str(), X_OK) == 0) return true;
  return false;
}

double children_cpu_seconds() {
  rusage ru{};
  getrusage(RUSAGE_CHILDREN, &ru);
  return double(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) + 1e-6 * double(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
}

std::string tail(const fs::path& file, int lines) {
  std::ifstream in(file);
  std::vector<std::string> all;
  for (std::string l; std::getline(in, l);) all.push_back(l);
  std::string out;
  for (std::size_t k = all.size() > std::size_t(lines) ? all.size() - lines : 0; k < all.size(); ++k)
    out += all[k] + "\n";
  return out;
}

// Runs `cmd` (an OpenFOAM tool and its arguments) in `dir` with the environment `env`,
// appending its output to dir/log.<name>. Returns the exit status.
int run_tool(const fs::path& dir, const std::string& env, const std::string& name, const std::string& cmd) {
  const std::string line =
      fmt::format("cd {} && {{ {} {} ; }} >> {} 2>&1 < /dev/null", quote(dir.string()), env, cmd, quote("log." + name));
  const int rc = std::system(("/bin/sh -c " + quote(line)).c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : 128;
}

long count_steps(const fs::path& log) {
  std::ifstream in(log);
  long n = 0;
  for (std::string l; std::getline(in, l);)
    if (l.rfind("Time = ", 0) == 0) ++n;
  return n;
}

std::string foam_version(const std::string& env) {
  FILE* p = ::popen(("/bin/sh -c " + quote(env + " foamVersion 2>/dev/null || true")).c_str(), "r");
  std::string v;
  if (p) {
    char buf[256];
    while (std::fgets(buf, sizeof buf, p)) v += buf;
    ::pclose(p);
  }
  while (!v.empty() && std::isspace(static_cast<unsigned char>(v.back()))) v.pop_back();
  if (v.empty()) {
    // Debian's package has no foamVersion script: the API level is in etc/bashrc.
    std::ifstream in("/usr/share/openfoam/etc/bashrc");
    for (std::string l; std::getline(in, l);)
      if (l.rfind("export WM_PROJECT_VERSION=", 0) == 0) v = l.substr(26);
  }
  return v.empty() ? "(unknown version)" : v;
}

}  // namespace

std::optional<std::string> find_openfoam() {
  // Open MPI refuses root without these (CI runs as root).
  const std::string mpi = "export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;";
  if (const char* rc = std::getenv("NAPPE_OPENFOAM_BASHRC"); rc && *rc)
    return fs::exists(rc) ? std::optional<std::string>(mpi + " . " + quote(rc) + " >/dev/null 2>&1;") : std::nullopt;
  if (on_path("interFoam") && on_path("blockMesh")) {
    if (const char* d = std::getenv("WM_PROJECT_DIR"); d && fs::exists(fs::path(d) / "etc" / "controlDict")) return mpi;
    if (fs::exists("/usr/share/openfoam/etc/controlDict")) return mpi + " export WM_PROJECT_DIR=/usr/share/openfoam;";
  }
  // OpenCFD's own packages: /usr/lib/openfoam/openfoamNNNN/etc/bashrc.
  if (fs::is_directory("/usr/lib/openfoam"))
    for (const auto& e : fs::directory_iterator("/usr/lib/openfoam"))
      if (fs::exists(e.path() / "etc" / "bashrc"))
        return mpi + " . " + quote((e.path() / "etc" / "bashrc").string()) + " >/dev/null 2>&1;";
  return std::nullopt;
}

std::string openfoam_install_hint() {
  return "OpenFOAM (interFoam, blockMesh) was not found. Install Debian's package: `apt-get install -y openfoam` "
         "(v1912 in Debian 12; tools/setup.sh installs it), or set NAPPE_OPENFOAM_BASHRC to an OpenFOAM etc/bashrc.";
}

namespace {

// The OpenFOAM tools of one run: where, with which environment, and how a failure is told.
struct FoamTools {
  const std::string& env;
  fs::path foam;
  bool progress;
  void say(const std::string& msg) const {
    if (progress) std::fprintf(stderr, "nappe fv: %s\n", msg.c_str());
  }
  bool run(const std::string& tool, const std::string& cmd) const { return run_tool(foam, env, tool, cmd) == 0; }
  int fail(const std::string& tool) const {
    std::fprintf(stderr, "nappe: error: fv: %s failed; see %s\n%s", tool.c_str(), (foam / ("log." + tool)).c_str(),
                 tail(foam / ("log." + tool), 15).c_str());
    return kFoamFailed;
  }
};

// The solver's settings from the options and the case's output interval.
FoamSettings foam_settings(const Case& c, const FvOptions& opt) {
  FoamSettings s;
  s.max_co = opt.max_co;
  s.max_alpha_co = opt.max_alpha_co;
  s.np = opt.np;
  s.sample_interval = c.output_interval;
  s.max_dt = std::min(0.01, c.output_interval);
  return s;
}

// What the FV side cannot represent, said before the run: solids thinner than a cell, probes
// without a counterpart.
void warn_unrepresented(const Case& c, const Grid& g, const Plan& plan) {
  const auto counts = solid_cell_counts(c, g);
  for (std::size_t k = 0; k < counts.size(); ++k)
    if (counts[k] == 0)
      std::fprintf(stderr, "nappe fv: warning: solid '%s' is thinner than a cell at dx = %g m and left no cell\n",
                   c.solids[k].name.c_str(), c.dx);
  for (const auto& sk : plan.skipped)
    std::fprintf(stderr, "nappe fv: probe %s has no FV counterpart; skipped\n", sk.c_str());
}

// The mesh (the lattice's fluid cells), its cell map and the initial fields. 0 or an exit code.
int mesh_and_initial_fields(const FoamTools& ft, const Case& c, const Grid& g, const Plan& plan,
                            std::vector<std::size_t>& cells) {
  if (!ft.run("blockMesh", "blockMesh")) return ft.fail("blockMesh");
  for (const auto& pass : subset_passes(g)) {
    write_cell_set(ft.foam, pass);  // after blockMesh, which empties constant/polyMesh
    if (!ft.run("subsetMesh", fmt::format("subsetMesh {} -patch {} -overwrite", pass.set, pass.patch)))
      return ft.fail("subsetMesh");
  }
  if (!ft.run("checkMesh", "checkMesh")) return ft.fail("checkMesh");
  if (!plan.zones.empty() && !ft.run("topoSet", "topoSet")) return ft.fail("topoSet");
  fs::create_directories(ft.foam / "0");
  if (!ft.run("postProcess", "postProcess -func writeCellCentres -time 0")) return ft.fail("postProcess");
  cells = read_cell_map(ft.foam, g);
  write_initial_fields(ft.foam, c, g, cells);
  for (const char* f : {"Cx", "Cy", "Cz"}) fs::remove(ft.foam / "0" / f);
  return 0;
}

// Whether the weir's samples so far are steady by the case's [steady] rule (never without one).
bool steady_by(const Case& c, const Grid& g, const Plan& plan, const FoamSettings& s, const fs::path& foam) {
  if (plan.steady_columns.empty()) return false;
  SteadyReading reading;
  return std::isfinite(weir_steady_time(c, plan, weir_samples(c, g, plan, s, foam, read_flows(g, foam)), reading));
}

// interFoam from one field time to the next (each segment writes its fields), decomposed over
// np ranks when np > 1, until the flow is steady where the case says how to tell. 0 or an exit
// code; a failed segment sets info's status and diagnosis.
int run_segments(const FoamTools& ft, const Case& c, const Grid& g, const Plan& plan, const FoamSettings& s, int np,
                 std::chrono::steady_clock::time_point t_start, RunInfo& info) {
  const bool par = np > 1;
  if (par && !ft.run("decomposePar", "decomposePar -force")) return ft.fail("decomposePar");
  const std::string solver =
      par ? fmt::format("mpirun --oversubscribe -np {} interFoam -parallel", np) : std::string("interFoam");
  double t_prev = 0;
  for (std::size_t k = 0; k < plan.field_times.size(); ++k) {
    const double t_next = plan.field_times[k];
    write_control_dict(ft.foam, g, plan, s, t_prev, t_next);
    if (!ft.run("interFoam", solver)) {
      info.status = "failed";
      info.diagnosis =
          fmt::format("interFoam failed in the segment {} s to {} s; see openfoam/log.interFoam", t_prev, t_next);
      ft.fail("interFoam");
      break;
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
    ft.say(fmt::format("t = {:g} s ({}/{}), {} steps, {:.1f} s wall", t_next, k + 1, plan.field_times.size(),
                       count_steps(ft.foam / "log.interFoam"), wall));
    t_prev = t_next;
    if (steady_by(c, g, plan, s, ft.foam)) {
      ft.say(fmt::format("steady by t = {:g} s: stopped", t_next));
      break;
    }
  }
  if (par && !ft.run("reconstructPar", "reconstructPar")) return ft.fail("reconstructPar");
  return 0;
}

void print_fv_table(const Case& c, const RunInfo& info, int np, const std::map<std::string, double>& m,
                    const fs::path& out) {
  std::printf("%s (fv): %s after %ld steps, %.1f s wall, %.1f s CPU (%d rank%s), %zu cells\n", c.name.c_str(),
              info.status.c_str(), info.steps, info.wall_seconds, info.cpu_seconds, np, np > 1 ? "s" : "", info.cells);
  for (const auto& [k, v] : m) std::printf("  %-28s %.6g\n", k.c_str(), v);
  std::printf("  wrote %s\n", out.c_str());
}

// What OpenFOAM cannot take, refused before anything is written (CaseError): a path with a
// space, a quote or a control character (its fileName::valid: blockMesh stops at "invalid
// fileName"), more ranks than the mesh has columns (decomposeParDict cuts it in slices along x:
// foam_case.cpp).
void check_foam_inputs(const Case& c, const FvOptions& opt, const Grid& g, const fs::path& foam) {
  for (unsigned char ch : foam.string())
    if (std::isspace(ch) || ch == '"' || ch == '\'' || ch < 0x20 || ch == 0x7f)
      throw CaseError(
          fmt::format("{}: output folder '{}': OpenFOAM takes no space, quote or control character in a "
                      "path (blockMesh: invalid fileName); choose another --out",
                      c.source_path, opt.out_dir));
  if (opt.np > g.nx)
    throw CaseError(
        fmt::format("{}: --np {}: the FV mesh is cut in slices along x, and it is {} columns (dx = {} m) "
                    "wide: at most {} ranks",
                    c.source_path, opt.np, g.nx, g.dx, g.nx));
}

}  // namespace

int run_fv(const Case& c, const FvOptions& opt) {
  const Grid g = make_grid(c, c.dx, opt.top);  // refuses more than limits::kMaxFvCells
  if (g.fluid_cells() < 4 || (std::isfinite(opt.top) && opt.top < g.y0 + 2 * c.dx))
    throw CaseError(fmt::format("{}: the FV mesh (top at {} m) holds {} cells: raise --top or use a smaller dx",
                                c.source_path, g.y1(), g.fluid_cells()));
  const fs::path out = fs::absolute(opt.out_dir), foam = out / "openfoam";
  check_foam_inputs(c, opt, g, foam);
  const auto env = find_openfoam();
  if (!env) {
    std::fprintf(stderr, "nappe: error: fv: %s\n", openfoam_install_hint().c_str());
    return kFoamMissing;
  }
  const auto t_start = std::chrono::steady_clock::now();
  const double cpu0 = children_cpu_seconds();
  const OutputLock lock =
      prepare_output_folder(c, out.string(), {false, opt.force});  // not the case's folder, ours alone
  fs::remove_all(foam);
  fs::create_directories(foam);
  const Plan plan = make_plan(c, g, c.t_end);
  const FoamSettings s = foam_settings(c, opt);
  warn_unrepresented(c, g, plan);
  write_case(foam, c, g, plan, s);
  write_file((out / "case.toml").string(), resolved_toml(c));

  RunInfo info;
  info.np = opt.np;
  info.cells = g.fluid_cells();
  info.openfoam_version = foam_version(*env);
  const FoamTools ft{*env, foam, opt.progress};
  ft.say(fmt::format("{} x {} lattice of {:g} m, {} cells in the mesh, OpenFOAM {} in {}", g.nx, g.ny, g.dx,
                     g.fluid_cells(), info.openfoam_version, foam.string()));
  std::vector<std::size_t> cells;
  if (const int rc = mesh_and_initial_fields(ft, c, g, plan, cells)) return rc;
  if (opt.mesh_only) {
    ft.say("mesh and initial fields written (--mesh-only)");
    return 0;
  }
  if (const int rc = run_segments(ft, c, g, plan, s, opt.np, t_start, info)) return rc;
  info.steps = count_steps(foam / "log.interFoam");
  info.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  info.cpu_seconds = children_cpu_seconds() - cpu0;
  const auto m = write_results(c, g, plan, s, cells, foam, out, info);
  print_fv_table(c, info, opt.np, m, out);
  return info.status == "completed" ? 0 : kFoamFailed;
}

}  // namespace nappe::fv
