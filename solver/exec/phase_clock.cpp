#include "exec/phase_clock.hpp"

namespace nappe {

PhaseClock &phase_clock() {
  static PhaseClock clock;
  return clock;
}

}  // namespace nappe
