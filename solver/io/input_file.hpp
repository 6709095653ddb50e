#pragma once
// Input files (case and study files, restart files, reference data) are read only when they
// are what they claim to be: a regular, readable file of a stated size. A character device
// (/dev/zero), a FIFO, a folder, a symlink loop or a name too long is refused at once with
// one message naming the file and what it is, instead of an endless read, a hang or an
// internal error. And TOML text is checked for nesting depth before the TOML library,
// which recurses once per level, sees it.
#include <cstdint>
#include <string>
#include <string_view>

namespace nappe {

// The whole of `path`, or CaseError("PATH: cannot open the WHAT: why") when it is not a
// readable regular file of at most max_bytes.
std::string read_input_file(const std::string& path, const std::string& what, std::uint64_t max_bytes);

// Why `path` cannot be read as a regular file ("" when it can): "it does not exist", "it is a
// FIFO (named pipe), not a regular file", ... Never blocks (a FIFO is not opened for reading).
std::string not_a_regular_file(const std::string& path);

// CaseError("FILE: line N: ...") when a key or table header of `text` has more than
// limits::kMaxTomlDepth dotted parts, or arrays / inline tables nest deeper than that.
void check_toml_depth(std::string_view text, const std::string& file);

}  // namespace nappe
