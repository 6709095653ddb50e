// `nappe report PATH... [--out FILE.pdf] [--manifest FILE.json]`
// The report of run folders, study folders or folders of them, of any case (bundled or one of
// the user's own): the PDF and its manifest (every section and figure with its status), drawn
// from the run files alone by reports/make_report.py with the report's Python (NAPPE_PYTHON
// in the environment, else the one CMake was given: Debian's /usr/bin/python3). It prints
// what it read and what it skipped, and why (reports/nappe_report/gather.py).
// Exit codes: 0 a report was written from what was readable, 2 nothing was readable, or no
// Python with the report's packages (numpy, matplotlib, reportlab), 6 the PDF could not be
// written, 1 the report script failed.
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "app/exit_codes.hpp"
#include "run/run_status.hpp"
#include "version.hpp"

extern char** environ;  // the process environment (POSIX), passed on to the renderer

namespace {

using namespace nappe;
namespace fs = std::filesystem;

// The Python that renders the report: NAPPE_PYTHON, else CMake's NAPPE_PYTHON.
std::string report_python() {
  const char* env = std::getenv("NAPPE_PYTHON");
  return env != nullptr && *env != '\0' ? env : NAPPE_PYTHON;
}

// The default PDF: <last folder of the first PATH>-report.pdf in the working folder.
std::string default_out(const std::string& first) {
  std::string name = fs::path(first).lexically_normal().filename().string();
  if (name.empty() || name == "." || name == "..") name = fs::absolute(first).lexically_normal().filename().string();
  return (name.empty() ? std::string("nappe") : name) + "-report.pdf";
}

// Runs argv[0] with the terminal's stdin, stdout and stderr; its exit code.
int run_child(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  argv.reserve(args.size() + 1);
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ);
  if (rc != 0) {
    std::fprintf(stderr, "nappe: error: report: cannot start %s: %s\n", args[0].c_str(), std::strerror(rc));
    return kBadInput;
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return kInternalError;
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  std::fprintf(stderr, "nappe: error: report: %s ended by signal %d\n", args[0].c_str(), WTERMSIG(status));
  return kInternalError;
}

struct ReportArgs {
  std::vector<std::string> paths;
  std::string out, manifest;
};

// Checks that the renderer is there, then runs it on the paths.
int run_report(const ReportArgs& a) {
  const std::string python = report_python();
  const fs::path script = fs::path(NAPPE_SOURCE_DIR) / "reports" / "make_report.py";
  if (access(python.c_str(), X_OK) != 0) {
    std::fprintf(stderr,
                 "nappe: error: report: no Python at %s (%s): the report needs Python 3 with numpy, matplotlib and "
                 "reportlab; name one with NAPPE_PYTHON=/path/to/python3\n",
                 python.c_str(), std::strerror(errno));
    return kBadInput;
  }
  std::error_code ec;
  if (!fs::is_regular_file(script, ec)) {
    std::fprintf(stderr, "nappe: error: report: no report scripts at %s (nappe renders from its source tree)\n",
                 script.c_str());
    return kBadInput;
  }
  const std::string out = a.out.empty() ? default_out(a.paths.front()) : a.out;
  const std::string manifest = a.manifest.empty() ? fs::path(out).replace_extension(".json").string() : a.manifest;
  // The paths after "--": one that starts with '-' is a path, not an option of the script.
  std::vector<std::string> args{python,   script.string(),   "--out",  out, "--manifest",
                                manifest, "--nappe-version", kVersion, "--"};
  args.insert(args.end(), a.paths.begin(), a.paths.end());
  return run_child(args);
}

const bool registered = register_command([](CLI::App& app) {
  auto a = std::make_shared<ReportArgs>();
  auto* sub = app.add_subcommand("report",
                                 "the PDF report of run folders, study folders or folders of them, of any case: "
                                 "setup, probes, checks, snapshots, outcome, cost; sweeps, convergence, GCI");
  sub->add_option("paths", a->paths, "run folders (summary.json), study folders (study.json) or folders of them")
      ->required();
  sub->add_option("--out", a->out, "the PDF (default <first PATH's folder name>-report.pdf here)");
  sub->add_option("--manifest", a->manifest, "the manifest, JSON (default the PDF's name with .json)");
  return CommandEntry{sub, [a]() -> int { return run_report(*a); }};
});

}  // namespace
