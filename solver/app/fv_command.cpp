// `nappe fv CASE [--dx M] [--t-end S] [--out DIR] [--np N] [--max-co C] [--max-alpha-co C]
//               [--top Y] [--set KEY=VALUE] [--mesh-only] [--skip-missing] [--quiet]`
// The case's scene in OpenFOAM's interFoam (solver/fv/fv_run.hpp): writes the OpenFOAM case
// under DIR/openfoam, runs it and writes summary.json, rating.csv, nappe_profile.csv ... into
// DIR (default runs/<case>-fv). maxCo and maxAlphaCo are command-line options (default 0.5)
// rather than case-file keys. Exit codes: 0 done, 1 internal error, 2 bad case or OpenFOAM
// not installed (the message says how to install it), 4 an OpenFOAM tool failed, 77 OpenFOAM
// not installed and --skip-missing given (ctest's skip code), 6 an output file could not be written.
#include <cstdio>
#include <memory>

#include <fmt/format.h>

#include "app/commands.hpp"
#include "app/exit_codes.hpp"
#include "app/validators.hpp"
#include "fv/fv_run.hpp"
#include "input/case_file.hpp"
#include "io/checked_file.hpp"

namespace {

using namespace nappe;

const bool registered = register_command([](CLI::App& app) {
  struct Args {
    std::string case_arg;
    double dx = 0, t_end = 0;
    std::vector<std::string> sets;
    fv::FvOptions opt;
    bool skip_missing = false, quiet = false;
  };
  auto a = std::make_shared<Args>();
  auto* sub = app.add_subcommand("fv",
                                 "run the case's scene in OpenFOAM's interFoam (VOF) and measure it like the SPH run: "
                                 "summary.json, rating.csv, nappe_profile.csv into --out");
  sub->add_option("case", a->case_arg, "case file, case folder or bundled case name")->required();
  sub->add_option("--dx", a->dx, "cell size Delta (m), overrides discretisation.dx")->check(kPositive);
  sub->add_option("--t-end", a->t_end, "end time (s), overrides time.t_end")->check(kPositive);
  sub->add_option("--out", a->opt.out_dir, "run folder (default runs/<case>-fv)");
  sub->add_option("--np", a->opt.np, "MPI ranks: decomposePar + mpirun (default 1: serial)")
      ->check(CLI::Range(1, 1024));
  sub->add_option("--max-co", a->opt.max_co, "interFoam maxCo (default 0.5)")->check(finite_range(1e-3, 10.0));
  sub->add_option("--max-alpha-co", a->opt.max_alpha_co, "interFoam maxAlphaCo (default 0.5)")
      ->check(finite_range(1e-3, 10.0));
  sub->add_option("--top", a->opt.top, "height of the atmosphere patch, the mesh top (m; default the domain top)")
      ->check(kFinite);
  sub->add_option("--set", a->sets, "override a case key: --set time.output_interval=0.02 (repeatable)");
  sub->add_flag("--mesh-only", a->opt.mesh_only, "write the case, mesh it (blockMesh, subsetMesh, checkMesh), stop");
  sub->add_flag("--skip-missing", a->skip_missing, "exit 77 (skip) when OpenFOAM is not installed");
  sub->add_flag("--quiet", a->quiet, "no progress lines");
  sub->add_flag("--force", a->opt.force,
                "--out holds another run's files (SPH or FV): move them into --out/.previous (an earlier "
                ".previous is removed) instead of refusing");
  return CommandEntry{sub, [a]() -> int {
                        if (!fv::find_openfoam()) {
                          std::fprintf(stderr, "nappe%s fv: %s%s\n",
                                       a->skip_missing ? "" : ": error:", fv::openfoam_install_hint().c_str(),
                                       a->skip_missing ? " Skipped." : "");
                          return a->skip_missing ? fv::kSkip : fv::kFoamMissing;
                        }
                        try {
                          std::vector<std::string> overrides = a->sets;
                          if (a->dx > 0) overrides.push_back(fmt::format("discretisation.dx={:.17g}", a->dx));
                          if (a->t_end > 0) overrides.push_back(fmt::format("time.t_end={:.17g}", a->t_end));
                          const Case c = load_case(resolve_case(a->case_arg), overrides);
                          fv::FvOptions opt = a->opt;
                          if (opt.out_dir.empty()) opt.out_dir = "runs/" + c.name + "-fv";
                          opt.progress = !a->quiet;
                          return fv::run_fv(c, opt);
                        } catch (...) { return exit_code_for_current_exception(); }
                      }};
});

}  // namespace
