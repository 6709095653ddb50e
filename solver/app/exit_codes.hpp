#pragma once
// How a command that ended with an exception exits: one line on stderr, then the exit code
// of run/run_status.hpp that the exception's kind decides: bad input (a case, study or
// manifest file: CaseError, StudyError) kBadInput, an output that could not be written
// (WriteError) kWriteFailed, memory exhausted past the up-front size check (std::bad_alloc:
// a case too large for the limit, io/memory_limit.hpp) kBadInput, anything else (a bug)
// kInternalError. The line is printable: control characters (a NUL or newline from a key)
// appear as \xNN. Every subcommand ends its catch block with it, so the mapping lives here once.
#include <string>

namespace nappe {

// Call only while an exception is being handled (inside a catch block): it rethrows it to
// find its kind. `context`: a prefix for the message (e.g. the subcommand), or empty.
int exit_code_for_current_exception(const std::string& context = "");

}  // namespace nappe
