// Run folders as files (run_files.hpp): JSON, the resolved case, the inputs hash, the
// --adopt index and why a run there is not adopted.
#include "harness/run_files.hpp"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "version.hpp"

namespace nappe::harness {

namespace fs = std::filesystem;

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  if (!in) return nullptr;
  try {
    return nlohmann::json::parse(in);
  } catch (const std::exception&) { return nullptr; }
}

std::string strip_comments(std::istream& in) {
  std::string line, text;
  while (std::getline(in, line))
    if (line.rfind("#", 0) != 0) text += line + "\n";
  return text;
}

std::string build_line(const std::string& version, const std::string& commit) {
  return fmt::format("# nappe {} {}\n", version, commit);
}

bool finished(std::optional<RunStatus> s) { return s == RunStatus::completed || s == RunStatus::blew_up; }

std::string summary_problem(const nlohmann::json& s) {
  if (!s.is_object()) return "not a JSON object";
  if (!s.contains("status") || !s["status"].is_string()) return "no status";
  if (s.contains("metrics")) {
    if (!s["metrics"].is_object()) return "'metrics' is not an object";
    for (const auto& [k, v] : s["metrics"].items())
      if (!v.is_number() && !v.is_null()) return fmt::format("metric '{}' is not a number", k);
  }
  for (const char* k : {"particles", "outcome", "scheme"})
    if (s.contains(k) && !s[k].is_object()) return fmt::format("'{}' is not an object", k);
  for (const char* k : {"dx", "h", "t_end", "wall_seconds", "cpu_seconds", "steps", "threads"})
    if (s.contains(k) && !s[k].is_number()) return fmt::format("'{}' is not a number", k);
  if (s.contains("checks") && !s["checks"].is_array()) return "'checks' is not an array";
  return "";
}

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
    // A run folder that is a symlink is followed (a loop ends at the depth limit).
    for (auto it = fs::recursive_directory_iterator(top, fs::directory_options::follow_directory_symlink, ec);
         !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
      if (it.depth() > 3 || it->path().filename() == ".previous") {  // .previous: runs set aside, not results
        it.disable_recursion_pending();
        continue;
      }
      std::error_code file_ec;  // a symlink loop or a dangling link in the tree is not a run: skipped
      if (it->path().filename() != "summary.json" || !it->is_regular_file(file_ec)) continue;
      std::error_code canon_ec;  // the folder itself, not the link to it: the table names where the run is
      const fs::path real = fs::canonical(it->path().parent_path(), canon_ec);
      const std::string folder = canon_ec ? it->path().parent_path().string() : real.string();
      const nlohmann::json sm = read_json(it->path());
      if (!summary_problem(sm).empty() || !finished(run_status_named(sm.value("status", "")))) continue;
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

}  // namespace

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

}  // namespace nappe::harness
