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
#include <iterator>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <utility>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "geometry/scene.hpp"
#include "input/case_file.hpp"
#include "io/checked_file.hpp"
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

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  if (!in) return nullptr;
  try {
    return nlohmann::json::parse(in);
  } catch (const std::exception&) { return nullptr; }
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

// The resolved TOML without its comment lines (the first names the source path: not an input).
std::string strip_comments(std::istream& in) {
  std::string line, text;
  while (std::getline(in, line))
    if (line.rfind("#", 0) != 0) text += line + "\n";
  return text;
}

// The solver build that ran a case: the last line of the text the inputs hash is taken of.
std::string build_line(const std::string& version, const std::string& commit) {
  return fmt::format("# nappe {} {}\n", version, commit);
}

// What the inputs hash is taken of: the resolved case and the solver's version and commit.
std::string resolved_text(const Case& c) {
  std::istringstream in(resolved_toml(c));
  return strip_comments(in) + build_line(kVersion, kGitCommit);
}

// A run that produced a result: it completed or blew up (an interrupted run has not finished).
bool finished(std::optional<RunStatus> s) { return s == RunStatus::completed || s == RunStatus::blew_up; }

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

pid_t spawn(const std::vector<std::string>& args, const fs::path& log, const std::vector<std::string>& extra_env) {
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
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&fa);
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
  r.run_status = r.summary.is_object() ? run_status_named(r.summary.value("status", "")) : std::nullopt;
  if (r.run_status) {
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

std::string folder_hash(const std::string& folder) {
  const nlohmann::json s = read_json(fs::path(folder) / "summary.json");
  std::ifstream in(fs::path(folder) / "case.toml");
  if (!s.is_object() || !in) return "";
  return inputs_hash(strip_comments(in) + build_line(s.value("version", ""), s.value("commit", "")));
}

std::string inputs_hash(const std::string& text) {
  std::uint64_t h = 1469598103934665603ULL;  // FNV-1a, 64 bit: stable across builds and machines
  for (unsigned char ch : text) {
    h ^= ch;
    h *= 1099511628211ULL;
  }
  return fmt::format("{:016x}", h);
}

// Run folders elsewhere (--adopt) by inputs hash: completed or blown-up runs only; each with its
// resolved case and build, to say why a run of the same case is not adopted (not_adopted_because).
AdoptIndex adoptable_runs(const RunnerOptions& opt) {
  AdoptIndex index;
  for (const auto& top : opt.adopt) {
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(top, ec); !ec && it != fs::recursive_directory_iterator();
         it.increment(ec)) {
      if (it.depth() > 3) {
        it.disable_recursion_pending();
        continue;
      }
      std::error_code file_ec;  // a symlink loop or a dangling link in the tree is not a run: skipped
      if (it->path().filename() != "summary.json" || !it->is_regular_file(file_ec)) continue;
      const std::string folder = it->path().parent_path().string();
      const nlohmann::json sm = read_json(it->path());
      if (!sm.is_object() || !finished(run_status_named(sm.value("status", "")))) continue;
      const std::string h = folder_hash(folder);
      if (h.empty()) continue;
      index.by_hash.emplace(h, folder);
      std::ifstream in(fs::path(folder) / "case.toml");
      const std::string build = fmt::format("nappe {} ({})", sm.value("version", "?"), sm.value("commit", "?"));
      index.runs.push_back({folder, build, strip_comments(in)});
    }
  }
  return index;
}

namespace {

// The lines of a resolved case as "[table] key = value" (each key with the table it sits in).
std::multiset<std::string> keyed_lines(const std::string& text) {
  std::multiset<std::string> out;
  std::istringstream in(text);
  std::string line, table;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    if (line.front() == '[') table = line;
    else out.insert(table + " " + line);
  }
  return out;
}

// The first line of the resolved case that starts with `key = ` ("" if none).
std::string line_of(const std::string& text, const std::string& key) {
  const auto at = text.find("\n" + key + " = ");
  return at == std::string::npos ? "" : text.substr(at + 1, text.find('\n', at + 1) - at - 1);
}

// The keys (with their table) of the lines in which two resolved cases differ, at most four.
std::string differing_keys(const std::string& a, const std::string& b) {
  const std::multiset<std::string> la = keyed_lines(a), lb = keyed_lines(b);
  std::vector<std::string> only;
  std::set_symmetric_difference(la.begin(), la.end(), lb.begin(), lb.end(), std::back_inserter(only));
  std::set<std::string> keys;
  for (const auto& l : only) keys.insert(l.substr(0, l.find(" = ")));
  std::vector<std::string> first(keys.begin(), std::next(keys.begin(), std::min<std::ptrdiff_t>(4, keys.size())));
  if (keys.size() > 4) first.emplace_back("...");
  return fmt::format("{}", fmt::join(first, ", "));
}

// Why no adopted run fits a request when one of them ran the same case, or the same case name at
// the same dx: another build, or these keys differ ("" when none of them is such a run).
std::string not_adopted_because(const AdoptIndex& index, const std::string& resolved) {
  const std::string line = build_line(kVersion, kGitCommit);
  const std::string case_only = resolved.substr(0, resolved.size() - line.size());
  for (const auto& r : index.runs)
    if (r.case_text == case_only)
      return fmt::format("not adopted: {} has the same resolved case but was run by {}, this is nappe {} ({})",
                         r.folder, r.build, kVersion, kGitCommit);
  const std::string name = line_of("\n" + case_only, "name"), dx = line_of(case_only, "dx");
  for (const auto& r : index.runs)
    if (!name.empty() && line_of("\n" + r.case_text, "name") == name && line_of(r.case_text, "dx") == dx)
      return fmt::format("not adopted: {} is this case at this dx, but its resolved case differs in: {}", r.folder,
                         differing_keys(r.case_text, case_only));
  return "";
}

}  // namespace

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

// Starts `nappe run` for a request in its (emptied) folder, with its inputs recorded beside it.
pid_t start_child(const RunRequest& req, const RunResult& r, const RunnerOptions& opt, const std::string& exe,
                  const std::string& resolved) {
  const fs::path dir(r.folder);
  std::error_code ec;
  fs::remove_all(dir, ec);  // a stale or partial run of the same inputs
  fs::create_directories(dir);
  const nlohmann::json j{{"hash", r.hash},
                         {"case_path", req.case_path},
                         {"overrides", req.overrides},
                         {"nappe", {{"version", kVersion}, {"commit", kGitCommit}}},
                         {"resolved", resolved}};
  write_file((dir / "study_inputs.json").string(), j.dump(2) + "\n");
  std::vector<std::string> args{exe,      "run",     req.case_path, "--out",
                                r.folder, "--quiet", "--threads",   std::to_string(opt.threads)};
  for (const auto& o : req.overrides) {
    args.push_back("--set");
    args.push_back(o);
  }
  std::vector<std::string> env;
  if (req.step_budget > 0) env.push_back(fmt::format("NAPPE_STOP_AFTER_STEPS={}", req.step_budget));
  return spawn(args, dir / "run.log", env);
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

// run_all's progress lines: one per request as it is settled (reused, pending, failed to
// resolve, or its run ended), with the diagnosis of one that did not complete.
class ProgressLines {
 public:
  ProgressLines(const std::vector<RunRequest>& reqs, const std::vector<RunResult>& out, bool quiet)
      : reqs_(reqs), out_(out), quiet_(quiet) {}
  void report(std::size_t i) {
    ++done_;
    if (quiet_) return;
    const RunResult& r = out_[i];
    std::string what = r.reused ? "reused" : r.status == "pending" ? "to run" : fmt::format("{:.1f} s", r.seconds);
    std::printf("[%zu/%zu] %-40s %-10s %-8s %s\n", done_, reqs_.size(), reqs_[i].label.c_str(), r.status.c_str(),
                what.c_str(), fs::path(r.folder).filename().c_str());
    if (!r.message.empty() && (r.run_status != RunStatus::completed || r.timed_out || r.stalled))
      std::printf("        %s\n", r.message.c_str());
    std::fflush(stdout);
  }

 private:
  const std::vector<RunRequest>& reqs_;
  const std::vector<RunResult>& out_;
  const bool quiet_;
  std::size_t done_ = 0;
};

// One request resolved: its resolved inputs (`text`), hash and folder, and settled when it
// needs no run: a case that does not load (error), a result of the same inputs in the pool or
// in an --adopt folder (reused), --dry-run (pending). Else the estimated cost of its run,
// particles x steps: N t_end c0 / (cfl h).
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
    r.status = "pending";
    r.message = why;
    return std::nullopt;
  }
  if (!why.empty() && !opt.quiet) std::printf("%s: %s\n", req.label.c_str(), why.c_str());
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
  while (next < todo.size() || !running.empty()) {
    while (next < todo.size() && int(running.size()) < std::max(1, opt.jobs)) {
      const std::size_t i = todo[next++].second;
      running[start_child(reqs[i], out[i], opt, exe, texts[i])] = {i, Clock::now()};
    }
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
    if (const std::optional<double> cost = resolve_request(reqs[i], opt, adoptable, texts[i], out[i]))
      todo.emplace_back(*cost, i);
    else progress.report(i);
  }
  // 2. Run them.
  run_children(std::move(todo), reqs, texts, opt, out, progress);
  return out;
}

}  // namespace nappe::harness
