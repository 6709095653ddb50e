// Child runs of `nappe run` (see runner.hpp): hash of the resolved inputs -> run folder,
// reuse, posix_spawn with the log in run.log, `jobs` at a time.
#include "harness/runner.hpp"

#include <fcntl.h>
#include <sched.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <utility>

#include <fmt/format.h>

#include "geometry/scene.hpp"
#include "harness/run_files.hpp"
#include "input/case_file.hpp"
#include "io/checked_file.hpp"
#include "run/output_lock.hpp"
#include "version.hpp"

extern char** environ;

namespace nappe::harness {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

std::string self_exe() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("nappe") : p.string();
}

std::string last_line(const fs::path& p) {
  std::ifstream in(p);
  std::string line, last;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto cr = line.rfind('\r');  // progress lines overwrite themselves with \r
    if (cr != std::string::npos) line = line.substr(cr + 1);
    if (line.find_first_not_of(" \t") != std::string::npos) last = line;
  }
  return last;
}

// What the inputs hash is taken of: the resolved case and the solver's version and commit.
std::string resolved_text(const Case& c) {
  std::istringstream in(resolved_toml(c));
  return strip_comments(in) + build_line(kVersion, kGitCommit);
}

// The child's environment: ours, with OMP_WAIT_POLICY=passive unless set (several runs share
// the cores: spinning OpenMP threads would slow every other run down).
std::vector<std::string> child_environment() {
  std::vector<std::string> env;
  bool has_wait = false;
  for (char** e = environ; e && *e; ++e) {
    env.emplace_back(*e);
    if (std::strncmp(*e, "OMP_WAIT_POLICY=", 16) == 0) has_wait = true;
  }
  if (!has_wait) env.emplace_back("OMP_WAIT_POLICY=passive");
  return env;
}

// The descriptor number at which a child finds its run folder's lock (`--held-lock-fd 3`).
constexpr int kChildLockFd = 3;

// Starts argv with its output in `log`, the run folder's lock `lock_fd` at kChildLockFd.
pid_t spawn(const std::vector<std::string>& args, const fs::path& log, const std::vector<std::string>& extra_env,
            int lock_fd) {
  std::vector<char*> argv, envp;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  static const std::vector<std::string> env = child_environment();
  for (const auto& e : env) envp.push_back(const_cast<char*>(e.c_str()));
  for (const auto& e : extra_env) envp.push_back(const_cast<char*>(e.c_str()));
  envp.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  const int from = lock_fd == kChildLockFd ? ::fcntl(lock_fd, F_DUPFD_CLOEXEC, kChildLockFd + 1) : lock_fd;
  posix_spawn_file_actions_adddup2(&fa, from, kChildLockFd);  // dup2: no close-on-exec
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&fa);
  if (from != lock_fd) ::close(from);
  if (rc != 0) throw std::runtime_error(fmt::format("cannot start {}: {}", args[0], std::strerror(rc)));
  return pid;
}

// CPU seconds a running child has used (user + system, from /proc/<pid>/stat), -1 if unknown.
double child_cpu_seconds(pid_t pid) {
  std::ifstream in(fmt::format("/proc/{}/stat", pid));
  std::string stat((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto close = stat.rfind(')');  // the command name may hold spaces
  if (close == std::string::npos) return -1;
  std::istringstream rest(stat.substr(close + 2));
  std::string field;
  double utime = -1, stime = -1;
  for (int k = 3; rest >> field; ++k) {  // fields 14 and 15 (1-based): utime, stime in clock ticks
    if (k == 14) utime = std::atof(field.c_str());
    if (k == 15) {
      stime = std::atof(field.c_str());
      break;
    }
  }
  return utime < 0 || stime < 0 ? -1 : (utime + stime) / double(sysconf(_SC_CLK_TCK));
}

// Fills r from the folder's summary.json (after a run or for a reuse).
void read_back(RunResult& r) {
  r.summary = read_json(fs::path(r.folder) / "summary.json");
  const std::string problem = r.summary.is_null() ? "" : summary_problem(r.summary);
  if (!problem.empty()) r.summary = nullptr;
  r.run_status = r.summary.is_object() ? run_status_named(r.summary.value("status", "")) : std::nullopt;
  if (!problem.empty()) {
    r.status = "error";
    r.message = fmt::format("{}/summary.json is not a run's summary: {}", r.folder, problem);
  } else if (r.run_status) {
    r.status = name_of(*r.run_status);
    r.stop_cause = stop_cause_named(r.summary.value("stop_cause", "none")).value_or(StopCause::none);
    r.message = r.summary.value("diagnosis", std::string());
  } else {
    r.status = "error";
    r.summary = nullptr;
    r.message = last_line(fs::path(r.folder) / "run.log");
  }
}

}  // namespace

int available_cores() {
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
  const long n = sysconf(_SC_NPROCESSORS_ONLN);
  return n > 0 ? int(n) : 1;
}

std::string resolved_inputs(const RunRequest& r) { return resolved_text(load_case(r.case_path, r.overrides)); }

// Reuse a result of the same inputs in the pool: a summary that completed or blew up; a crash
// (internal error, signal); a run stopped at a time limit at least as long as this one's, or
// out of the same step budget. True when r was filled from it.
bool reuse_pool_result(const RunRequest& req, const RunnerOptions& opt, RunResult& r) {
  const fs::path dir(r.folder);
  const nlohmann::json inputs = read_json(dir / "study_inputs.json");
  if (opt.force || !inputs.is_object() || inputs.value("hash", "") != r.hash) return false;
  nlohmann::json last = read_json(dir / "harness_result.json");
  if (!last.is_object()) last = nlohmann::json::object();
  read_back(r);
  const int code = last.value("exit_code", -1);
  const bool timed_out =
      last.value("timed_out", false) && opt.timeout_s > 0 && last.value("timeout_s", 0.0) >= opt.timeout_s;
  const bool stalled = last.value("stalled", false) && last.value("step_budget", 0L) == req.step_budget;
  const bool crashed = !r.run_status && (code == 1 || code > 128) && !last.value("timed_out", false);
  if (!(finished(r.run_status) || crashed || timed_out || stalled)) return false;
  r.reused = true;
  r.exit_code = crashed || timed_out || stalled ? code : exit_code_of(*r.run_status);
  r.timed_out = timed_out;
  r.stalled = stalled;
  if (timed_out || stalled) {
    r.status = timed_out ? "timed_out" : "stalled";
    r.message = last.value("message", r.message);
  }
  return true;
}

// A child ended: its exit code, its summary, and the harness's verdict (timed out, stalled),
// recorded in harness_result.json for reuse.
void record_child_end(const RunRequest& req, const RunnerOptions& opt, int wstatus, RunResult& r) {
  r.exit_code = WIFEXITED(wstatus) ? WEXITSTATUS(wstatus) : 128 + WTERMSIG(wstatus);
  read_back(r);
  if (r.timed_out) {
    r.status = "timed_out";
    r.message =
        fmt::format("stopped by the harness after {:g} s of CPU (the study's limit); {}", opt.timeout_s, r.message);
  }
  if (req.step_budget > 0 && r.run_status == RunStatus::interrupted && r.stop_cause == StopCause::step_budget) {
    r.stalled = true;
    r.status = "stalled";
    r.message = fmt::format("still short of t_end after {} steps (the study's budget): the time step collapsed",
                            req.step_budget);
  }
  const nlohmann::json res{{"exit_code", r.exit_code}, {"timed_out", r.timed_out},       {"timeout_s", opt.timeout_s},
                           {"stalled", r.stalled},     {"step_budget", req.step_budget}, {"seconds", r.seconds},
                           {"message", r.message}};
  write_file((fs::path(r.folder) / "harness_result.json").string(), res.dump(2) + "\n");
}

// A folder whose lock another process holds: neither run, nor reused, nor deleted.
void mark_locked(RunResult& r, const std::string& who) {
  r.status = "locked";
  r.exit_code = -1;
  r.message = fmt::format(
      "its run folder is in use by another run ({} holds {}/.nappe.lock): not run, not deleted; run the study "
      "again once it has ended",
      who, r.folder);
}

// Starts `nappe run` for a request in its folder under the folder's lock (taken here unless
// the caller holds it: `lock` keeps it until the child's end is recorded), the earlier files
// moved into .previous, the inputs recorded beside it. No child when another process holds
// the lock (r: locked), a result of these inputs came meanwhile (r: reused), or the lock file
// is refused (r: error).
std::optional<pid_t> start_child(const RunRequest& req, RunResult& r, const RunnerOptions& opt, const std::string& exe,
                                 const std::string& resolved, OutputLock& lock) {
  const fs::path dir(r.folder);
  int fd = opt.held_lock_fd;
  try {
    if (fd < 0) {
      std::string who;
      lock = lock_run_folder(r.folder, false, &who);
      if (!lock.held()) {
        mark_locked(r, who);
        return std::nullopt;
      }
      fd = lock.fd();
      if (reuse_pool_result(req, opt, r)) return std::nullopt;  // done meanwhile by another study
    }
    move_aside(r.folder, {});  // a stale or partial run of the same inputs: kept in .previous
  } catch (const std::exception& e) {
    r.status = "error";
    r.exit_code = -1;
    r.message = fmt::format("run folder {}: {}", r.folder, e.what());
    return std::nullopt;
  }
  const nlohmann::json j{{"hash", r.hash},
                         {"case_path", req.case_path},
                         {"overrides", req.overrides},
                         {"nappe", {{"version", kVersion}, {"commit", kGitCommit}}},
                         {"resolved", resolved}};
  write_file((dir / "study_inputs.json").string(), j.dump(2) + "\n");
  std::vector<std::string> args{exe,
                                "run",
                                req.case_path,
                                "--out",
                                r.folder,
                                "--quiet",
                                "--held-lock-fd",
                                fmt::format("{}", kChildLockFd),
                                "--threads",
                                std::to_string(opt.threads)};
  for (const auto& o : req.overrides) {
    args.push_back("--set");
    args.push_back(o);
  }
  std::vector<std::string> env;
  if (req.step_budget > 0) env.push_back(fmt::format("NAPPE_STOP_AFTER_STEPS={}", req.step_budget));
  return spawn(args, dir / "run.log", env, fd);
}

// None finished: stop the runs over their CPU time (SIGTERM, then SIGKILL 10 s later).
void stop_runs_over_time(const std::map<pid_t, std::pair<std::size_t, Clock::time_point>>& running,
                         std::map<pid_t, Clock::time_point>& killed, std::vector<RunResult>& out,
                         const RunnerOptions& opt) {
  const auto now = Clock::now();
  for (const auto& [p, job] : running) {
    RunResult& r = out[job.first];
    if (!r.timed_out) {
      const double cpu = child_cpu_seconds(p);  // CPU, not wall: a loaded machine is no reason to stop
      if (cpu > opt.timeout_s) {
        r.timed_out = true;
        kill(p, SIGTERM);
        killed[p] = now;
      }
    } else if (std::chrono::duration<double>(now - killed[p]).count() > 10) {
      kill(p, SIGKILL);  // it did not stop within 10 s of SIGTERM
    }
  }
}

namespace {

// CPU seconds per unit of resolve_request's cost estimate (estimated particles x estimated
// steps, N t_end c0 / (cfl h)), from recorded one-thread runs of bench/results.json: the weir
// to 1 s at 2 cm (8.73 CPU-s for 8.31e6 units: 1.05e-6) and at 1 cm (70.9 CPU-s for 5.80e7:
// 1.22e-6). The README's "Progress of a study" says how it is used.
constexpr double kCpuSecondsPerCostUnit = 1.1e-6;

// run_all's progress lines: one per request as it is settled (reused, pending, failed to
// resolve, or its run ended), with the diagnosis of one that did not complete; after each run
// that ran, the study's own progress: runs done of those to run, CPU seconds so far and the
// estimate of the rest (the cost estimate of each run, scaled by what the runs done so far
// took against their estimate).
class ProgressLines {
 public:
  ProgressLines(const std::vector<RunRequest>& reqs, const std::vector<RunResult>& out, bool quiet)
      : reqs_(reqs), out_(out), quiet_(quiet), cost_(reqs.size(), 0.0) {}
  // The runs to do, with their estimated cost: the study's estimate, said once.
  void plan(const std::vector<std::pair<double, std::size_t>>& todo) {
    for (const auto& [cost, i] : todo) cost_[i] = cost;
    to_run_ = todo.size();
    start_ = Clock::now();
    for (const auto& t : todo) cost_left_ += t.first;
    if (quiet_ || todo.empty()) return;
    std::printf("%zu of %zu runs to run, estimated %.0f CPU-s in all\n", to_run_, reqs_.size(),
                cost_left_ * kCpuSecondsPerCostUnit);
    std::fflush(stdout);
  }
  void report(std::size_t i) {
    ++done_;
    const RunResult& r = out_[i];
    const bool ran = cost_[i] > 0 && r.seconds > 0;  // a child ran (not locked, not reused meanwhile)
    cost_left_ -= cost_[i];
    if (ran) {
      ++ran_;
      const double cpu = r.summary.is_object() ? r.summary.value("cpu_seconds", 0.0) : 0.0;
      if (cpu > 0) {
        cpu_ += cpu;
        cost_measured_ += cost_[i];
      }
    }
    if (quiet_) return;
    std::string what = r.reused ? "reused" : r.status == "pending" ? "to run" : fmt::format("{:.1f} s", r.seconds);
    std::printf("[%zu/%zu] %-40s %-10s %-8s %s\n", done_, reqs_.size(), reqs_[i].label.c_str(), r.status.c_str(),
                what.c_str(), fs::path(r.folder).filename().c_str());
    if (!r.message.empty() && (r.run_status != RunStatus::completed || r.timed_out || r.stalled))
      std::printf("        %s\n", r.message.c_str());
    if (ran) {  // the pace so far (CPU-s per wall second, all runs at once together) gives the wall time
      const double rate = cost_measured_ > 0 ? cpu_ / cost_measured_ : kCpuSecondsPerCostUnit;
      const double cpu_left = std::max(0.0, cost_left_) * rate;
      const double wall = std::chrono::duration<double>(Clock::now() - start_).count();
      std::printf(
          "        study: %zu of %zu runs done, %.0f CPU-s so far, about %.0f CPU-s to go (~%.0f s at this pace)\n",
          ran_, to_run_, cpu_, cpu_left, cpu_ > 0 ? cpu_left * wall / cpu_ : 0.0);
    }
    std::fflush(stdout);
  }

 private:
  const std::vector<RunRequest>& reqs_;
  const std::vector<RunResult>& out_;
  const bool quiet_;
  std::vector<double> cost_;  // estimated cost of each run to run (0: settled without a run)
  std::size_t done_ = 0, ran_ = 0, to_run_ = 0;
  double cost_left_ = 0, cost_measured_ = 0, cpu_ = 0;
  Clock::time_point start_ = Clock::now();
};

// One request resolved: its resolved inputs (`text`), hash and folder, and settled when it
// needs no run: a case that does not load (error), a result of the same inputs in the pool or
// in an --adopt folder (reused). Else the estimated cost of its run, particles x steps:
// N t_end c0 / (cfl h) (with --dry-run it is also settled: pending).
std::optional<double> resolve_request(const RunRequest& req, const RunnerOptions& opt, const AdoptIndex& adoptable,
                                      std::string& text, RunResult& r) {
  Case c;
  try {
    c = load_case(req.case_path, req.overrides);
    text = resolved_text(c);
  } catch (const std::exception& e) {
    r.status = "error";
    r.exit_code = 2;
    r.message = e.what();
    return std::nullopt;
  }
  r.hash = inputs_hash(text);
  r.folder = (fs::absolute(opt.pool) / (c.name + "-" + r.hash)).string();
  if (std::string who; opt.held_lock_fd < 0 && run_folder_in_use(r.folder, &who)) {
    mark_locked(r, who);  // another run is writing it: its files are no result yet
    return std::nullopt;
  }
  if (reuse_pool_result(req, opt, r)) return std::nullopt;
  if (auto a = adoptable.by_hash.find(r.hash); a != adoptable.by_hash.end() && !opt.force) {
    r.folder = fs::absolute(a->second).string();
    read_back(r);
    r.reused = true;
    r.exit_code = r.run_status ? exit_code_of(*r.run_status) : kInternalError;
    return std::nullopt;
  }
  const std::string why = opt.force ? "" : not_adopted_because(adoptable, text);
  if (opt.dry_run) {
    r.status = "pending";  // settled, but its cost is the dry run's estimate
    r.message = why;
  } else if (!why.empty() && !opt.quiet) {
    std::printf("%s: %s\n", req.label.c_str(), why.c_str());
  }
  return estimate_particle_count(c) * c.t_end * c.effective_c0() / (c.effective_cfl() * c.h());
}

// The runs to do, (estimated cost, index), the most expensive first (so that a long run does
// not start last), `jobs` child processes at a time; each child's end recorded as it comes.
void run_children(std::vector<std::pair<double, std::size_t>> todo, const std::vector<RunRequest>& reqs,
                  const std::vector<std::string>& texts, const RunnerOptions& opt, std::vector<RunResult>& out,
                  ProgressLines& progress) {
  const std::string exe = self_exe();
  std::stable_sort(todo.begin(), todo.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::map<pid_t, std::pair<std::size_t, Clock::time_point>> running;  // index, start
  std::map<pid_t, Clock::time_point> killed;                           // when SIGTERM was sent
  std::size_t next = 0;
  std::map<pid_t, OutputLock> locks;  // each child's run folder
  while (next < todo.size() || !running.empty()) {
    while (next < todo.size() && int(running.size()) < std::max(1, opt.jobs)) {
      const std::size_t i = todo[next++].second;
      OutputLock lock;
      if (const std::optional<pid_t> pid = start_child(reqs[i], out[i], opt, exe, texts[i], lock)) {
        running[*pid] = {i, Clock::now()};
        locks[*pid] = std::move(lock);
      } else {
        progress.report(i);
      }
    }
    if (running.empty()) continue;
    int wstatus = 0;
    const pid_t pid = waitpid(-1, &wstatus, opt.timeout_s > 0 ? WNOHANG : 0);
    if (pid == 0) {  // none finished: stop the runs over their CPU time, then look again shortly
      stop_runs_over_time(running, killed, out, opt);
      usleep(100000);
      continue;
    }
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
    }
    auto it = running.find(pid);
    if (it == running.end()) continue;
    const auto [i, t0] = it->second;
    running.erase(it);
    RunResult& r = out[i];
    r.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    record_child_end(reqs[i], opt, wstatus, r);
    locks.erase(pid);  // the end recorded: the folder is free
    progress.report(i);
  }
}

}  // namespace

std::vector<RunResult> run_all(const std::vector<RunRequest>& reqs, const RunnerOptions& opt) {
  std::vector<RunResult> out(reqs.size());
  ProgressLines progress(reqs, out, opt.quiet);
  const AdoptIndex adoptable = adoptable_runs(opt);
  // 1. Resolve every request: hash, folder, reuse; estimate the cost of the others.
  std::vector<std::pair<double, std::size_t>> todo;  // (estimated cost, index)
  std::vector<std::string> texts(reqs.size());
  for (std::size_t i = 0; i < reqs.size(); ++i) {
    const std::optional<double> cost = resolve_request(reqs[i], opt, adoptable, texts[i], out[i]);
    if (cost) todo.emplace_back(*cost, i);
    if (!cost || opt.dry_run) progress.report(i);
  }
  progress.plan(todo);  // the estimate of the runs to run (also of a dry run's)
  if (opt.dry_run) return out;
  // 2. Run them.
  run_children(std::move(todo), reqs, texts, opt, out, progress);
  return out;
}

}  // namespace nappe::harness
