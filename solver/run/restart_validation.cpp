#include "run/restart_validation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>

#include "io/fnv1a.hpp"
#include "io/input_file.hpp"
#include "model/case_error.hpp"

namespace nappe {

namespace {

namespace fs = std::filesystem;

struct Refuse {
  const Case& c;
  std::string path;
  [[noreturn]] void operator()(const std::string& what) const {
    throw CaseError(fmt::format("{}: --resume: {}: refused: {}", c.source_path, path, what));
  }
};

void check_clock(const Checkpoint& ck, const Case& c, const std::vector<double>& events, const Refuse& refuse) {
  const RunCounters& k = ck.counters;
  if (!std::isfinite(k.t) || k.t < 0 || k.t > c.t_end * (1 + 1e-12))
    refuse(fmt::format("time t = {:g} s is outside [0, t_end = {:g} s]", k.t, c.t_end));
  if (k.step < 0 || k.lost < 0 || k.penetrated < 0)
    refuse(fmt::format("negative counters (step {}, lost {}, penetrated {})", k.step, k.lost, k.penetrated));
  if (k.next_event > events.size())
    refuse(fmt::format("next output event {} of a run with {}", k.next_event, events.size()));
  if ((k.next_event > 0 && events[k.next_event - 1] > k.t * (1 + 1e-12)) ||
      (k.next_event < events.size() && events[k.next_event] <= k.t * (1 - 1e-12)))
    refuse(fmt::format("next output event {} does not follow t = {:g} s", k.next_event, k.t));
  if (!(k.max_dev_seen >= 0 && k.max_dev_seen <= c.max_density_deviation) ||
      !(k.dt_max >= 0 && std::isfinite(k.dt_max)) || !(k.dt_min > 0) || (k.step > 0 && !(k.dt_min <= k.dt_max)))
    refuse(
        fmt::format("extremes no run reaches (max density deviation {} of at most guard.max_density_deviation = "
                    "{}, time steps {} to {} s)",
                    k.max_dev_seen, c.max_density_deviation, k.dt_min, k.dt_max));
  if (k.evaluations < std::uint64_t(k.step))
    refuse(fmt::format("{} right-hand sides in {} steps (each step takes one at least)", k.evaluations, k.step));
}

// Open boundaries (boundaries/) insert fluid particles with identities from the case's particle
// count up to the ledger's next_id, and remove some: then the fluid count is free, but every
// identity is still unique, every wall particle is the case's and every zone is a boundary's.
void check_particles(const Checkpoint& ck, const Case& c, const Particles& initial, const Scene& scene,
                     const Refuse& refuse) {
  const Particles& ps = ck.particles;
  const bool open = !c.boundaries.empty();
  // Identities are 32-bit: the next one must still be one (2^32 would wrap to 0, a duplicate).
  const std::uint64_t next_id = ck.counters.flows.next_id;
  if (next_id < initial.size() || next_id > std::uint64_t(UINT32_MAX) || (!open && next_id != initial.size()))
    refuse(fmt::format("next particle id {} is not in [{}, {}] (the case's {} particles{})", next_id, initial.size(),
                       open ? std::uint64_t(UINT32_MAX) : initial.size(), initial.size(),
                       open ? ", then those its inlets insert" : "; it has no open boundary"));
  std::vector<std::int64_t> at(initial.size(), -1);  // initial index of each id
  for (std::size_t i = 0; i < initial.size(); ++i) at[initial.id[i]] = std::int64_t(i);
  std::vector<std::uint32_t> ids(ps.id.begin(), ps.id.end());  // sorted, for duplicates: memory of the store's size
  std::sort(ids.begin(), ids.end());
  if (const auto dup = std::adjacent_find(ids.begin(), ids.end()); dup != ids.end())
    refuse(fmt::format("particle id {} appears twice", *dup));
  std::size_t fluid = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const std::uint32_t id = ps.id[i];
    const bool inserted = open && id >= initial.size() && id < next_id;
    if (!inserted && (id >= at.size() || at[id] < 0))
      refuse(fmt::format("particle id {} is not one of the case's {} particles", id, initial.size()));
    if (ps.zone[i] > c.boundaries.size() || (ps.zone[i] != 0 && ps.kind[i] != Kind::fluid))
      refuse(fmt::format("particle {} is in zone {}; the case has {} open boundaries", id, ps.zone[i],
                         c.boundaries.size()));
    const std::size_t k = inserted ? 0 : std::size_t(at[id]);
    if (inserted ? (ps.kind[i] != Kind::fluid || !(ps.m[i] > 0) || !std::isfinite(ps.m[i]))
                 : (ps.kind[i] != initial.kind[k] || ps.m[i] != initial.m[k]))
      refuse(fmt::format("particle {} is not of the kind and mass the case gives it", id));
    const bool finite = std::isfinite(ps.x[i]) && std::isfinite(ps.y[i]) && std::isfinite(ps.u[i]) &&
                        std::isfinite(ps.v[i]) && std::isfinite(ps.p[i]) && std::isfinite(ps.nx[i]) &&
                        std::isfinite(ps.ny[i]) && std::isfinite(ps.gate_shift[i]);
    if (!finite || !(ps.rho[i] > 0) || !std::isfinite(ps.rho[i]) || ps.penetrated[i] > 1)
      refuse(fmt::format("particle {} has a non-finite field or a density <= 0", id));
    if (ps.kind[i] == Kind::fluid) {
      ++fluid;
      if (!scene.in_domain(ps.x[i], ps.y[i]))
        refuse(fmt::format("fluid particle {} at ({:g}, {:g}) m is outside the domain", id, ps.x[i], ps.y[i]));
    } else if (ps.x[i] != initial.x[k] || ps.y[i] != initial.y[k] || ps.nx[i] != initial.nx[k] ||
               ps.ny[i] != initial.ny[k] || ps.gate_shift[i] != initial.gate_shift[k]) {
      refuse(fmt::format("wall particle {} is not where the case puts it", id));
    }
  }
  // The neighbour lists' positions (NeighbourGrid::x_reference): a fluid particle's in the domain,
  // a wall particle's where it stands.
  for (std::size_t i = 0; i < ck.list_x.size(); ++i) {
    const double x = ck.list_x[i], y = ck.list_y[i];
    if (ps.kind[i] == Kind::fluid ? !scene.in_domain(x, y) : (x != ps.x[i] || y != ps.y[i]))
      refuse(
          fmt::format("particle {}: its neighbour-list position ({:g}, {:g}) m is outside the domain or not "
                      "where the wall stands",
                      ps.id[i], x, y));
  }
  const std::size_t fluid0 = initial.count(Kind::fluid), walls0 = initial.size() - fluid0;
  if (ps.size() - fluid != walls0 || (!open && fluid + std::size_t(ck.counters.lost) != fluid0))
    refuse(fmt::format("{} fluid ({} lost) and {} wall particles; the case has {} fluid and {} wall particles", fluid,
                       ck.counters.lost, ps.size() - fluid, fluid0, walls0));
}

// The mass ledger (boundaries/mass_ledger.hpp): finite, what left >= 0, nothing in or out of a
// case without open boundaries, and the balance closed: the fluid of the domain (outside the
// buffers) holds its initial mass + in - out - lost, to round-off (the run keeps it to 1e-12).
void check_ledger(const Checkpoint& ck, const Case& c, const Particles& initial, const Refuse& refuse) {
  const MassLedger& f = ck.counters.flows;
  if (!std::isfinite(f.mass_in) || !(f.mass_out >= 0 && std::isfinite(f.mass_out)) ||
      !(f.volume_out >= 0 && std::isfinite(f.volume_out)) || !(f.mass_lost >= 0 && std::isfinite(f.mass_lost)))
    refuse(
        fmt::format("its mass ledger is not finite or has a negative outflow (in {}, out {}, volume out {}, lost {})",
                    f.mass_in, f.mass_out, f.volume_out, f.mass_lost));
  if (c.boundaries.empty() && (f.mass_in != 0 || f.mass_out != 0 || f.volume_out != 0))
    refuse(fmt::format("its mass ledger books inflow or outflow (in {}, out {}) in a case without open boundaries",
                       f.mass_in, f.mass_out));
  double mass0 = 0, stored = 0;
  for (std::size_t i = 0; i < initial.size(); ++i)
    if (initial.kind[i] == Kind::fluid) mass0 += initial.m[i];
  const Particles& ps = ck.particles;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.kind[i] == Kind::fluid && ps.zone[i] == 0) stored += ps.m[i];
  const double booked = mass0 + f.mass_in - f.mass_out - f.mass_lost;
  if (!(std::abs(stored - booked) <= 1e-8 * (mass0 + std::abs(f.mass_in) + f.mass_out + f.mass_lost)))
    refuse(
        fmt::format("its mass ledger does not close: the domain's fluid holds {:.10g} kg/m, the ledger books "
                    "{:.10g} (initial {:.10g} + in {:.10g} - out {:.10g} - lost {:.10g})",
                    stored, booked, mass0, f.mass_in, f.mass_out, f.mass_lost));
}

void check_outputs(const Checkpoint& ck, const std::string& dir, const Refuse& refuse) {
  for (std::size_t k = 0; k < ck.snapshots.size(); ++k) {
    const auto& [t, name] = ck.snapshots[k];
    if (name != fmt::format("snapshot_{:04d}.vtp", k) || !std::isfinite(t) || t < 0 || t > ck.counters.t * (1 + 1e-12))
      refuse(fmt::format("snapshot entry {} ('{}' at t = {:g} s) is not one this run writes", k, name, t));
    const std::string file = (fs::path(dir) / name).string();
    if (const std::string why = not_a_regular_file(file); !why.empty())
      refuse(fmt::format("its snapshot {} is gone or damaged ({}): start afresh without --resume", file, why));
  }
  const std::string csv = (fs::path(dir) / "probes.csv").string();
  if (const std::string why = not_a_regular_file(csv); !why.empty())
    refuse(fmt::format("{} is missing or unreadable ({})", csv, why));
  if (file_prefix_hash(csv, ck.csv_bytes) != ck.csv_hash)
    refuse(fmt::format("{} was changed since the checkpoint (its first {} bytes differ): start afresh without --resume",
                       csv, ck.csv_bytes));
}

}  // namespace

std::string steady_state_problem(const std::vector<double>& s, const SteadySpec& spec, double t) {
  if (s.empty()) return "no verdict";
  const double t_steady = s[0];
  if (t_steady == -1) return "";
  if (spec.metrics.empty() || !(t_steady >= spec.min_time && t_steady <= t * (1 + 1e-12)))
    return fmt::format(
        "steady at t = {} s; the case's [steady] allows -1 (not yet) or a time in [min_time = {} s, the "
        "restart's {} s]{}",
        t_steady, spec.min_time, t, spec.metrics.empty() ? " (and it watches no metric)" : "");
  return "";
}

std::uint64_t file_prefix_hash(const std::string& path, std::uint64_t bytes) {
  std::ifstream in(path, std::ios::binary);
  std::uint64_t h = fnv1a(nullptr, 0);
  std::string buf(1 << 16, '\0');
  while (bytes > 0 && in) {
    in.read(buf.data(), std::streamsize(std::min<std::uint64_t>(bytes, buf.size())));
    const auto got = std::size_t(in.gcount());
    h = fnv1a(buf.data(), got, h);
    bytes -= got;
  }
  if (bytes > 0) return ~h;  // shorter than it was: cannot match
  return h;
}

void validate_restart(const Checkpoint& ck, const Case& c, const Particles& initial, const Scene& scene,
                      const std::vector<double>& events, const std::string& dir) {
  const Refuse refuse{c, restart_path(dir)};
  check_clock(ck, c, events, refuse);
  check_particles(ck, c, initial, scene, refuse);
  check_ledger(ck, c, initial, refuse);
  check_outputs(ck, dir, refuse);
}

}  // namespace nappe
