// libFuzzer target for what `nappe run --resume` does with a restart file before the first
// step: bytes -> parse_checkpoint (run/checkpoint) -> validate_restart against the case
// (run/restart_validation). A CaseError is the expected answer to a bad file; a crash, a
// sanitizer report, any other exception, an allocation of gigabytes, or a state that passes
// validation with a non-finite or out-of-domain particle is a finding.
//
// The checksum would stop nearly every mutation at the first check, so the first byte picks
// what the rest means: 0 raw bytes (the checksum as given); 1 edits (offset, byte) to a valid
// restart image of a small case, then re-check-summed; 2 that image cut to a length, or
// grown by the input, then re-check-summed. The image is written once, by write_checkpoint,
// from the case's initial state.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <unistd.h>

#include "geometry/scene.hpp"
#include "input/case_file.hpp"
#include "io/fnv1a.hpp"
#include "run/checkpoint.hpp"
#include "run/restart_validation.hpp"

namespace {

using namespace nappe;

[[noreturn]] void finding(const char* what) {
  std::fprintf(stderr, "fuzz_restart: finding: %s\n", what);
  std::abort();
}

constexpr const char* kCase = R"(name = "fuzz_restart"
[discretisation]
dx = 0.1
[time]
t_end = 0.1
output_interval = 0.02
[[solid]]
rect = [-0.3, -0.3, 1.3, 0.0]
[[water]]
rect = [0.0, 0.0, 0.5, 0.3]
)";

struct World {
  Case c = parse_case_string(kCase, "fuzz_restart.toml");
  TaitEOS eos{c.rho0, c.effective_c0(), c.gamma};
  Scene scene = build_scene(c, eos);
  std::vector<double> events{0.02, 0.04, 0.06, 0.08, 0.1};
  std::string dir, image;
  World() {
    dir = (std::filesystem::temp_directory_path() / ("nappe_fuzz_restart_" + std::to_string(::getpid()))).string();
    std::filesystem::create_directories(dir);
    std::ofstream(dir + "/probes.csv").flush();  // empty: csv_bytes = 0
    Checkpoint ck;
    ck.case_fingerprint = case_fingerprint(c);
    ck.csv_hash = fnv1a(nullptr, 0);
    ck.particles = scene.particles;
    write_checkpoint(restart_path(dir), ck);
    std::ifstream in(restart_path(dir), std::ios::binary);
    image.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
};

std::string with_checksum(std::string body) {
  const std::uint64_t h = fnv1a(body.data(), body.size());
  body.append(reinterpret_cast<const char*>(&h), sizeof h);
  return body;
}

std::string input_bytes(const World& w, const std::uint8_t* data, std::size_t size) {
  const std::string body = w.image.substr(0, w.image.size() - 8);
  switch (data[0] % 3) {
    case 0:
      return std::string(reinterpret_cast<const char*>(data + 1), size - 1);
    case 1: {
      std::string b = body;
      for (std::size_t k = 1; k + 4 < size; k += 5) {
        std::uint32_t at;
        std::memcpy(&at, data + k, 4);
        b[at % b.size()] = static_cast<char>(data[k + 4]);
      }
      return with_checksum(b);
    }
    default: {
      std::uint32_t len = 0;
      if (size >= 5) std::memcpy(&len, data + 1, 4);
      std::string b = body.substr(0, len % (body.size() + 1));
      if (size > 5) b.append(reinterpret_cast<const char*>(data + 5), size - 5);
      return with_checksum(b);
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const World w;
  if (size == 0 || size > 64 * 1024) return 0;
  const std::string bytes = input_bytes(w, data, size);
  try {
    const Checkpoint ck = parse_checkpoint(bytes, "fuzz_restart.bin");
    validate_restart(ck, w.c, w.scene.particles, w.scene, w.events, w.dir);
    for (std::size_t i = 0; i < ck.particles.size(); ++i) {
      const Particles& ps = ck.particles;
      if (!std::isfinite(ps.x[i]) || !std::isfinite(ps.y[i]) || !(ps.rho[i] > 0))
        finding("a validated restart state with a non-finite position or a density <= 0");
      if (ps.kind[i] == Kind::fluid && !w.scene.in_domain(ps.x[i], ps.y[i]))
        finding("a validated fluid particle outside the domain");
    }
  } catch (const CaseError&) {
    // the expected answer to a bad file
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz_restart: finding: exception other than CaseError: %s\n", e.what());
    std::abort();
  }
  return 0;
}
