#include "particles/particles.hpp"

#include <algorithm>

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
  std::vector<double> td;
  for (auto* f : {&x, &y, &u, &v, &rho, &m, &p, &nx, &ny}) apply_order(*f, order, td);
  std::vector<Kind> tk;
  apply_order(kind, order, tk);
  std::vector<std::uint32_t> ti;
  apply_order(id, order, ti);
  std::vector<std::uint8_t> tb;
  apply_order(penetrated, order, tb);
  apply_order(zone, order, tb);
}

void Particles::compact(const std::vector<std::uint8_t>& keep) {
  for (auto* f : {&x, &y, &u, &v, &rho, &m, &p, &nx, &ny}) keep_if(*f, keep);
  keep_if(kind, keep);
  keep_if(id, keep);
  keep_if(penetrated, keep);
  keep_if(zone, keep);
}

std::size_t Particles::count(Kind k) const { return static_cast<std::size_t>(std::count(kind.begin(), kind.end(), k)); }

}  // namespace nappe
