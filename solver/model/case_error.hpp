#pragma once
// The one error of bad input: a message naming the file, the key (and line) and what is
// allowed. Thrown by the case reader (input/), the probes' and boundaries' own key checks,
// the study reader and the restart reader; `nappe` prints it as one line and exits 2. The
// message is kept printable: a control character in it (a NUL or a newline that a quoted key
// of the case file holds, "a\u0000b") is written \xNN, so that it neither cuts the message
// short (what() is a C string) nor starts a second line.
#include <cstdio>
#include <stdexcept>
#include <string>

namespace nappe {

inline std::string printable(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (unsigned char ch : s) {
    if (ch >= 0x20 && ch != 0x7f) {
      out += char(ch);
      continue;
    }
    char esc[5];
    std::snprintf(esc, sizeof esc, "\\x%02x", ch);
    out += esc;
  }
  return out;
}

struct CaseError : std::runtime_error {
  explicit CaseError(const std::string& what) : std::runtime_error(printable(what)) {}
};

}  // namespace nappe
