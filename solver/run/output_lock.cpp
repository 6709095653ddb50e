#include "run/output_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>

#include <fmt/format.h>

#include "geometry/scene.hpp"
#include "io/limits.hpp"
#include "model/case_error.hpp"

namespace nappe {

namespace fs = std::filesystem;

OutputLock::~OutputLock() {
  if (fd_ >= 0) ::close(fd_);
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

OutputLock prepare_output_folder(const Case& c, const std::string& out_dir, bool check_size) {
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
  const std::string lock_path = (fs::path(out_dir) / ".nappe.lock").string();
  const int fd = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) fail(fmt::format("cannot be written ({})", std::strerror(errno)));
  OutputLock lock(fd);
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    if (errno == EWOULDBLOCK)
      fail(fmt::format("is in use by another run ({} holds {}): wait for it to end, or choose another --out",
                       holder(fd), lock_path));
    fail(fmt::format("cannot be locked ({})", std::strerror(errno)));
  }
  const std::string pid = fmt::format("{}\n", ::getpid());
  if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, pid.data(), pid.size(), 0) != ssize_t(pid.size()))
    fail(fmt::format("cannot be written ({})", std::strerror(errno)));
  if (check_size) check_output_size(c, out_dir);
  return lock;
}

}  // namespace nappe
