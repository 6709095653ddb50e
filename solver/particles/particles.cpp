#include "particles/particles.hpp"

#include <algorithm>
#include <tuple>
#include <type_traits>

#include "exec/thread_team.hpp"

namespace nappe {

namespace {
template <class T> void apply_order(std::vector<T>& a, const std::vector<std::uint32_t>& order, std::vector<T>& tmp) {
  tmp.resize(order.size());
  parallel_for(order.size(), [&](std::size_t i) { tmp[i] = a[order[i]]; });
  a.swap(tmp);
}
template <class T> void keep_if(std::vector<T>& a, const std::vector<std::uint8_t>& keep) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (keep[i]) a[n++] = a[i];
  a.resize(n);
}
}  // namespace

void Particles::permute(const std::vector<std::uint32_t>& order) {
  // One scratch vector per element type, reused from field to field.
  std::tuple<std::vector<double>, std::vector<Kind>, std::vector<std::uint32_t>, std::vector<std::uint8_t>> tmp;
  for_each_field(*this, [&](const char*, auto& f) {
    using Field = std::remove_reference_t<decltype(f)>;
    apply_order(f, order, std::get<Field>(tmp));
  });
}

void Particles::compact(const std::vector<std::uint8_t>& keep) {
  for_each_field(*this, [&](const char*, auto& f) { keep_if(f, keep); });
}

std::size_t Particles::count(Kind k) const { return static_cast<std::size_t>(std::count(kind.begin(), kind.end(), k)); }

}  // namespace nappe
