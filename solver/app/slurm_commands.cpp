// The two hidden subcommands that the Slurm job scripts of `nappe study --executor slurm` run
// (solver/harness/slurm_executor.hpp); not meant to be typed:
//   nappe study-task MANIFEST INDEX         one array task: the run of entry INDEX
//   nappe study-assemble MANIFEST ARRAY_JOB the dependent job: study.json, study.csv, convergence.json
#include <cstdio>

#include "app/commands.hpp"
#include "app/exit_codes.hpp"
#include "harness/slurm_executor.hpp"
#include "model/case_error.hpp"

namespace {

using namespace nappe;

std::string resolve(const std::string& arg) { return resolve_case(arg); }

// The commands' errors: one line naming the command, the exit code of its kind (app/exit_codes).
template <class F> int guarded(const char* name, F f) {
  try {
    return f();
  } catch (...) { return exit_code_for_current_exception(name); }
}

const bool task_registered = register_command([](CLI::App& app) {
  auto manifest = std::make_shared<std::string>();
  auto index = std::make_shared<int>(-1);
  auto* sub =
      app.add_subcommand("study-task", "one array task of `nappe study --executor slurm` (run by its job script)");
  sub->group("");  // hidden from --help
  sub->add_option("manifest", *manifest, "the submission's manifest.json")->required();
  sub->add_option("index", *index, "the array task index")->required();
  return CommandEntry{sub, [manifest, index]() {
                        return guarded("study-task", [&] { return harness::run_study_task(*manifest, *index); });
                      }};
});

const bool assemble_registered = register_command([](CLI::App& app) {
  auto manifest = std::make_shared<std::string>();
  auto array_job = std::make_shared<std::string>();
  auto* sub = app.add_subcommand("study-assemble",
                                 "the assemble job of `nappe study --executor slurm` (run by its job script)");
  sub->group("");
  sub->add_option("manifest", *manifest, "the submission's manifest.json")->required();
  sub->add_option("array_job", *array_job, "the job id of the submission's array")->required();
  return CommandEntry{sub, [manifest, array_job]() {
                        return guarded("study-assemble", [&] {
                          const harness::StudySpec spec =
                              harness::load_study(harness::read_manifest(*manifest)["study_file"], &resolve);
                          return harness::assemble_study(spec, *manifest, *array_job);
                        });
                      }};
});

}  // namespace
