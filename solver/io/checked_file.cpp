#include "io/checked_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace nappe {

void throw_write_error(const std::string& path, int err) {
  if (err == ELOOP)  // O_NOFOLLOW met a symbolic link
    throw WriteError(fmt::format("{}: cannot write: it is a symbolic link; nappe writes no output through one (remove "
                                 "it, or choose another --out)",
                                 path),
                     err);
  throw WriteError(fmt::format("{}: cannot write: {}", path, std::strerror(err)), err);
}

CheckedFile::CheckedFile(std::string path, Mode mode) : path_(std::move(path)) {
  int flags = O_WRONLY | O_CREAT | O_CLOEXEC | O_NOFOLLOW;
  if (mode == Mode::append) flags |= O_APPEND;
  else if (mode == Mode::truncate) flags |= O_TRUNC;
  else {
    flags |= O_EXCL;  // with the name removed first: a file of our own, whatever stood there
    if (::unlink(path_.c_str()) != 0 && errno != ENOENT) throw_write_error(path_, errno);
  }
  fd_ = ::open(path_.c_str(), flags, 0644);
  if (fd_ < 0) throw_write_error(path_, errno);
}

CheckedFile::~CheckedFile() {
  if (fd_ >= 0) ::close(fd_);
}

void CheckedFile::drain() {
  std::size_t done = 0;
  while (done < buf_.size()) {
    const ssize_t n = ::write(fd_, buf_.data() + done, buf_.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw_write_error(path_, n < 0 ? errno : ENOSPC);
    done += std::size_t(n);
  }
  buf_.clear();
}

void CheckedFile::sync() {
  drain();
  if (::fsync(fd_) != 0) throw_write_error(path_, errno);
}

void CheckedFile::close() {
  drain();
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) throw_write_error(path_, errno);
}

void write_file(const std::string& path, std::string_view text, bool durable) {
  const std::string tmp = path + ".tmp";  // made anew: a symlink planted under its name is removed, not followed
  try {
    CheckedFile f(tmp, CheckedFile::Mode::fresh);
    f.write(text);
    if (durable) f.sync();
    f.close();
  } catch (const WriteError& e) {
    std::remove(tmp.c_str());
    throw_write_error(path, e.err);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    std::remove(tmp.c_str());
    throw_write_error(path, err);
  }
  if (!durable) return;
  const std::string dir = std::filesystem::path(path).parent_path().string();
  const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}

}  // namespace nappe
