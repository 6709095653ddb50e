#include "io/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <fmt/format.h>

#include "io/limits.hpp"
#include "model/case_error.hpp"

namespace nappe {

namespace {

std::string errno_text(int err) {
  switch (err) {
    case ENOENT:
      return "it does not exist";
    case ELOOP:
      return "its name is a loop of symbolic links";
    case ENAMETOOLONG:
      return "its name is too long (over 255 bytes in one part, or 4096 in all)";
    case ENOTDIR:
      return "a part of its path is not a folder";
    case EACCES:
      return "permission denied";
    default:
      return std::strerror(err);
  }
}

std::string kind_text(mode_t mode) {
  if (S_ISDIR(mode)) return "it is a folder, not a file";
  if (S_ISCHR(mode)) return "it is a character device, not a regular file";
  if (S_ISBLK(mode)) return "it is a block device, not a regular file";
  if (S_ISFIFO(mode)) return "it is a FIFO (named pipe), not a regular file";
  if (S_ISSOCK(mode)) return "it is a socket, not a regular file";
  return S_ISREG(mode) ? "" : "it is not a regular file";
}

// Closes a descriptor on every way out.
struct Fd {
  int fd;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

std::string not_a_regular_file(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return errno_text(errno);
  return kind_text(st.st_mode);
}

std::string read_input_file(const std::string& path, const std::string& what, std::uint64_t max_bytes) {
  const auto fail = [&](const std::string& why) -> std::string {
    throw CaseError(fmt::format("{}: cannot open the {}: {}", path, what, why));
  };
  // O_NONBLOCK: opening a FIFO does not wait for a writer; fstat then refuses it.
  const Fd f{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)};
  if (f.fd < 0) {
    const int err = errno;
    if (err == EISDIR) fail(kind_text(S_IFDIR));
    fail(errno_text(err));
  }
  struct stat st {};
  if (::fstat(f.fd, &st) != 0) fail(errno_text(errno));
  if (const std::string k = kind_text(st.st_mode); !k.empty()) fail(k);
  if (std::uint64_t(st.st_size) > max_bytes)
    fail(fmt::format("it holds {} bytes, more than the {} allowed", std::uint64_t(st.st_size), max_bytes));
  std::string text;
  text.resize(std::size_t(st.st_size));
  std::size_t got = 0;
  while (got < text.size()) {
    const ssize_t n = ::read(f.fd, text.data() + got, text.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail(errno_text(errno));
    if (n == 0) break;  // shrank while read: what is there
    got += std::size_t(n);
  }
  text.resize(got);
  return text;
}

void check_toml_depth(std::string_view text, const std::string& file) {
  const int max = limits::kMaxTomlDepth;
  int line = 1, nesting = 0, dots = 0;
  const auto fail = [&](const std::string& what) {
    throw CaseError(fmt::format("{}: line {}: {} (at most {} levels are allowed)", file, line, what, max));
  };
  // Skips a string starting at i (quote q, tripled when multi-line); returns the index after it.
  const auto skip_string = [&](std::size_t i) {
    const char q = text[i];
    const bool multi = text.substr(i, 3) == std::string(3, q);
    std::size_t j = i + (multi ? 3 : 1);
    for (; j < text.size(); ++j) {
      if (text[j] == '\n') {
        if (!multi) return j;  // an unterminated string: the parser reports it
        ++line;
      } else if (q == '"' && text[j] == '\\') {
        if (j + 1 < text.size() && text[j + 1] == '\n') ++line;
        ++j;
      } else if (text[j] == q && (!multi || text.substr(j, 3) == std::string(3, q))) {
        return j + (multi ? 3 : 1);
      }
    }
    return j;
  };
  for (std::size_t i = 0; i < text.size();) {
    const char ch = text[i];
    if (ch == '"' || ch == '\'') {
      i = skip_string(i);
      continue;
    }
    if (ch == '#') {
      while (i < text.size() && text[i] != '\n') ++i;
      continue;
    }
    // A chain of dots: a dotted key or header (a.b.c), or a number (1.5); reset by anything
    // that ends a key or a value.
    if (ch == '.' && ++dots >= max) fail(fmt::format("a key or table header with more than {} dotted parts", max));
    if (ch == '[' || ch == '{') {
      if (++nesting > max) fail(fmt::format("arrays, inline tables or table headers nested more than {} deep", max));
    } else if (ch == ']' || ch == '}') {
      nesting = std::max(0, nesting - 1);
    }
    if (ch == '\n') ++line;
    if (ch == '=' || ch == '\n' || ch == ',' || ch == '[' || ch == ']' || ch == '{' || ch == '}') dots = 0;
    ++i;
  }
}

}  // namespace nappe
