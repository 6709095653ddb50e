#pragma once
// The run folder (--out) before anything is written into it: created, writable, not the
// folder of the case file (the run's resolved case.toml would replace the user's case file,
// and its summary.json, probes.csv ... would mix with the user's files), held by one run at a
// time, and owned by the run that writes it.
//
// The lock: an exclusive flock(2) on DIR/.nappe.lock, the one lock of a run folder for
// `nappe run`, `nappe fv`, the local study runner and the Slurm array tasks alike (the study
// holds it from the moment it decides to run a variant until the run's end is recorded, and
// hands it to its `nappe run` child). The kernel drops it when the holder exits, however it
// exits (kill -9, scancel). The lock file is opened with O_NOFOLLOW and used only when it is a
// regular file of one link: a symlink or hard link planted there is refused, never truncated.
//
// The ownership (fresh runs): a folder that holds files of another run (or anything but the
// lock, .previous and the two files a study writes before it starts the run, run.log and
// study_inputs.json) is refused unless `force`, which moves those files into DIR/.previous/
// (replacing the .previous of an earlier --force: one earlier run is kept). A resume keeps
// only the files of its run so far (restart.bin, probes.csv, snapshots, case.toml,
// summary.json) and moves the others the same way.
#include <string>
#include <vector>

#include "model/case.hpp"

namespace nappe {

class OutputLock {
 public:
  OutputLock() = default;  // holds nothing
  explicit OutputLock(int fd) : fd_(fd) {}
  OutputLock(OutputLock&& o) noexcept : fd_(o.fd_) { o.fd_ = -1; }
  OutputLock& operator=(OutputLock&& o) noexcept;
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;
  ~OutputLock();
  bool held() const { return fd_ >= 0; }
  int fd() const { return fd_; }  // the locked descriptor (close-on-exec), -1 if none

 private:
  int fd_ = -1;
};

// Takes the lock of the run folder `dir` (made if missing): waits for it when `wait`, else
// returns an OutputLock that holds nothing when another process holds it, with `holder` set to
// who ("process 1234"). Throws std::runtime_error naming the lock file when it cannot be
// opened (a symlink, a hard link, not a regular file) or locked.
OutputLock lock_run_folder(const std::string& dir, bool wait, std::string* holder = nullptr);

// True when the folder's lock is held by another process (false when there is no lock file);
// `holder` as above.
bool run_folder_in_use(const std::string& dir, std::string* holder = nullptr);

// Moves every entry of `dir` but .nappe.lock, .previous and those `keep` names into
// DIR/.previous/ (an earlier .previous removed first). Returns the names moved.
std::vector<std::string> move_aside(const std::string& dir, const std::vector<std::string>& keep);

struct OutputFolderOptions {
  bool check_size = true;  // the SPH run's size estimate (`nappe fv` writes other files)
  bool force = false;      // --force: another run's files are moved aside, not refused
  bool resume = false;     // --resume: only this run's own files are kept
  int held_lock_fd = -1;   // the lock handed down by the study that started this run (--held-lock-fd)
};

// Throws CaseError naming the case file and the folder when the folder cannot be created or
// written, is the case file's folder, is locked by another run, or holds another run's files
// (fresh runs without `force`); with `check_size`, also when the run's estimated snapshots
// and probes.csv exceed limits::kMaxOutputBytes or the free space there.
OutputLock prepare_output_folder(const Case& c, const std::string& out_dir, const OutputFolderOptions& o = {});

}  // namespace nappe
