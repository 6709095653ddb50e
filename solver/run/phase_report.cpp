#include "run/phase_report.hpp"

#include <sys/resource.h>

namespace nappe {

namespace {

double cpu_now() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return ru.ru_utime.tv_sec + ru.ru_stime.tv_sec + 1e-6 * (ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
}

nlohmann::json by_phase(const PhaseSeconds &p, bool shares) {
  nlohmann::json j = nlohmann::json::object();
  const double total = p.total();
  for (std::size_t k = 0; k < p.s.size(); ++k)
    j[std::string(kPhaseNames[k])] = shares ? (total > 0 ? p.s[k] / total : 0.0) : p.s[k];
  return j;
}

}  // namespace

PhaseReport::ListMakeUp PhaseReport::list_make_up(const Particles &ps, const NeighbourGrid &grid) {
  ListMakeUp m;
  if (!grid.valid_for(ps)) return m;
  double n = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] != Kind::fluid) continue;
    const std::size_t nw = grid.wall_neighbours(i).n;
    m.fluid_entries += double(grid.fluid_neighbours(i).n);
    m.wall_entries += double(nw);
    m.near_walls_share += nw > 0 ? 1.0 : 0.0;
    n += 1.0;
  }
  if (n == 0) return m;
  m.valid = true;
  m.fluid_entries /= n;
  m.wall_entries /= n;
  m.near_walls_share /= n;
  return m;
}

PhaseReport::PhaseReport(double t_start, double t_end, std::uint64_t evaluations)
    : start_end_(0.2 * t_end), end_start_(0.8 * t_end) {
  phase_clock().reset();
  begin_ = Mark{t_start, phase_clock().read(), phase_clock().thread_cpu(), cpu_now(), evaluations, 0, 0, ListMakeUp{}};
}

PhaseReport::Mark PhaseReport::mark(double t, std::uint64_t evaluations, std::uint64_t pairs, const Particles &ps,
                                    const NeighbourGrid &grid) {
  const PhaseSeconds wall = phase_clock().read();
  return Mark{t,           wall,  phase_clock().thread_cpu(), cpu_now(),
              evaluations, pairs, ps.count(Kind::fluid),      list_make_up(ps, grid)};
}

void PhaseReport::after_step(double t, std::uint64_t evaluations, std::uint64_t pairs, const Particles &ps,
                             const NeighbourGrid &grid) {
  const auto reached = [&](double edge) { return begin_.t < edge && t >= edge * (1 - 1e-12); };
  if (!at_start_end_ && reached(start_end_)) at_start_end_ = mark(t, evaluations, pairs, ps, grid);
  if (!at_end_start_ && reached(end_start_)) at_end_start_ = mark(t, evaluations, pairs, ps, grid);
}

nlohmann::json PhaseReport::window(const Mark &a, const Mark &b) {
  const double cpu = b.cpu - a.cpu;
  const double updates = double(b.evaluations - a.evaluations) * double(b.fluid);
  return {{"t", {a.t, b.t}},
          {"seconds", by_phase(b.phases - a.phases, false)},
          {"share", by_phase(b.phases - a.phases, true)},
          {"thread_cpu_seconds", by_phase(b.thread_cpu - a.thread_cpu, false)},
          {"cpu_seconds", cpu},
          {"updates_per_cpu_second", cpu > 0 ? updates / cpu : 0.0},
          {"pairs_per_update", updates > 0 ? double(b.pairs - a.pairs) / updates : 0.0},
          {"lists_at_end", b.lists.valid ? nlohmann::json{{"fluid_entries_per_fluid", b.lists.fluid_entries},
                                                          {"wall_entries_per_fluid", b.lists.wall_entries},
                                                          {"fluid_near_walls_share", b.lists.near_walls_share}}
                                         : nlohmann::json()}};
}

nlohmann::json PhaseReport::to_json(double t, std::uint64_t evaluations, std::uint64_t pairs, const Particles &ps,
                                    const NeighbourGrid &grid) {
  const Mark last = mark(t, evaluations, pairs, ps, grid);
  const PhaseSeconds all = last.phases - begin_.phases;
  nlohmann::json j{{"seconds", by_phase(all, false)},
                   {"share", by_phase(all, true)},
                   {"thread_cpu_seconds", by_phase(last.thread_cpu - begin_.thread_cpu, false)}};
  // The first window: from the start (or the resume) to t_end/5; the last: from
  // 4 t_end/5.
  if (at_start_end_) j["start"] = window(begin_, *at_start_end_);
  if (at_end_start_ && last.t > at_end_start_->t) j["end"] = window(*at_end_start_, last);
  return j;
}

}  // namespace nappe
