#pragma once
// Extra `nappe` subcommands register themselves here from their own file (app/*_command.cpp),
// so that adding a command never means editing main.cpp.
#include <functional>
#include <vector>

#include <CLI/CLI.hpp>

namespace nappe {

struct CommandEntry {
  CLI::App* sub = nullptr;
  std::function<int()> run;  // called when `sub` was parsed; returns the exit code
};

// `add` adds a subcommand to the app and returns how to run it.
using CommandFactory = std::function<CommandEntry(CLI::App&)>;

inline std::vector<CommandFactory>& command_registry() {
  static std::vector<CommandFactory> r;
  return r;
}
inline bool register_command(CommandFactory f) {
  command_registry().push_back(std::move(f));
  return true;
}

// Resolves a case argument (path, folder or bundled name) to a case file path.
std::string resolve_case(const std::string& arg);

}  // namespace nappe
