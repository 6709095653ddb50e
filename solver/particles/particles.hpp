#pragma once
// Particle store as structure of arrays (one vector per field, DualSPHysics style).
// Fluid and wall particles live in the same arrays so that one pair loop sees both;
// `kind` tells them apart. Wall particles carry the outward normal of the surface they
// were generated for (used to keep a fluid particle from seeing the far side of a plate).
// Open boundaries (boundaries/) insert and remove particles: `insert` appends one with an id
// the caller gives (never reused), `compact` removes; the order of the store after either is
// fixed by the operations alone (no thread count enters), so results stay bitwise reproducible.
#include <cstdint>
#include <vector>

namespace nappe {

enum class Kind : std::uint8_t { fluid = 0, wall_interface = 1, wall_dummy = 2 };

inline bool is_wall(Kind k) { return k != Kind::fluid; }

struct Particles {
  std::vector<double> x, y, u, v, rho, m;  // state and mass
  std::vector<double> p;                   // pressure (EOS for fluid, Adami for walls)
  std::vector<double> nx, ny;              // wall: outward surface normal; fluid: 0
  std::vector<Kind> kind;
  std::vector<std::uint32_t> id;         // stable identity across re-sorting
  std::vector<std::uint8_t> penetrated;  // fluid: has ever been found inside a solid
  std::vector<std::uint8_t> zone;        // fluid: 0 in the domain, k + 1 in the buffer of open boundary k

  std::size_t size() const { return x.size(); }

  void add(Kind k, double x_, double y_, double u_, double v_, double rho_, double m_, double nx_ = 0.0,
           double ny_ = 0.0) {
    id.push_back(static_cast<std::uint32_t>(x.size()));
    x.push_back(x_);
    y.push_back(y_);
    u.push_back(u_);
    v.push_back(v_);
    rho.push_back(rho_);
    m.push_back(m_);
    p.push_back(0.0);
    nx.push_back(nx_);
    ny.push_back(ny_);
    kind.push_back(k);
    penetrated.push_back(0);
    zone.push_back(0);
  }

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

}  // namespace nappe
