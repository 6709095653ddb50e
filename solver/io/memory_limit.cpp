#include "io/memory_limit.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <vector>

namespace nappe {

namespace {

constexpr double kNone = std::numeric_limits<double>::infinity();

// The cgroup limit files of this process and of its cgroups' parents (/proc/self/cgroup lines
// are "id:controllers:path"; id 0 is the v2 hierarchy).
void cgroup_limits(MemoryLimit& m) {
  std::ifstream self("/proc/self/cgroup");
  std::string line;
  while (std::getline(self, line)) {
    const auto a = line.find(':'), b = line.find(':', a + 1);
    if (a == std::string::npos || b == std::string::npos) continue;
    const std::string controllers = line.substr(a + 1, b - a - 1);
    std::string path = line.substr(b + 1);
    const bool v2 = line.compare(0, a, "0") == 0;
    if (!v2 && controllers.find("memory") == std::string::npos) continue;
    for (;;) {
      const std::vector<std::string> files =
          v2 ? std::vector<std::string>{"/sys/fs/cgroup" + path + "/memory.max",
                                        "/sys/fs/cgroup/unified" + path + "/memory.max"}
             : std::vector<std::string>{"/sys/fs/cgroup/memory" + path + "/memory.limit_in_bytes"};
      for (const std::string& file : files) {
        std::ifstream in(file);
        std::stringstream text;
        text << in.rdbuf();
        const double v = in ? cgroup_limit_bytes(text.str()) : kNone;
        if (v < m.bytes) m = {v, "the cgroup limit " + file};
      }
      if (path.empty() || path == "/") break;
      path = path.substr(0, path.rfind('/'));
    }
  }
}

}  // namespace

double cgroup_limit_bytes(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || !std::isfinite(v) || v <= 0 || v >= std::ldexp(1.0, 60)) return kNone;
  return v;
}

MemoryLimit memory_limit() {
  MemoryLimit m{double(sysconf(_SC_PHYS_PAGES)) * double(sysconf(_SC_PAGE_SIZE)), "physical memory"};
  rlimit as{};
  if (getrlimit(RLIMIT_AS, &as) == 0 && as.rlim_cur != RLIM_INFINITY && double(as.rlim_cur) < m.bytes)
    m = {double(as.rlim_cur), "the address-space limit RLIMIT_AS (ulimit -v)", true};
  cgroup_limits(m);
  return m;
}

}  // namespace nappe
