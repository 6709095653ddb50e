#pragma once
// What the runner (runner.cpp) reads of run folders, shared with the --adopt index
// (run_files.cpp): JSON files, the resolved case without comments, the build line of the
// inputs hash, and whether a summary.json is fit to be a row of a study.
#include <filesystem>
#include <istream>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "harness/runner.hpp"
#include "run/run_status.hpp"

namespace nappe::harness {

// The file's JSON, or null when it is missing or not JSON.
nlohmann::json read_json(const std::filesystem::path& p);

// The resolved TOML without its comment lines (the first names the source path: not an input).
std::string strip_comments(std::istream& in);

// The solver build that ran a case: the last line of the text the inputs hash is taken of.
std::string build_line(const std::string& version, const std::string& commit);

// A run that produced a result: it completed or blew up (an interrupted run has not finished).
bool finished(std::optional<RunStatus> s);

// What makes a summary.json unfit for a study's table ("" when it is fit): not an object, a
// status that is not a string, metrics that are not numbers (or null), or the tables the
// study reads of another type: a file edited by hand is no result.
std::string summary_problem(const nlohmann::json& s);

// Why no adopted run fits a request when one of them ran the same case, or the same case name at
// the same dx: another build, or these keys differ ("" when none of them is such a run).
std::string not_adopted_because(const AdoptIndex& index, const std::string& resolved);

}  // namespace nappe::harness
