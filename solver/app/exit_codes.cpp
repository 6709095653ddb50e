#include "app/exit_codes.hpp"

#include <cstdio>
#include <exception>

#include "harness/study_spec.hpp"
#include "io/checked_file.hpp"
#include "model/case_error.hpp"
#include "run/run_status.hpp"

namespace nappe {

int exit_code_for_current_exception(const std::string& context) {
  const std::string where = context.empty() ? "" : context + ": ";
  const auto say = [&](const char* kind, const char* what) {
    std::fprintf(stderr, "nappe: error: %s%s%s\n", where.c_str(), kind, what);
  };
  try {
    throw;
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
