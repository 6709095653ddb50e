#pragma once
// The one error of bad input: a message naming the file, the key (and line) and what is
// allowed. Thrown by the case reader (input/), the probes' and boundaries' own key checks,
// the study reader and the restart reader; `nappe` prints it as one line and exits 2.
#include <stdexcept>

namespace nappe {

struct CaseError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace nappe
