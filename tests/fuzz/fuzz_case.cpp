// libFuzzer target for what `nappe run` does with a case file before its first step:
// bytes -> parse_case_string -> build_scene -> the probes (make_probe) -> the neighbour grid.
// A CaseError is the expected answer to a bad input; a crash, a sanitizer report, any other
// exception, a hang, an allocation of gigabytes, or a scene with non-finite or non-positive
// particle data is a finding.
//
// Built two ways: with clang and -fsanitize=fuzzer from tests/fuzz/CMakeLists.txt (the
// nightly `fuzz.case_file` test), and with the main build's compiler as part of
// nappe_fuzz_replay (replay_main.cpp), which feeds the regression corpus through the same
// function in the fast tests.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "geometry/scene.hpp"
#include "input/case_file.hpp"
#include "particles/neighbour_grid.hpp"
#include "probes/probe.hpp"

namespace {

[[noreturn]] void finding(const char* what) {
  std::fprintf(stderr, "fuzz_case: finding: %s\n", what);
  std::abort();
}

// What `nappe run` does before it allocates: refuse what its memory estimate refuses. The
// fuzzer also skips scenes above 1e5 particles, and regions whose bounding boxes hold more
// than 1e7 lattice points (build_scene visits each once; it refuses above 1e9 itself), so
// that one input takes milliseconds.
bool too_big(const nappe::Case& c) {
  const double n = nappe::estimate_particle_count(c);
  if (n > 1e5) return true;  // NaN goes on, as in main.cpp
  const auto lattice_points = [&](const nappe::Polygon& p) {
    double x0, y0, x1, y1;
    p.bounds(x0, y0, x1, y1);
    return ((x1 - x0) / c.dx + 1) * ((y1 - y0) / c.dx + 1);
  };
  for (const auto& w : c.water)
    if (lattice_points(w.shape) > 1e7) return true;
  for (const auto& s : c.solids)
    if (lattice_points(s.shape) > 1e7) return true;
  return false;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 16 * 1024) return 0;  // case files are small; long inputs only slow the search
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const nappe::Case c = nappe::parse_case_string(text, "fuzz.toml");
    if (too_big(c)) return 0;
    const nappe::TaitEOS eos{c.rho0, c.effective_c0(), c.gamma};
    const nappe::Scene s = nappe::build_scene(c, eos);
    const nappe::Particles& ps = s.particles;
    for (std::size_t i = 0; i < ps.size(); ++i) {
      if (!std::isfinite(ps.x[i]) || !std::isfinite(ps.y[i]) || !std::isfinite(ps.u[i]) || !std::isfinite(ps.v[i]))
        finding("a particle with a non-finite position or velocity");
      if (!(ps.rho[i] > 0) || !std::isfinite(ps.rho[i]) || !(ps.m[i] > 0) || !std::isfinite(ps.m[i]))
        finding("a particle with a non-finite or non-positive density or mass");
    }
    for (const auto& spec : c.probes) nappe::make_probe(spec, c);
    nappe::Particles copy = ps;  // the grid sorts the store
    nappe::NeighbourGrid grid;
    grid.rebuild(copy, s.support + 0.2 * s.h);  // the cells of run_case
  } catch (const nappe::CaseError&) {
    // the expected answer to a bad input
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz_case: finding: exception other than CaseError: %s\n", e.what());
    std::abort();
  }
  return 0;
}
