#pragma once
// The memory a run may use, for the up-front size checks (`nappe check`, `nappe run`, the
// restart reader): the least of the machine's physical memory, the process's address-space
// limit (RLIMIT_AS: `ulimit -v`) and the memory limit of its cgroup and the cgroup's parents
// (cgroup v2 memory.max, v1 memory.limit_in_bytes: a container's, or a Slurm job's --mem). A
// check against physical memory alone passes a case that then dies in std::bad_alloc.
#include <string>

namespace nappe {

struct MemoryLimit {
  double bytes = 0;
  std::string source;          // which limit binds: "physical memory", "RLIMIT_AS (ulimit -v)", "cgroup memory.max ..."
  bool address_space = false;  // RLIMIT_AS binds: it counts memory reserved and not yet touched too
};

MemoryLimit memory_limit();

// The limit a cgroup file states, in bytes; infinity for "max" (none), a value of 2^60 or more
// (cgroup v1's "none"), or text that is not a number.
double cgroup_limit_bytes(const std::string& text);

}  // namespace nappe
