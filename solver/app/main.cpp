// The `nappe` command line: thin; parses, resolves the case, dispatches.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>

#include <fmt/format.h>
#include <toml++/toml.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "app/exit_codes.hpp"
#include "app/validators.hpp"
#include "geometry/scene.hpp"
#include "input/case_file.hpp"
#include "io/checked_file.hpp"
#include "io/limits.hpp"
#include "io/memory_limit.hpp"
#include "run/simulation.hpp"
#include "version.hpp"

namespace fs = std::filesystem;
using namespace nappe;

namespace {

std::vector<fs::path> case_roots() {
  std::vector<fs::path> roots;
  if (const char* env = std::getenv("NAPPE_CASES")) roots.emplace_back(env);
  roots.emplace_back(fs::path(NAPPE_SOURCE_DIR) / "verification");
  roots.emplace_back(fs::path(NAPPE_SOURCE_DIR) / "validation");
  return roots;
}

}  // namespace

// A path to a case file or folder, or the name of a bundled case.
// A name that cannot be looked up (a symlink loop, too long) goes to load_case as it is, which
// says what is wrong with it (io/input_file).
std::string nappe::resolve_case(const std::string& arg) {
  fs::path p(arg);
  std::error_code ec;
  if (fs::is_directory(p, ec) && fs::exists(p / "case.toml", ec)) return (p / "case.toml").string();
  if (fs::exists(p, ec) || fs::is_symlink(p, ec)) return p.string();
  for (const auto& root : case_roots())
    if (fs::exists(root / arg / "case.toml", ec)) return (root / arg / "case.toml").string();
  return arg;  // load_case reports that it cannot be opened
}

namespace {

struct Bundled {
  std::string name, path, description;
};
std::vector<Bundled> bundled_cases() {
  std::vector<Bundled> out;
  for (const auto& root : case_roots()) {
    if (!fs::is_directory(root)) continue;
    std::vector<fs::path> dirs;
    for (const auto& e : fs::directory_iterator(root))
      if (fs::exists(e.path() / "case.toml")) dirs.push_back(e.path());
    std::sort(dirs.begin(), dirs.end());
    for (const auto& d : dirs) {
      std::string desc;
      try {
        desc = load_case((d / "case.toml").string()).description;
      } catch (const std::exception& e) { desc = std::string("(invalid: ") + e.what() + ")"; }
      out.push_back({d.filename().string(), (d / "case.toml").string(), desc});
    }
  }
  return out;
}

// `nappe keys`: every key, and every value of a family key (type "choice") with its meaning,
// from the declarations (registry.hpp).
void print_keys(bool json) {
  nlohmann::json all = nlohmann::json::array();
  for (const auto& k : key_docs()) {
    if (json)
      all.push_back({{"key", k.key},
                     {"type", k.type},
                     {"unit", k.unit},
                     {"default", k.default_value},
                     {"allowed", k.allowed},
                     {"doc", k.doc}});
    else if (k.type == "choice") std::printf("  %-32s %s\n", k.key.c_str(), k.doc.c_str());
    else
      std::printf("%-34s %-7s %-7s default %-16s allowed %-28s %s\n", k.key.c_str(), k.type.c_str(), k.unit.c_str(),
                  k.default_value.c_str(), k.allowed.c_str(), k.doc.c_str());
  }
  if (json) {
    std::printf("%s\n", all.dump(1).c_str());
    return;
  }
  std::printf("\nlimits (over one: an error naming the key and the limit, exit code 2):\n");
  for (const auto& line : limits::limit_docs()) std::printf("  %s\n", line.c_str());
}

// The options of `run`, and of `check` (which takes the case, --dx and --set of them).
struct CaseOptions {
  std::string case_arg, out_dir;
  double dx = 0, t_end = 0, checkpoint_every = 0;
  std::vector<std::string> sets;
  int threads = 0;
  bool quiet = false, strict = false, resume = false, force = false;
  int held_lock_fd = -1;
};

void add_run_command(CLI::App& app, CaseOptions& o) {
  auto* run = app.add_subcommand("run", "run a case: writes summary.json, probes.csv and VTK snapshots into --out");
  run->add_option("case", o.case_arg, "case file, case folder or bundled case name")->required();
  run->add_option("--dx", o.dx, "particle spacing Delta (m), overrides discretisation.dx")->check(kPositive);
  run->add_option("--t-end", o.t_end, "end time (s), overrides time.t_end")->check(kPositive);
  run->add_option("--out", o.out_dir, "run folder (default runs/<case>)");
  run->add_option("--set", o.sets,
                  "override a key: --set scheme.wall=dummy (repeatable; wall, density, integrator, cfl, kernel: short "
                  "for scheme.* and discretisation.kernel)");
  run->add_option("--threads", o.threads, "OpenMP threads (default: all cores)")->check(CLI::Range(1, 1024));
  run->add_option("--checkpoint-every", o.checkpoint_every, "simulated seconds between restart files")
      ->check(kNonNegative);
  run->add_flag("--resume", o.resume, "continue the run in --out from its restart file");
  run->add_flag("--force", o.force,
                "--out holds another run's files: move them into --out/.previous (an earlier .previous is "
                "removed: one earlier run is kept) instead of refusing; a --resume keeps its own files and moves "
                "the others the same way");
  run->add_option("--held-lock-fd", o.held_lock_fd, "the run folder's lock, handed down by `nappe study`")
      ->group("");  // hidden: the study's child runs only
  run->add_flag("--quiet", o.quiet, "no progress line");
  run->add_flag("--strict", o.strict, "exit with code 3 when a check fails");
}

CLI::App* add_check_command(CLI::App& app, CaseOptions& o) {
  auto* check = app.add_subcommand("check", "validate a case and print the resolved configuration");
  check->add_option("case", o.case_arg, "case file, case folder or bundled case name")->required();
  check->add_option("--dx", o.dx, "particle spacing (m)")->check(kPositive);
  check->add_option("--set", o.sets, "override a key (repeatable)");
  return check;
}

// Parses the command line: no value when a subcommand is to run; else the exit code of a
// request for help or the version, or of a parse error.
std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) { return app.exit(e); } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) { return app.exit(e); } catch (const CLI::ParseError& e) {
    // One line, like every other bad input: what was wrong and where to read what is allowed.
    std::fprintf(stderr, "nappe: error: command line: %s (see nappe --help)\n", e.what());
    return kBadInput;
  }
  return std::nullopt;
}

// The case of `run` or `check`: resolved (resolve_case), read with the overrides (--set, then
// --dx and --t-end), and refused at an absurd size before anything is allocated: about 400
// bytes per particle (open boundaries' buffers and inflow included), against the memory this
// process may use (io/memory_limit.hpp: physical memory, RLIMIT_AS, the cgroup's limit); 900
// bytes of address space under RLIMIT_AS, which counts the neighbour lists' reserved and
// untouched memory too (measured: the tank at dx = 1.2 mm, 3.2e5 particles, 460 bytes
// resident each; it runs under ulimit -v 400 MB, not under 300 MB).
Case load_sized_case(const CaseOptions& o) {
  std::vector<std::string> overrides = o.sets;
  if (o.dx > 0) overrides.push_back(fmt::format("discretisation.dx={:.17g}", o.dx));
  if (o.t_end > 0) overrides.push_back(fmt::format("time.t_end={:.17g}", o.t_end));
  const std::string path = resolve_case(o.case_arg);
  Case c = load_case(path, overrides);
  const double n_est = estimate_particle_count(c);
  const MemoryLimit mem = memory_limit();
  const double per_particle = mem.address_space ? 900.0 : 400.0;
  if (!(n_est * per_particle <= 0.8 * mem.bytes))
    throw CaseError(
        fmt::format("{}: key 'discretisation.dx': dx = {:g} m needs about {:.3g} particles ({:.3g} GiB, open "
                    "boundaries' buffers and inflow included); this process may use {:.3g} GiB ({}): use a larger dx",
                    path, c.dx, n_est, n_est * per_particle / (1 << 30), mem.bytes / (1 << 30), mem.source));
  return c;
}

// `nappe check`: the resolved case, then a comment line with its particle counts.
int check_case(const Case& c) {
  TaitEOS eos{c.rho0, c.effective_c0(), c.gamma};
  Scene s = build_scene(c, eos);
  std::cout << resolved_toml(c);
  std::printf("# %zu fluid and %zu wall particles (%d dummy layers), h = %g m, c0 = %g m/s\n",
              s.particles.count(Kind::fluid), s.particles.size() - s.particles.count(Kind::fluid), s.dummy_layers,
              c.h(), c.effective_c0());
  return kOk;
}

// The options of `nappe run` for run_case (the run folder runs/<case> unless --out names one).
RunOptions run_options(const CaseOptions& o, const Case& c) {
  RunOptions opt;
  opt.out_dir = o.out_dir.empty() ? "runs/" + c.name : o.out_dir;
  opt.threads = o.threads;
  opt.progress = !o.quiet;
  opt.strict = o.strict;
  opt.checkpoint_every = o.checkpoint_every;
  opt.resume = o.resume;
  opt.force = o.force;
  opt.held_lock_fd = o.held_lock_fd;
  return opt;
}

}  // namespace

// The command line: the subcommands and their options, then the one that was parsed run;
// main() below only adds a last net for exceptions.
static int nappe_main(int argc, char** argv) {
  // No OpenMP region runs here: the parallel loops are the thread team's (exec/
  // thread_team.hpp), which spins a bounded time between loops whatever OMP_WAIT_POLICY says;
  // OpenMP gives only the thread count (OMP_NUM_THREADS, --threads).
  CLI::App app{"nappe: a 2D WCSPH solver for free-surface hydraulics with its verification & validation harness"};
  app.set_version_flag("--version", std::string("nappe ") + kVersion + " (" + kGitCommit + ")");
  app.require_subcommand(1);

  CaseOptions o;
  add_run_command(app, o);
  auto* check = add_check_command(app, o);
  auto* list = app.add_subcommand("list", "list the bundled cases, one line each");
  auto* keys = app.add_subcommand("keys", "list every case-file key with its unit, default and meaning");
  bool keys_json = false;
  keys->add_flag("--json", keys_json, "as a JSON array (key, type, unit, default, allowed, doc), for reports");

  std::vector<CommandEntry> extra;
  for (const auto& factory : command_registry()) extra.push_back(factory(app));

  if (const std::optional<int> code = parse_command_line(app, argc, argv)) return *code;

  try {
    for (const auto& e : extra)
      if (e.sub->parsed()) return e.run();
    if (list->parsed()) {
      for (const auto& b : bundled_cases()) std::printf("%-22s %s\n", b.name.c_str(), b.description.c_str());
      return kOk;
    }
    if (keys->parsed()) {
      print_keys(keys_json);
      return kOk;
    }
    const Case c = load_sized_case(o);
    if (check->parsed()) return check_case(c);
    const RunOptions opt = run_options(o, c);
    return run_case(c, opt);
  } catch (...) { return exit_code_for_current_exception(); }
}

// An exception from building the command line itself (a bug) ends with the internal-error exit
// code and a message rather than std::terminate.
int main(int argc, char** argv) {
  try {
    return nappe_main(argc, argv);
  } catch (const std::exception& e) { std::fprintf(stderr, "nappe: internal error: %s\n", e.what()); } catch (...) {
    std::fprintf(stderr, "nappe: internal error: unknown exception\n");
  }
  return kInternalError;
}
