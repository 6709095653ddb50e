#pragma once
// The run folder (--out) before anything is written into it: created, writable, not the
// folder of the case file (the run's resolved case.toml would replace the user's case file,
// and its summary.json, probes.csv ... would mix with the user's files), and held by one run
// at a time: an exclusive flock on DIR/.nappe.lock, released when the process ends (also by
// kill -9). A second run into a folder in use is refused, not interleaved with the first.
#include <string>

#include "model/case.hpp"

namespace nappe {

class OutputLock {
 public:
  explicit OutputLock(int fd) : fd_(fd) {}
  OutputLock(OutputLock&& o) noexcept : fd_(o.fd_) { o.fd_ = -1; }
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;
  ~OutputLock();

 private:
  int fd_;
};

// Throws CaseError naming the case file and the folder when the folder cannot be created or
// written, is the case file's folder, or is locked by another run; with `check_size`, also
// when the run's estimated snapshots and probes.csv exceed limits::kMaxOutputBytes or the
// free space there (the SPH run; `nappe fv` writes other files).
OutputLock prepare_output_folder(const Case& c, const std::string& out_dir, bool check_size = true);

}  // namespace nappe
