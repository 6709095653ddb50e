#pragma once
// Particle store as structure of arrays (one vector per field, DualSPHysics style).
// Fluid and wall particles live in the same arrays so that one pair loop sees both;
// `kind` tells them apart. Wall particles carry the outward normal of the surface they
// were generated for (used to keep a fluid particle from seeing the far side of a plate).
// Open boundaries (boundaries/) insert and remove particles: `insert` appends one with an id
// the caller gives (never reused), `compact` removes; the order of the store after either is
// fixed by the operations alone (no thread count enters), so results stay bitwise reproducible.
#include <array>
#include <cstdint>
#include <tuple>
#include <vector>

namespace nappe {

enum class Kind : std::uint8_t { fluid = 0, wall_interface = 1, wall_dummy = 2 };

inline bool is_wall(Kind k) { return k != Kind::fluid; }

// The state U = (x, y, u, v, rho) that the integrators advance (and copy: integrators/).
struct ParticleState {
  std::vector<double> x, y, u, v, rho;
};

struct Particles : ParticleState {
  std::vector<double> m;       // mass
  std::vector<double> p;       // pressure (EOS for fluid, Adami for walls)
  std::vector<double> nx, ny;  // wall: outward surface normal; fluid: 0
  // wall: how much farther in front of it along n a fluid particle must stand to see it (m):
  // fluid a sees wall j where (x_a - x_j).n_j > gate_shift_j - wall_gate (physics/scheme.hpp).
  // 0 but for a thin solid's layers beyond its far face in the half-inside layout, where it is
  // the particle's depth behind its surface (geometry/half_inside_walls.cpp); fluid: 0.
  std::vector<double> gate_shift;
  std::vector<Kind> kind;
  std::vector<std::uint32_t> id;         // stable identity across re-sorting
  std::vector<std::uint8_t> penetrated;  // fluid: has ever been found inside a solid
  std::vector<std::uint8_t> zone;        // fluid: 0 in the domain, k + 1 in the buffer of open boundary k

  std::size_t size() const { return x.size(); }

  void add(Kind k, double x_, double y_, double u_, double v_, double rho_, double m_, double nx_ = 0.0,
           double ny_ = 0.0, double gate_shift_ = 0.0);

  // Appends a fluid particle with the given identity and zone (an open boundary's new buffer
  // particle); returns its index.
  std::size_t insert(std::uint32_t id_, std::uint8_t zone_, double x_, double y_, double u_, double v_, double rho_,
                     double m_) {
    add(Kind::fluid, x_, y_, u_, v_, rho_, m_);
    id.back() = id_;
    zone.back() = zone_;
    return x.size() - 1;
  }

  // Reorders every field so that new index i holds old index order[i].
  void permute(const std::vector<std::uint32_t>& order);

  // Keeps only the particles with keep[i] != 0, in their order (lost particles, open boundaries).
  void compact(const std::vector<std::uint8_t>& keep);

  std::size_t count(Kind k) const;
};

// A field of the store: its name and where it lives.
template <class T, class Owner = Particles> struct ParticleField {
  const char* name;
  std::vector<T> Owner::*member;
};

// The fields of the store, each once: the state first, then the rest. for_each_field walks
// them in this order, which is the order of the restart file (run/checkpoint.cpp: a new field,
// or another order, is a new format version). The store's operations on every field (add,
// permute, compact), the restart file's write and read and the integrators' copy of the state
// walk these lists; a field of Particles missing from them fails the static_assert below.
inline constexpr std::array<ParticleField<double, ParticleState>, 5> kStateFields{{
    {"x", &ParticleState::x},
    {"y", &ParticleState::y},
    {"u", &ParticleState::u},
    {"v", &ParticleState::v},
    {"rho", &ParticleState::rho},
}};
inline constexpr std::tuple kOtherFields{
    ParticleField<double>{"m", &Particles::m},
    ParticleField<double>{"p", &Particles::p},
    ParticleField<double>{"nx", &Particles::nx},
    ParticleField<double>{"ny", &Particles::ny},
    ParticleField<double>{"gate_shift", &Particles::gate_shift},
    ParticleField<Kind>{"kind", &Particles::kind},
    ParticleField<std::uint32_t>{"id", &Particles::id},
    ParticleField<std::uint8_t>{"penetrated", &Particles::penetrated},
    ParticleField<std::uint8_t>{"zone", &Particles::zone},
};
inline constexpr std::size_t kParticleFieldCount = kStateFields.size() + std::tuple_size_v<decltype(kOtherFields)>;
static_assert(sizeof(Particles) == kParticleFieldCount * sizeof(std::vector<double>),
              "Particles gained or lost a field: list it in kStateFields or kOtherFields");

// Calls fn(name, field) for every field of ps (a std::vector, const when ps is), in the order
// above.
template <class P, class Fn> void for_each_field(P& ps, Fn&& fn) {
  for (const auto& f : kStateFields) fn(f.name, ps.*f.member);
  std::apply([&](const auto&... f) { (fn(f.name, ps.*f.member), ...); }, kOtherFields);
}

// Appends one particle to every field: the values given, 0 in the others (pressure,
// penetrated, zone), its index as its identity.
inline void Particles::add(Kind k, double x_, double y_, double u_, double v_, double rho_, double m_, double nx_,
                           double ny_, double gate_shift_) {
  const std::size_t i = size();
  for_each_field(*this, [](const char*, auto& f) { f.emplace_back(); });
  x[i] = x_;
  y[i] = y_;
  u[i] = u_;
  v[i] = v_;
  rho[i] = rho_;
  m[i] = m_;
  nx[i] = nx_;
  ny[i] = ny_;
  gate_shift[i] = gate_shift_;
  kind[i] = k;
  id[i] = static_cast<std::uint32_t>(i);
}

}  // namespace nappe
