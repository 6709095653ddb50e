// submit_study_slurm (slurm_executor.hpp): plan the runs to do, write the manifest and the two
// scripts, submit them, and with --wait follow the jobs and report the failed runs by name.
#include "harness/slurm_executor.hpp"

#include <unistd.h>

#include <cctype>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <string_view>

#include <fmt/format.h>

#include "harness/slurm_scheduler.hpp"
#include "io/checked_file.hpp"  // write_file: through a temporary file, checked
#include "version.hpp"

namespace nappe::harness {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string self_exe() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw StudyError("cannot find the nappe binary (/proc/self/exe) for the job scripts");
  return p.string();
}

// Absolute and without "." or "..": the scripts run on other machines, in another folder.
std::string absolute(const std::string& p) { return fs::weakly_canonical(fs::absolute(p)).string(); }

bool is_result(const RunResult& r) { return r.status == "completed" || r.status == "blew_up"; }

SlurmSpec resources(const StudySpec& spec, const StudyOptions& opt, const SlurmOptions& so) {
  SlurmSpec r = spec.slurm;
  if (!so.resources.partition.empty()) r.partition = so.resources.partition;
  if (!so.resources.time.empty()) r.time = so.resources.time;
  if (!so.resources.mem.empty()) r.mem = so.resources.mem;
  if (so.resources.cpus_per_task > 0) r.cpus_per_task = so.resources.cpus_per_task;
  if (r.cpus_per_task <= 0) r.cpus_per_task = opt.threads > 0 ? opt.threads : 1;
  return r;
}

// Every string written into a job script is one line of text: a newline (or another control
// character) would end the comment or the #SBATCH line it sits in and start a command run on
// the compute node. Checked here, where the script is written, whatever checked it before.
const std::string& script_text(const std::string& s) {
  for (unsigned char ch : s)
    if (ch < 0x20 || ch == 0x7f)
      throw StudyError(
          fmt::format("'{}' holds a control character: it cannot go into a Slurm job script", json(s).dump()));
  return s;
}

// Slurm's job name: the study's name with every character but letters, digits and _ . - as _.
std::string job_name(const std::string& study) {
  std::string s = "nappe-" + study;
  for (char& ch : s)
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '_' && ch != '.' && ch != '-') ch = '_';
  return s;
}

// "#SBATCH" lines shared by both scripts.
std::string directives(const SlurmSpec& r, const std::string& name, const std::string& out, const std::string& log,
                       int cpus) {
  std::string s =
      fmt::format("#SBATCH --job-name={}\n#SBATCH --cpus-per-task={}\n#SBATCH --output={}\n#SBATCH --chdir={}\n", name,
                  cpus, log, out);
  if (!r.partition.empty()) s += "#SBATCH --partition=" + r.partition + "\n";
  if (!r.time.empty()) s += "#SBATCH --time=" + r.time + "\n";
  return s;
}

std::string array_script(const json& m, const SlurmSpec& r, const std::string& dir) {
  const json& tasks = m["tasks"];
  std::string s = fmt::format(
      "#!/bin/bash\n# nappe study {}: {} runs to do, one array task each (written by `nappe study "
      "--executor slurm`).\n# Task K runs entry K of {}/manifest.json.\n",
      script_text(m["study"]), tasks.size(), script_text(dir));
  s += directives(r, job_name(m["study"]), script_text(m["out"]), dir + "/logs/task-%a.log", r.cpus_per_task);
  s += fmt::format("#SBATCH --array=0-{}\n", tasks.size() - 1);
  if (!r.mem.empty()) s += "#SBATCH --mem=" + r.mem + "\n";
  for (const auto& t : tasks) s += fmt::format("#   task {:<4} {}\n", t["index"].get<int>(), script_text(t["label"]));
  return s + fmt::format("exec {} study-task {} \"$SLURM_ARRAY_TASK_ID\"\n", slurm::shell_quote(m["nappe"]),
                         slurm::shell_quote(dir + "/manifest.json"));
}

std::string assemble_script(const json& m, const SlurmSpec& r, const std::string& dir, const std::string& array_job) {
  std::string s = fmt::format(
      "#!/bin/bash\n# nappe study {}: study.json, study.csv and convergence.json once the array "
      "has ended, however its tasks ended.\n",
      script_text(m["study"]));
  s += directives(r, job_name(m["study"].get<std::string>() + "-assemble"), script_text(m["out"]),
                  script_text(dir) + "/logs/assemble.log", 1);
  s += "#SBATCH --dependency=afterany:" + script_text(array_job) + "\n";
  return s + fmt::format("exec {} study-assemble {} {}\n", slurm::shell_quote(m["nappe"]),
                         slurm::shell_quote(dir + "/manifest.json"), slurm::shell_quote(array_job));
}

// A new folder per submission (two submissions of one study never share a manifest).
std::string submission_folder(const std::string& out) {
  const std::time_t now = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::gmtime(&now));
  return fmt::format("{}/slurm/{}-{}", out, stamp, ::getpid());
}

// A path of an #SBATCH line (--chdir, --output): no space, quote, backslash, '%' (Slurm's file
// name patterns), '$' or control character.
void check_path(const std::string& what, const std::string& p) {
  for (unsigned char ch : p)
    if (ch <= 0x20 || ch == 0x7f || std::string_view("'\"\\%$`").find(char(ch)) != std::string_view::npos)
      throw StudyError(fmt::format(
          "{} {} holds a space, a quote, a control character or one of \\ % $ `: Slurm's #SBATCH lines cannot carry it",
          what, json(p).dump()));
}

// Blocks until the jobs have left the queue, then reports the failed rows of study.json.
int wait_and_report(const json& m, const std::string& array_job, const std::string& assemble_job, double poll) {
  const auto t0 = std::chrono::steady_clock::now();
  while (slurm::any_queued({array_job, assemble_job})) ::usleep(useconds_t(poll * 1e6));
  const fs::path study_json = fs::path(m["out"].get<std::string>()) / "study.json";
  std::ifstream in(study_json);
  json study = in ? json::parse(in, nullptr, false) : json();
  if (!study.is_object() || study.value("slurm", json::object()).value("array_job", "") != array_job) {
    std::fprintf(stderr,
                 "nappe: error: study: %s/study.json is not the assembly of array %s (its assemble job %s failed, or "
                 "another submission's wrote it since): see %s/logs/assemble.log\n",
                 m["out"].get<std::string>().c_str(), array_job.c_str(), assemble_job.c_str(),
                 m["submission"].get<std::string>().c_str());
    return 1;
  }
  long failed = 0;
  for (const auto& r : study["runs"]) {
    const std::string st = r["status"];
    if (st == "completed" || st == "blew_up") continue;
    ++failed;
    std::printf("  FAILED %s: %s, exit code %s, %s\n", r["label"].get<std::string>().c_str(), st.c_str(),
                r["exit_code"].dump().c_str(), r.value("message", "").c_str());
    for (const auto& line : r.value("log_tail", json::array()))
      std::printf("      | %s\n", line.get<std::string>().c_str());
  }
  std::printf("%s: %zu runs, %ld failed; array %s and assemble %s ended after %.0f s of waiting; wrote %s\n",
              m["study"].get<std::string>().c_str(), study["runs"].size(), failed, array_job.c_str(),
              assemble_job.c_str(), std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
              study_json.c_str());
  return failed ? 1 : 0;
}

}  // namespace

RunnerOptions plan_options(const std::string& pool, int threads, bool force, const std::vector<std::string>& adopt) {
  RunnerOptions ro;
  ro.pool = pool;
  ro.jobs = 1;
  ro.threads = threads;
  ro.force = force;
  ro.dry_run = true;
  ro.quiet = true;
  ro.adopt = adopt;
  return ro;
}

json read_manifest(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw StudyError(path + ": cannot open the submission's manifest");
  json m = json::parse(in, nullptr, false);
  if (!m.is_object() || !m.contains("tasks") || !m.contains("study_file"))
    throw StudyError(path + ": not a manifest written by `nappe study --executor slurm`");
  return m;
}

namespace {

// Writes the submission folder (manifest, the array and assemble scripts), submits both jobs
// and says how to follow them. False (and a message) when a submission fails.
bool submit_jobs(const StudySpec& spec, const json& m, const SlurmSpec& res, const std::string& dir,
                 const std::string& out, std::size_t total, std::string& array_job, std::string& assemble_job) {
  const std::size_t n = m["tasks"].size();
  fs::create_directories(fs::path(dir) / "logs");
  write_file(fs::path(dir) / "manifest.json", m.dump(2) + "\n");
  write_file(fs::path(dir) / "runs.sbatch", array_script(m, res, dir));
  try {
    array_job = slurm::submit(dir + "/runs.sbatch");
    write_file(fs::path(dir) / "assemble.sbatch", assemble_script(m, res, dir, array_job));
    assemble_job = slurm::submit(dir + "/assemble.sbatch");
  } catch (const std::runtime_error& e) {
    std::fprintf(
        stderr, "nappe: error: study: %s%s\n", e.what(),
        array_job.empty()
            ? ""
            : fmt::format(" (the array {} is submitted: scancel {} to withdraw it)", array_job, array_job).c_str());
    return false;
  }
  write_file(fs::path(dir) / "jobs.json",
             json{{"array_job", array_job}, {"assemble_job", assemble_job}}.dump(2) + "\n");
  std::printf(
      "%s: submitted %zu runs as array job %s (%zu done before), assemble job %s (afterany)\n"
      "  monitor: squeue -j %s,%s    sacct -j %s    logs: %s/logs\n  results: %s/study.json once job %s has ended\n",
      spec.name.c_str(), n, array_job.c_str(), total - n, assemble_job.c_str(), array_job.c_str(), assemble_job.c_str(),
      array_job.c_str(), dir.c_str(), out.c_str(), assemble_job.c_str());
  std::fflush(stdout);
  return true;
}

}  // namespace

int submit_study_slurm(const StudySpec& spec, const StudyOptions& in, const SlurmOptions& so) {
  if (spec.mode == "critical_cfl")
    throw StudyError(spec.file +
                     ": key 'mode': \"critical_cfl\" bisects one run after another; --executor slurm runs "
                     "sweeps (use --executor local)");
  StudyOptions opt = in;
  const SlurmSpec res = resources(spec, opt, so);
  begin_study(spec, opt, res.cpus_per_task);  // defaults, every variant checked, folders (unless a dry run)
  const std::string out = absolute(opt.out), pool = absolute(opt.pool), dir = submission_folder(out);
  check_path("the study folder", out);
  std::vector<std::string> adopt;
  for (const auto& a : opt.adopt) adopt.push_back(absolute(a));
  const std::vector<Variant> variants = expand(spec);
  std::vector<RunRequest> reqs;
  for (const auto& v : variants) reqs.push_back({spec.case_path, v.overrides, v.label});
  const std::vector<RunResult> plan = run_all(reqs, plan_options(pool, res.cpus_per_task, opt.force, adopt));

  json m = {{"study", spec.name},
            {"study_file", absolute(spec.file)},
            {"out", out},
            {"pool", pool},
            {"adopt", adopt},
            {"threads", res.cpus_per_task},
            {"nappe", self_exe()},
            {"version", kVersion},
            {"commit", kGitCommit},
            {"submission", dir},
            {"submitted_at", std::time(nullptr)},
            {"done_before", json::array()},
            {"tasks", json::array()}};
  for (std::size_t k = 0; k < variants.size(); ++k) {
    const bool done = is_result(plan[k]) && !opt.force;
    if (done) m["done_before"].push_back(plan[k].hash);
    else
      m["tasks"].push_back({{"index", m["tasks"].size()},
                            {"label", variants[k].label},
                            {"hash", plan[k].hash},
                            {"folder", plan[k].folder},
                            {"case_path", absolute(spec.case_path)},
                            {"overrides", variants[k].overrides}});
    if (!opt.quiet)
      std::printf("[%zu/%zu] %-40s %-8s %s\n", k + 1, variants.size(), variants[k].label.c_str(),
                  done ? "done" : "to run", fs::path(plan[k].folder).filename().c_str());
  }
  const std::size_t n = m["tasks"].size();
  if (n == 0) {
    std::printf("%s: every run is done: nothing to submit%s\n", spec.name.c_str(),
                opt.dry_run ? "" : "; assembling here");
    if (opt.dry_run) return 0;
    fs::create_directories(dir);
    write_file(fs::path(dir) / "manifest.json", m.dump(2) + "\n");
    return assemble_study(spec, dir + "/manifest.json", "");
  }
  if (opt.dry_run) {
    std::printf(
        "%s: %zu of %zu runs to submit (dry run: nothing written or submitted)\n--- %s/runs.sbatch\n%s--- "
        "%s/assemble.sbatch\n%s",
        spec.name.c_str(), n, variants.size(), dir.c_str(), array_script(m, res, dir).c_str(), dir.c_str(),
        assemble_script(m, res, dir, "<array job id>").c_str());
    return 0;
  }
  std::string array_job, assemble_job;
  if (!submit_jobs(spec, m, res, dir, out, variants.size(), array_job, assemble_job)) return 1;
  return so.wait ? wait_and_report(m, array_job, assemble_job, so.poll_seconds) : 0;
}

}  // namespace nappe::harness
