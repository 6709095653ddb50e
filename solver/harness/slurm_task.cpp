// The two kinds of Slurm job of a study (slurm_executor.hpp): an array task runs one variant
// under its run folder's lock; the assemble job turns the run folders (and, for the runs that
// left no result, the scheduler's word and the logs) into the study's tables.
#include <csignal>
#include <cstdio>
#include <ctime>
#include <deque>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

#include "harness/slurm_executor.hpp"
#include "harness/slurm_scheduler.hpp"
#include "run/output_lock.hpp"

namespace nappe::harness {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// The file's JSON object, or an empty object when it is missing or not JSON.
json read_json(const fs::path& p) {
  std::ifstream in(p);
  json j = in ? json::parse(in, nullptr, false) : json();
  return j.is_object() ? j : json::object();
}

// A run of these inputs is already a result: another submission ran it while this one waited.
bool folder_done(const std::string& folder, const std::string& hash) {
  const json inputs = read_json(fs::path(folder) / "study_inputs.json");
  const json summary = read_json(fs::path(folder) / "summary.json");
  if (inputs.value("hash", "") != hash) return false;
  const std::string st = summary.value("status", "");
  return st == "completed" || st == "blew_up";
}

// The last `n` non-empty lines of a log (progress lines overwrite themselves with \r).
json log_tail(const fs::path& p, std::size_t n = 10) {
  std::ifstream in(p);
  std::deque<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (const auto cr = line.rfind('\r'); cr != std::string::npos) line = line.substr(cr + 1);
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    lines.push_back(line);
    if (lines.size() > n) lines.pop_front();
  }
  return json(std::vector<std::string>(lines.begin(), lines.end()));
}

// Fills a run that left no result: its exit code (the runner's record of `nappe run`, else the
// scheduler's), a status, a message and the tail of the log that says most.
void explain_failure(RunResult& r, json& row, const json& task, const std::string& submission,
                     const std::map<int, slurm::TaskState>& states) {
  const int index = task["index"];
  const auto st = states.find(index);
  const slurm::TaskState sched = st == states.end() ? slurm::TaskState{"UNKNOWN", -1} : st->second;
  const json harness = read_json(fs::path(r.folder) / "harness_result.json");
  const json summary = read_json(fs::path(r.folder) / "summary.json");
  const fs::path run_log = fs::path(r.folder) / "run.log";
  const fs::path task_log = fs::path(submission) / "logs" / fmt::format("task-{}.log", index);
  const bool started = fs::exists(task_log);
  r.exit_code = harness.value("exit_code", started ? sched.exit_code : -1);  // -1: no process ran
  if (summary.contains("status")) r.status = summary["status"];
  else r.status = sched.state == "CANCELLED" ? "cancelled" : sched.state == "TIMEOUT" ? "timed_out" : "failed";
  if (st != states.end()) r.message = fmt::format("Slurm task {} ended {}", index, sched.state);
  else r.message = fmt::format("Slurm task {} is not in the scheduler's records", index);
  if (!started) r.message += ": it never started (cancelled while pending, or its launch failed); no log";
  if (!harness.value("message", "").empty()) r.message += ": " + harness.value("message", "");
  row["status"] = r.status;
  row["exit_code"] = r.exit_code;
  row["message"] = r.message;
  row["log_tail"] = fs::exists(run_log) ? log_tail(run_log) : log_tail(task_log);
  row["log"] = fs::exists(run_log) ? run_log.string() : task_log.string();
}

extern "C" void on_termination(int) {}  // a no-op: the task waits for its run, which stops itself

}  // namespace

int run_study_task(const std::string& manifest, int index) {
  const json m = read_manifest(manifest);
  if (index < 0 || std::size_t(index) >= m["tasks"].size())
    throw StudyError(fmt::format("{}: no task {} (the manifest has {})", manifest, index, m["tasks"].size()));
  const json& t = m["tasks"][std::size_t(index)];
  const std::string label = t["label"], folder = t["folder"], hash = t["hash"];
  // scancel and a time limit send SIGTERM to every process of the task: `nappe run` writes its
  // checkpoint and exits 5; this process must outlive it to record that in harness_result.json.
  std::signal(SIGTERM, on_termination);
  std::signal(SIGINT, on_termination);
  // The run folder's one lock (run/output_lock.hpp), as the local study and `nappe run` take it;
  // a lock file that is refused (a planted link) is an error of the folder, named, exit 2.
  std::string who;
  OutputLock lock;
  try {
    lock = lock_run_folder(folder, false, &who);
    if (!lock.held()) {
      std::printf("nappe study-task: %s: another run is in this variant's folder (%s holds %s/.nappe.lock): waiting\n",
                  label.c_str(), who.c_str(), folder.c_str());
      std::fflush(stdout);
      lock = lock_run_folder(folder, true);
    }
  } catch (const std::runtime_error& e) { throw StudyError(fmt::format("{}: run folder: {}", label, e.what())); }
  if (folder_done(folder, hash)) {
    std::printf("nappe study-task: %s: done meanwhile by another submission: not run again (%s)\n", label.c_str(),
                folder.c_str());
    return 0;
  }
  RunRequest req{t["case_path"], t["overrides"].get<std::vector<std::string>>(), label};
  if (const std::string now = inputs_hash(resolved_inputs(req)); now != hash) {
    std::printf(
        "nappe study-task: %s: the inputs changed since the submission (hash %s, submitted %s: was the case "
        "file or nappe rebuilt?): submit the study again\n",
        label.c_str(), now.c_str(), hash.c_str());
    return 2;
  }
  RunnerOptions ro;
  ro.pool = m["pool"];
  ro.jobs = 1;
  ro.threads = m["threads"];
  ro.force = true;              // whether it is done was asked above, under the lock
  ro.held_lock_fd = lock.fd();  // handed to the run
  const RunResult r = run_all({req}, ro).front();
  std::printf("nappe study-task: %s: ran: %s, exit code %d\n", label.c_str(), r.status.c_str(), r.exit_code);
  if (r.status == "completed" || r.status == "blew_up") return 0;
  return r.exit_code > 0 ? r.exit_code : 1;
}

int assemble_study(const StudySpec& spec, const std::string& manifest, const std::string& array_job) {
  const json m = read_manifest(manifest);
  StudyOptions opt;
  opt.out = m["out"];
  opt.pool = m["pool"];
  opt.adopt = m["adopt"].get<std::vector<std::string>>();
  opt.threads = m["threads"];
  opt.executor = "slurm";
  json study = begin_study(spec, opt, opt.threads);
  study["jobs"] = nullptr;  // as many at once as the cluster gives
  study["slurm"] = {{"array_job", array_job}, {"submission", m["submission"]}, {"tasks", m["tasks"].size()}};
  const std::map<int, slurm::TaskState> states =
      array_job.empty() ? std::map<int, slurm::TaskState>{} : slurm::array_states(array_job);
  std::map<std::string, json> task_of;
  for (const auto& t : m["tasks"]) task_of[t["hash"]] = t;

  const std::vector<Variant> variants = expand(spec);
  std::vector<RunRequest> reqs;
  for (const auto& v : variants) reqs.push_back({spec.case_path, v.overrides, v.label});
  std::vector<RunResult> results = run_all(reqs, plan_options(opt.pool, opt.threads, false, opt.adopt));
  json rows = json::array();
  for (std::size_t k = 0; k < variants.size(); ++k) {
    RunResult& r = results[k];
    const auto task = task_of.find(r.hash);
    if (task != task_of.end()) {  // run by this submission: not a reuse; its time from the runner's record
      r.reused = false;
      r.seconds = read_json(fs::path(r.folder) / "harness_result.json").value("seconds", 0.0);
    }
    json row = run_row(spec, variants[k], r, opt.out);
    if (r.status != "completed" && r.status != "blew_up") {
      if (task != task_of.end()) explain_failure(r, row, task->second, m["submission"], states);
      else {
        row["status"] = "missing";
        row["message"] = "no result, and no task of this submission ran it: submit the study again";
      }
    }
    if (task != task_of.end()) row["slurm_task"] = fmt::format("{}_{}", array_job, task->second["index"].get<int>());
    rows.push_back(row);
  }
  return finish_study(spec, opt, study, rows, double(std::time(nullptr) - m["submitted_at"].get<std::time_t>()));
}

}  // namespace nappe::harness
