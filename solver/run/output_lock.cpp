#include "run/output_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>
#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "geometry/scene.hpp"
#include "io/limits.hpp"
#include "model/case_error.hpp"

namespace nappe {

namespace fs = std::filesystem;

OutputLock::~OutputLock() {
  if (fd_ >= 0) ::close(fd_);  // the last descriptor of the open file releases the flock
}

OutputLock& OutputLock::operator=(OutputLock&& o) noexcept {
  if (this != &o) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = o.fd_;
    o.fd_ = -1;
  }
  return *this;
}

namespace {

// The pid written into the lock file by the run that holds it ("" when unreadable).
std::string holder(int fd) {
  char buf[32] = {};
  const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
  std::string s = n > 0 ? std::string(buf, std::size_t(n)) : "";
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s.empty() ? "another process" : "process " + s;
}

// Bytes the run will write, roughly: every snapshot holds every particle (~120 bytes of
// ASCII each), probes.csv a row of ~12-byte numbers per output time (8 columns and ~4 per probe).
double estimated_output_bytes(const Case& c) {
  const double snapshots =
      2 + double(c.snapshot_times.size()) + (c.snapshot_interval > 0 ? c.t_end / c.snapshot_interval : 0);
  const double rows = c.t_end / c.output_interval + 1;
  return snapshots * estimate_particle_count(c) * 120.0 + rows * (8.0 + 4.0 * double(c.probes.size())) * 12.0;
}

// Refuses a run that would write more than limits::kMaxOutputBytes, or more than the free
// space of the folder's file system.
void check_output_size(const Case& c, const std::string& out_dir) {
  const double bytes = estimated_output_bytes(c);
  struct statvfs fs_info {};
  const double free_bytes =
      ::statvfs(out_dir.c_str(), &fs_info) == 0 ? double(fs_info.f_bavail) * double(fs_info.f_frsize) : HUGE_VAL;
  if (!(bytes <= limits::kMaxOutputBytes) || !(bytes <= free_bytes))
    throw CaseError(
        fmt::format("{}: key 'time.snapshot_interval': the run would write about {:.3g} GB (snapshots and "
                    "probes.csv) into '{}'; allowed: at most {:.3g} GB and the {:.3g} GB free there: fewer "
                    "snapshots, a larger dx or another --out",
                    c.source_path, bytes / 1e9, out_dir, limits::kMaxOutputBytes / 1e9, free_bytes / 1e9));
}

}  // namespace

namespace {

std::string lock_file(const std::string& dir) { return (fs::path(dir) / ".nappe.lock").string(); }

// The lock file opened without following a symlink, and only as a regular file of one link
// (a hard link planted there would share its inode with a file of the user's). -1 and errno
// ELOOP/EMLINK/EINVAL when refused; with `create`, made when missing.
int open_lock_file(const std::string& path, bool create) {
  const int fd = ::open(path.c_str(), O_RDWR | O_NOFOLLOW | O_CLOEXEC | O_NONBLOCK | (create ? O_CREAT : 0), 0644);
  if (fd < 0) return -1;
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode) || st.st_nlink != 1) {
    const int why = !S_ISREG(st.st_mode) ? EINVAL : EMLINK;
    ::close(fd);
    errno = why;
    return -1;
  }
  return fd;
}

std::string open_error(const std::string& path) {
  if (errno == ELOOP) return fmt::format("{} is a symbolic link: refused (a lock file is never followed)", path);
  if (errno == EMLINK) return fmt::format("{} has another name (a hard link): refused", path);
  if (errno == EINVAL) return fmt::format("{} is not a regular file: refused", path);
  return fmt::format("cannot open {} ({})", path, std::strerror(errno));
}

}  // namespace

OutputLock lock_run_folder(const std::string& dir, bool wait, std::string* who) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  const std::string path = lock_file(dir);
  const int fd = open_lock_file(path, true);
  if (fd < 0) throw std::runtime_error(open_error(path));
  OutputLock lock(fd);
  int rc = 0;
  do { rc = ::flock(fd, LOCK_EX | (wait ? 0 : LOCK_NB)); } while (rc != 0 && errno == EINTR);
  if (rc == 0) return lock;
  if (errno != EWOULDBLOCK) throw std::runtime_error(fmt::format("cannot lock {} ({})", path, std::strerror(errno)));
  if (who) *who = holder(fd);
  return {};
}

bool run_folder_in_use(const std::string& dir, std::string* who) {
  const int fd = open_lock_file(lock_file(dir), false);
  if (fd < 0) return false;
  const OutputLock probe(fd);
  if (::flock(fd, LOCK_SH | LOCK_NB) == 0) return false;  // released with `probe`
  if (who) *who = holder(fd);
  return errno == EWOULDBLOCK;
}

std::vector<std::string> move_aside(const std::string& dir, const std::vector<std::string>& keep) {
  const fs::path d(dir), previous = d / ".previous";
  std::vector<std::string> moved;
  for (const auto& e : fs::directory_iterator(d)) {
    const std::string name = e.path().filename().string();
    if (name == ".nappe.lock" || name == ".previous" || std::find(keep.begin(), keep.end(), name) != keep.end())
      continue;
    moved.push_back(name);
  }
  if (moved.empty()) return moved;
  fs::remove_all(previous);
  fs::create_directory(previous);
  for (const auto& name : moved) fs::rename(d / name, previous / name);
  std::sort(moved.begin(), moved.end());
  return moved;
}

namespace {

// What a resume keeps: the files of the run so far that it reads or continues (run/
// run_outputs.cpp, run/run_summary.cpp, io/vtk: the restart file, probes.csv, the snapshots,
// case.toml and summary.json) and the study's files beside them. The files a run writes only
// at its end (its probes' own CSV files: rating.csv, nappe_profile.csv, <probe>_points.csv ...)
// are not kept: the resumed run writes its own at its end, and one there now may be another run's.
bool own_file(const std::string& name) {
  static const std::vector<std::string> fixed = {
      "case.toml",     "summary.json",  "probes.csv", "restart.bin",       "restart.bin.tmp",
      "last_good.vtp", "snapshots.pvd", "run.log",    "study_inputs.json", "harness_result.json"};
  if (std::find(fixed.begin(), fixed.end(), name) != fixed.end()) return true;
  return name.rfind("snapshot_", 0) == 0 && name.size() > 13 && name.substr(name.size() - 4) == ".vtp";
}

// Fresh runs: the folder holds nothing but the lock, .previous and the study's two files, else
// `force` moves the rest aside. Resumes: the run's own files stay, the rest is moved aside.
void claim_folder(const std::string& out_dir, const OutputFolderOptions& o,
                  const std::function<void(const std::string&)>& fail) {
  std::vector<std::string> keep = {"run.log", "study_inputs.json"}, foreign;
  for (const auto& e : fs::directory_iterator(out_dir)) {
    const std::string name = e.path().filename().string();
    if (name == ".nappe.lock" || name == ".previous" || (o.resume && own_file(name))) continue;
    if (std::find(keep.begin(), keep.end(), name) == keep.end()) foreign.push_back(name);
  }
  if (o.resume)
    for (const auto& e : fs::directory_iterator(out_dir))
      if (own_file(e.path().filename().string())) keep.push_back(e.path().filename().string());
  if (foreign.empty()) return;
  std::sort(foreign.begin(), foreign.end());
  if (!o.force && !o.resume)
    fail(
        fmt::format("holds the files of another run ({}{}): --force moves them into {}/.previous, or choose "
                    "another --out",
                    fmt::join(foreign.begin(), foreign.begin() + std::min<std::ptrdiff_t>(4, foreign.size()), ", "),
                    foreign.size() > 4 ? ", ..." : "", out_dir));
  move_aside(out_dir, keep);
}

// The lock handed down by the study that started this run: the descriptor must be the lock
// file of this folder, locked (flock on the same open file is granted again).
OutputLock adopt_held_lock(int fd, const std::string& lock_path) {
  struct stat held {};
  struct stat here {};
  const int own = open_lock_file(lock_path, false);
  const bool same = own >= 0 && ::fstat(fd, &held) == 0 && ::fstat(own, &here) == 0 && held.st_dev == here.st_dev &&
                    held.st_ino == here.st_ino && ::flock(fd, LOCK_EX | LOCK_NB) == 0;
  if (own >= 0) ::close(own);
  if (!same) return {};
  ::fcntl(fd, F_SETFD, FD_CLOEXEC);
  return OutputLock(fd);
}

}  // namespace

OutputLock prepare_output_folder(const Case& c, const std::string& out_dir, const OutputFolderOptions& o) {
  const auto fail = [&](const std::string& what) -> void {
    throw CaseError(fmt::format("{}: output folder '{}' {}", c.source_path, out_dir, what));
  };
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec || !fs::is_directory(out_dir, ec))
    fail(fmt::format("cannot be written ({})", ec ? ec.message() : "it is not a folder"));
  if (!c.source_dir.empty() && fs::equivalent(out_dir, c.source_dir, ec))
    fail(
        "is the folder of the case file: the run's case.toml, summary.json, probes.csv and snapshots would "
        "overwrite or mix with the files there; choose another --out (the default is runs/<name>)");
  const std::string lock_path = lock_file(out_dir);
  OutputLock lock;
  if (o.held_lock_fd >= 0) {
    lock = adopt_held_lock(o.held_lock_fd, lock_path);
    if (!lock.held())
      fail(fmt::format("is not the folder of the lock handed down (--held-lock-fd {})", o.held_lock_fd));
  } else {
    std::string who;
    try {
      lock = lock_run_folder(out_dir, false, &who);
    } catch (const std::runtime_error& e) { fail(fmt::format("cannot be locked: {}", e.what())); }
    if (!lock.held())
      fail(fmt::format("is in use by another run ({} holds {}): wait for it to end, or choose another --out", who,
                       lock_path));
  }
  const std::string pid = fmt::format("{}\n", ::getpid());
  if (::ftruncate(lock.fd(), 0) != 0 || ::pwrite(lock.fd(), pid.data(), pid.size(), 0) != ssize_t(pid.size()))
    fail(fmt::format("cannot be written ({})", std::strerror(errno)));
  try {
    claim_folder(out_dir, o, fail);
  } catch (const fs::filesystem_error& e) { fail(fmt::format("cannot be cleared ({})", e.code().message())); }
  if (o.check_size) check_output_size(c, out_dir);
  return lock;
}

}  // namespace nappe
