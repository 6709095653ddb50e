#pragma once
// Output files whose every write is checked, through close: a full disk, a quota or an
// unwritable target throws WriteError naming the file and the reason, so that a run never
// says "wrote ..." and exits 0 over a truncated or empty file. Every file nappe writes goes
// through this (snapshots, probes.csv, summary.json, case.toml, the probes' own files,
// study and FV files, restart.bin's temporary file). No output follows a symbolic link planted
// under its name (a run folder another user can write to must not make nappe overwrite or append
// to a file elsewhere): a file written in place is opened with O_NOFOLLOW (a symlink there is
// refused, WriteError), a temporary file is created new (any entry of its name removed first,
// then O_CREAT | O_EXCL) and renamed over the target.
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

#include <fmt/format.h>

namespace nappe {

struct WriteError : std::runtime_error {
  WriteError(const std::string& what, int error) : std::runtime_error(what), err(error) {}
  int err;  // errno
};

// Throws WriteError("PATH: cannot write: <strerror of err>").
[[noreturn]] void throw_write_error(const std::string& path, int err);

class CheckedFile {
 public:
  // truncate, append: the file in place (a symlink there: WriteError); fresh: a new file (what
  // stood under the name, a symlink included, is removed first), for temporary files.
  enum class Mode { truncate, append, fresh };
  explicit CheckedFile(std::string path, Mode mode = Mode::truncate);
  ~CheckedFile();  // closes without checking: call close() to know that the file is whole
  CheckedFile(const CheckedFile&) = delete;
  CheckedFile& operator=(const CheckedFile&) = delete;

  void write(std::string_view s) {
    buf_.append(s);
    if (buf_.size() >= kChunk) drain();
  }
  template <class... A> void print(fmt::format_string<A...> f, A&&... a) {
    fmt::format_to(std::back_inserter(buf_), f, std::forward<A>(a)...);
    if (buf_.size() >= kChunk) drain();
  }
  void flush() { drain(); }  // to the operating system
  void sync();               // flush, then fsync: on the disk (restart files)
  void close();              // flush, then close; throws when either fails
  const std::string& path() const { return path_; }

 private:
  static constexpr std::size_t kChunk = 1 << 16;
  void drain();
  std::string path_;
  std::string buf_;
  int fd_ = -1;
};

// Writes `text` to `path` through a temporary file renamed over it: a failed write leaves the
// old file (if any) as it was. `durable`: the data is on the disk before the rename, and the
// rename itself after it (the restart file). Throws WriteError.
void write_file(const std::string& path, std::string_view text, bool durable = false);

// A text file composed with operator<< in memory and written whole, checked, by close().
class TextFile : public std::ostringstream {
 public:
  explicit TextFile(std::string path) : path_(std::move(path)) {}
  void close() { write_file(path_, str()); }

 private:
  std::string path_;
};

}  // namespace nappe
