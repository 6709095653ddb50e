#pragma once
// The stated limits on what one input may ask for. Each is far above what the bundled cases
// and studies use and far below what would exhaust memory, disk or patience; an input over
// one gets one error naming the key, the count it implies and the limit (exit code 2). The
// README ("Reliability") and `nappe keys` list them.
#include <cstdint>
#include <string>
#include <vector>

#include <fmt/format.h>

namespace nappe::limits {

// Output times (rows of probes.csv): t_end / output_interval. The weir to 10 s at 0.01 s
// writes 1 000; a million rows of ~30 columns is ~0.5 GB of CSV.
inline constexpr double kMaxOutputs = 1e6;
// VTK snapshots of a run (snapshot_interval, snapshot_times and the end together): the
// paper's figures need 7; ten thousand snapshots of the weir at 1 cm are ~60 GB.
inline constexpr double kMaxSnapshots = 1e4;
// Rows a probe keeps in memory and writes (jet_profile: times x bins of dx), and the numbers
// in one probe array (pressure points, jet times, front marks).
inline constexpr double kMaxProbeRows = 1e6;
inline constexpr std::size_t kMaxProbeArray = 10000;
// [[probe]], [[check]], [[water]], [[solid]] tables; points of one polygon (the self-
// intersection test is quadratic in them: 4096^2 / 2 segment pairs take ~50 ms).
inline constexpr std::size_t kMaxTables = 1000;
inline constexpr std::size_t kMaxPolygonPoints = 4096;
// Estimated bytes a run writes (snapshots: ~150 bytes per particle each; probes.csv: 17
// bytes per number): 64 GiB, and never more than the free space of the output folder.
inline constexpr double kMaxOutputBytes = 64.0 * (1ull << 30);
// Cells dx^2 of one [[boundary]] region (a buffer holds a particle per cell; the case checks
// sample it at dx/2): the weir's inlet buffer is 700, its sink 1 600.
inline constexpr double kMaxBoundaryCells = 1e7;
// Runs of one study (the product of its axes' lengths) and of one critical-CFL bisection.
inline constexpr double kMaxStudyRuns = 1000;
inline constexpr int kMaxBisectionRuns = 100;
// Cells of `nappe fv`'s mesh: interFoam needs ~1-2 kB per cell; 5e7 cells is ~100 GB.
inline constexpr double kMaxFvCells = 5e7;
// TOML nesting: dotted parts of one key or table header, and nested arrays / inline tables.
// The bundled files use at most 3; the TOML library recurses once per level.
inline constexpr int kMaxTomlDepth = 32;
// Sizes of input files read whole: a case or study file (the largest bundled is ~6 kB).
inline constexpr std::uint64_t kMaxTextFileBytes = 16ull << 20;

// One line per limit, for `nappe keys`.
inline std::vector<std::string> limit_docs() {
  return {
      fmt::format("output times (t_end / output_interval, rows of probes.csv)   at most {:g}", kMaxOutputs),
      fmt::format("VTK snapshots (snapshot_interval, snapshot_times, the end)   at most {:g}", kMaxSnapshots),
      fmt::format("probe rows (jet_profile: times x bins of dx)                 at most {:g}", kMaxProbeRows),
      fmt::format("numbers in one probe array                                   at most {}", kMaxProbeArray),
      fmt::format("[[water]], [[solid]], [[probe]], [[check]] tables, each      at most {}", kMaxTables),
      fmt::format("points of one polygon                                        at most {}", kMaxPolygonPoints),
      fmt::format("estimated output of a run (snapshots + probes.csv)           at most {:g} GiB and the free space",
                  kMaxOutputBytes / double(1ull << 30)),
      fmt::format("runs of one study (product of its axes)                      at most {:g}", kMaxStudyRuns),
      fmt::format("runs of one critical-CFL bisection (critical_cfl.max_runs)   at most {}", kMaxBisectionRuns),
      fmt::format("cells of the FV mesh (nappe fv)                              at most {:g}", kMaxFvCells),
      fmt::format("TOML nesting (dotted parts of a key, nested arrays/tables)   at most {}", kMaxTomlDepth),
      fmt::format("size of a case or study file                                 at most {} MiB",
                  kMaxTextFileBytes >> 20),
      std::string("particles (buffers and inflow included): about 400 bytes each (900 of address space), at most "
                  "80 % of the memory the process may use (physical, RLIMIT_AS, cgroup)"),
      fmt::format("cells dx^2 of one [[boundary]] region                        at most {:g}", kMaxBoundaryCells),
  };
}

}  // namespace nappe::limits
