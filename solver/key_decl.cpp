#include "key_decl.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace nappe {

std::string default_text(const KeyDecl& k) {
  if (k.required) return "required";
  if (!k.default_value) return "-";
  std::string d;
  if (auto x = std::get_if<double>(&*k.default_value)) d = fmt::format("{}", *x);
  else if (auto v = std::get_if<std::vector<double>>(&*k.default_value)) d = fmt::format("[{}]", fmt::join(*v, ", "));
  else if (auto s = std::get_if<std::string>(&*k.default_value)) d = s->empty() ? "none" : *s;
  else d = std::get<bool>(*k.default_value) ? "true" : "false";
  return d;
}

}  // namespace nappe
