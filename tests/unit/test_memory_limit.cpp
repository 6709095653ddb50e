// The memory a run may use (io/memory_limit.hpp): the cgroup files' texts read as limits
// ("max" and cgroup v1's huge "none" as no limit), and the limit never above the machine's
// physical memory.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>

#include "io/memory_limit.hpp"

namespace {

using namespace nappe;

TEST(MemoryLimit, CgroupTextsReadAsLimits) {
  EXPECT_EQ(cgroup_limit_bytes("1073741824\n"), 1073741824.0);           // memory.max of 1 GiB
  EXPECT_TRUE(std::isinf(cgroup_limit_bytes("max\n")));                  // v2: none
  EXPECT_TRUE(std::isinf(cgroup_limit_bytes("9223372036854771712\n")));  // v1: none
  EXPECT_TRUE(std::isinf(cgroup_limit_bytes("")));                       // unreadable
  EXPECT_TRUE(std::isinf(cgroup_limit_bytes("-5")));                     // nonsense
}

TEST(MemoryLimit, NeverAbovePhysicalMemory) {
  const MemoryLimit m = memory_limit();
  const double physical = double(sysconf(_SC_PHYS_PAGES)) * double(sysconf(_SC_PAGE_SIZE));
  EXPECT_GT(m.bytes, 0);
  EXPECT_LE(m.bytes, physical);
  EXPECT_FALSE(m.source.empty());
}

}  // namespace
