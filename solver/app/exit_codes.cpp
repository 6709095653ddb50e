#include "app/exit_codes.hpp"

#include <cstdio>
#include <exception>
#include <new>
#include <string>
#include <string_view>

#include <fmt/format.h>

#include "harness/study_spec.hpp"
#include "io/checked_file.hpp"
#include "io/memory_limit.hpp"
#include "model/case_error.hpp"
#include "run/run_status.hpp"

namespace nappe {

int exit_code_for_current_exception(const std::string& context) {
  const std::string where = context.empty() ? "" : context + ": ";
  const auto say = [&](std::string_view kind, std::string_view what) {
    // One printable line (model/case_error.hpp): what() of any exception may hold a newline.
    const std::string line = "nappe: error: " + printable(where + std::string(kind) + std::string(what)) + "\n";
    std::fwrite(line.data(), 1, line.size(), stderr);
  };
  try {
    throw;
  } catch (const std::bad_alloc&) {  // past the up-front size check (a limit lowered since, a rough estimate)
    const MemoryLimit m = memory_limit();
    say("", fmt::format("out of memory: the run needs more than this process may use ({:.3g} GiB, {}); use a larger dx "
                        "or raise the limit",
                        m.bytes / double(1 << 30), m.source));
    return kBadInput;
  } catch (const harness::StudyError& e) {
    say("", e.what());
    return kBadInput;
  } catch (const CaseError& e) {
    say("", e.what());
    return kBadInput;
  } catch (const WriteError& e) {  // a full disk, an unwritable file: the outputs are not whole
    say("", e.what());
    return kWriteFailed;
  } catch (const std::exception& e) { say("internal error: ", e.what()); } catch (...) {
    say("internal error: ", "unknown exception");
  }
  return kInternalError;
}

}  // namespace nappe
