// Cell linked list (docs/method.md section 3, "Neighbours"): the pairs within the kernel
// support found through the 3x3 stencil equal brute force, on uniform and clustered random sets,
// particles exactly on cell edges, the empty set and a single particle; between rebuilds,
// particles that moved less than skin/2 are still found; rebuild() permutes every field of the
// store consistently (checked through the stable ids). The neighbour lists that rebuild() makes
// (radius = cell size) equal brute force on mixed fluid/wall sets, split fluid then walls, walls
// listing fluid only, in ascending order; after moves below skin/2 they still hold every pair
// within the support. Verlet's criterion: covers(), update(), invalidate(), missing_pairs() (the
// debug check) and lists rebuilt from saved reference positions. A periodic strip: the lists
// equal brute force with the nearest image in x, also after moves that carry particles across
// the seam and their wrap back into the strip.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "particles/neighbour_grid.hpp"

namespace {

using namespace nappe;
using PairSet = std::set<std::pair<std::uint32_t, std::uint32_t>>;  // by id, (id_i, id_j), i != j

constexpr double kH = 0.01, kSupport = 3.0 * kH, kCell = kSupport + 0.2 * kH;  // as run_case does

PairSet brute_force(const Particles& ps, double support) {
  PairSet out;
  for (std::size_t i = 0; i < ps.size(); ++i)
    for (std::size_t j = 0; j < ps.size(); ++j) {
      const double dx = ps.x[i] - ps.x[j], dy = ps.y[i] - ps.y[j];
      if (i != j && dx * dx + dy * dy < support * support) out.emplace(ps.id[i], ps.id[j]);
    }
  return out;
}

// Pairs through for_each_candidate, and checks stencil() gives the same candidates.
PairSet via_grid(const Particles& ps, const NeighbourGrid& g, double support) {
  PairSet out;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    std::vector<std::uint32_t> a, b;
    g.for_each_candidate(ps.x[i], ps.y[i], [&](std::uint32_t j) { a.push_back(j); });
    const auto rows = g.stencil(ps.x[i], ps.y[i]);
    for (int k = 0; k < 3; ++k)
      for (std::uint32_t j = rows.begin[k]; j < rows.end[k]; ++j) b.push_back(j);
    EXPECT_EQ(a, b) << "stencil() and for_each_candidate() disagree for particle " << i;
    for (std::uint32_t j : a) {
      EXPECT_LT(j, ps.size());
      const double dx = ps.x[i] - ps.x[j], dy = ps.y[i] - ps.y[j];
      if (j != i && dx * dx + dy * dy < support * support) {
        const bool fresh = out.emplace(ps.id[i], ps.id[j]).second;
        EXPECT_TRUE(fresh) << "candidate " << j << " listed twice for " << i;
      }
    }
  }
  return out;
}

void add_fluid(Particles& ps, double x, double y) { ps.add(Kind::fluid, x, y, 0, 0, 1000, 0.1); }

Particles uniform_set(std::size_t n, unsigned seed, double side) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(-0.5 * side, 0.5 * side);
  Particles ps;
  for (std::size_t i = 0; i < n; ++i) add_fluid(ps, U(rng), U(rng));
  return ps;
}

// A few tight clusters (many particles per cell, coincident points) and far outliers (a sparse
// grid of mostly empty cells).
Particles clustered_set(std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> N(0.0, 0.3 * kH);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  Particles ps;
  const double cx[3] = {0.0, 0.05, 0.4}, cy[3] = {0.0, 0.01, -0.3};
  for (std::size_t i = 0; i < n; ++i) {
    const int c = static_cast<int>(i % 3);
    if (i % 50 == 49) add_fluid(ps, U(rng), U(rng));
    else if (i % 37 == 0) add_fluid(ps, cx[c], cy[c]);  // exact duplicates
    else add_fluid(ps, cx[c] + N(rng), cy[c] + N(rng));
  }
  return ps;
}

void expect_grid_equals_brute_force(Particles ps, const char* what) {
  const PairSet brute = brute_force(ps, kSupport);
  NeighbourGrid g;
  g.rebuild(ps, kCell);
  const PairSet grid = via_grid(ps, g, kSupport);
  EXPECT_EQ(grid.size(), brute.size()) << what;
  EXPECT_TRUE(grid == brute) << what << ": the grid misses or invents pairs";
}

TEST(NeighbourGrid, UniformRandomSetsMatchBruteForce) {
  for (std::size_t n : {2u, 17u, 300u, 1500u})
    for (unsigned seed : {1u, 2u, 3u}) {
      Particles ps = uniform_set(n, seed, 0.02 * std::sqrt(double(n)));  // ~0.5 to 25 per cell
      expect_grid_equals_brute_force(ps, "uniform");
    }
}

TEST(NeighbourGrid, ClusteredSetsMatchBruteForce) {
  for (unsigned seed : {4u, 5u, 6u}) expect_grid_equals_brute_force(clustered_set(1200, seed), "clustered");
}

TEST(NeighbourGrid, ParticlesOnCellEdgesAndAtExactlyTheSupport) {
  // Lattices whose rows and columns fall exactly on cell edges (rebuild puts the grid origin one
  // cell below the smallest coordinate, so multiples of the cell size from it are edges), and a
  // lattice of spacing support / 2, which has pairs at exactly r = support (excluded: r < support).
  for (double spacing : {kCell, 0.5 * kCell, 0.5 * kSupport, kSupport / 3.0}) {
    Particles ps;
    for (int a = 0; a < 12; ++a)
      for (int b = 0; b < 12; ++b) add_fluid(ps, 0.3 + a * spacing, -0.1 + b * spacing);
    expect_grid_equals_brute_force(ps, "edge lattice");
  }
}

TEST(NeighbourGrid, EmptySetAndSingleParticle) {
  Particles ps;
  NeighbourGrid g;
  g.rebuild(ps, kCell);
  int calls = 0;
  g.for_each_candidate(0.0, 0.0, [&](std::uint32_t) { ++calls; });
  g.for_each_candidate(5.0, -7.0, [&](std::uint32_t) { ++calls; });  // far outside: clamped
  EXPECT_EQ(calls, 0);
  EXPECT_EQ(ps.size(), 0u);

  add_fluid(ps, 1.5, -2.5);
  g.rebuild(ps, kCell);
  std::vector<std::uint32_t> seen;
  g.for_each_candidate(1.5, -2.5, [&](std::uint32_t j) { seen.push_back(j); });
  EXPECT_EQ(seen, std::vector<std::uint32_t>{0});
  EXPECT_TRUE(via_grid(ps, g, kSupport).empty());
}

// Moves every particle by a random vector shorter than half the skin (0.2 h here).
void move_below_half_the_skin(Particles& ps, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ang(0.0, 2.0 * M_PI), len(0.0, 0.49 * 0.2 * kH);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const double a = ang(rng), l = len(rng);
    ps.x[i] += l * std::cos(a);
    ps.y[i] += l * std::sin(a);
  }
}

TEST(NeighbourGrid, PairsStillFoundAfterMovesSmallerThanHalfTheSkin) {
  // The header's promise: between rebuilds, moves below skin/2 keep every pair within the
  // support in the stencil (the integrator relies on it within one step).
  Particles ps = uniform_set(1500, 7, 0.02 * std::sqrt(1500.0));
  NeighbourGrid g;
  g.rebuild(ps, kCell);
  move_below_half_the_skin(ps, 8);
  EXPECT_TRUE(via_grid(ps, g, kSupport) == brute_force(ps, kSupport));
}

// A random set of fluid and wall particles (a third walls, some of them interface particles).
Particles mixed_set(std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  const double side = 0.02 * std::sqrt(double(n));
  std::uniform_real_distribution<double> U(-0.5 * side, 0.5 * side);
  Particles ps;
  for (std::size_t i = 0; i < n; ++i) {
    const Kind k = i % 3 == 0 ? (i % 2 ? Kind::wall_interface : Kind::wall_dummy) : Kind::fluid;
    ps.add(k, U(rng), U(rng), 0, 0, 1000, 0.1);
  }
  return ps;
}

// Checks the lists of every particle against brute force within `radius` (fluid and wall parts).
void expect_lists_hold(const Particles& ps, const NeighbourGrid& g, double radius, bool exact) {
  for (std::size_t i = 0; i < ps.size(); ++i) {
    std::vector<std::uint32_t> want_fluid, want_wall;
    for (std::size_t j = 0; j < ps.size(); ++j) {
      const double dx = ps.x[i] - ps.x[j], dy = ps.y[i] - ps.y[j];
      if (j == i || dx * dx + dy * dy >= radius * radius) continue;
      if (ps.kind[j] == Kind::fluid) want_fluid.push_back(static_cast<std::uint32_t>(j));
      else if (ps.kind[i] == Kind::fluid) want_wall.push_back(static_cast<std::uint32_t>(j));
    }
    const auto f = g.fluid_neighbours(i), w = g.wall_neighbours(i);
    const std::vector<std::uint32_t> got_fluid(f.first, f.first + f.n), got_wall(w.first, w.first + w.n);
    EXPECT_TRUE(std::is_sorted(got_fluid.begin(), got_fluid.end()) && std::is_sorted(got_wall.begin(), got_wall.end()))
        << "particle " << i;
    for (auto j : got_fluid) EXPECT_EQ(ps.kind[j], Kind::fluid);
    for (auto j : got_wall) EXPECT_NE(ps.kind[j], Kind::fluid);
    if (ps.kind[i] != Kind::fluid) { EXPECT_TRUE(got_wall.empty()) << "a wall particle lists only fluid"; }
    if (exact) {
      EXPECT_EQ(got_fluid, want_fluid) << "particle " << i;
      EXPECT_EQ(got_wall, want_wall) << "particle " << i;
    } else {  // every pair within the radius is listed
      for (auto j : want_fluid) EXPECT_TRUE(std::binary_search(got_fluid.begin(), got_fluid.end(), j)) << i << "-" << j;
      for (auto j : want_wall) EXPECT_TRUE(std::binary_search(got_wall.begin(), got_wall.end(), j)) << i << "-" << j;
    }
  }
}

TEST(NeighbourGrid, ListsMatchBruteForceForFluidAndWalls) {
  for (std::size_t n : {1u, 40u, 900u})
    for (unsigned seed : {11u, 12u}) {
      Particles ps = mixed_set(n, seed);
      NeighbourGrid g;
      g.rebuild(ps, kCell);
      expect_lists_hold(ps, g, kCell, true);
    }
}

TEST(NeighbourGrid, ListsHoldEveryPairWithinTheSupportAfterMovesBelowHalfTheSkin) {
  Particles ps = mixed_set(1500, 13);
  NeighbourGrid g;
  g.rebuild(ps, kCell);
  move_below_half_the_skin(ps, 14);
  expect_lists_hold(ps, g, kSupport, false);
}

TEST(NeighbourGrid, RebuildPermutesEveryFieldConsistently) {
  Particles ps = uniform_set(2000, 9, 0.8);
  std::vector<Kind> kinds{Kind::fluid, Kind::wall_interface, Kind::wall_dummy};
  const auto field = [](std::uint32_t id, double k) { return k * 1000.0 + id; };  // per-field tag
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const auto id = ps.id[i];
    ps.u[i] = field(id, 1);
    ps.v[i] = field(id, 2);
    ps.rho[i] = field(id, 3);
    ps.m[i] = field(id, 4);
    ps.p[i] = field(id, 5);
    ps.nx[i] = field(id, 6);
    ps.ny[i] = field(id, 7);
    ps.kind[i] = kinds[id % 3];
    ps.penetrated[i] = static_cast<std::uint8_t>(id % 2);
  }
  const std::vector<double> x0 = ps.x, y0 = ps.y;  // indexed by id (= initial index)
  NeighbourGrid g;
  g.rebuild(ps, kCell);
  ASSERT_EQ(ps.size(), 2000u);
  std::vector<int> seen(ps.size(), 0);
  std::size_t moved = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const auto id = ps.id[i];
    ASSERT_LT(id, ps.size());
    ++seen[id];
    moved += id != i;
    EXPECT_EQ(ps.x[i], x0[id]);
    EXPECT_EQ(ps.y[i], y0[id]);
    EXPECT_EQ(ps.u[i], field(id, 1));
    EXPECT_EQ(ps.v[i], field(id, 2));
    EXPECT_EQ(ps.rho[i], field(id, 3));
    EXPECT_EQ(ps.m[i], field(id, 4));
    EXPECT_EQ(ps.p[i], field(id, 5));
    EXPECT_EQ(ps.nx[i], field(id, 6));
    EXPECT_EQ(ps.ny[i], field(id, 7));
    EXPECT_EQ(ps.kind[i], kinds[id % 3]);
    EXPECT_EQ(ps.penetrated[i], id % 2);
  }
  EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](int c) { return c == 1; })) << "ids not a permutation";
  EXPECT_GT(moved, ps.size() / 2) << "a random set should be reordered by the cell sort";
  // Sorted by cell: every particle lies in one of its own stencil rows, and the rows of a
  // particle are contiguous ranges in increasing order.
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const auto r = g.stencil(ps.x[i], ps.y[i]);
    EXPECT_TRUE(r.begin[1] <= i && i < r.end[1]) << "particle " << i << " not in its own cell row";
    EXPECT_LE(r.end[0], r.begin[1]);
    EXPECT_LE(r.end[1], r.begin[2]);
  }
  // A second rebuild of a sorted set keeps the order (the sort is stable).
  const std::vector<std::uint32_t> ids = ps.id;
  g.rebuild(ps, kCell);
  EXPECT_EQ(ps.id, ids);
}

TEST(Particles, CompactKeepsTheFlaggedParticlesInOrder) {
  Particles ps = uniform_set(10, 10, 1.0);
  std::vector<std::uint8_t> keep{1, 0, 1, 1, 0, 0, 1, 1, 1, 0};
  const std::vector<double> x0 = ps.x;
  ps.compact(keep);
  ASSERT_EQ(ps.size(), 6u);
  const std::vector<std::uint32_t> want{0, 2, 3, 6, 7, 8};
  EXPECT_EQ(ps.id, want);
  for (std::size_t i = 0; i < ps.size(); ++i) EXPECT_EQ(ps.x[i], x0[want[i]]);
  EXPECT_EQ(ps.count(Kind::fluid), 6u);
  for_each_field(ps, [](const char* name, const auto& f) { EXPECT_EQ(f.size(), 6u) << name; });
}

}  // namespace

// Verlet's criterion (Verlet 1967) as the time loop uses it: covers() holds while every particle
// is less than skin/2 from where the lists were built, and then missing_pairs() (the lists
// against a fresh build) finds nothing; update() keeps the lists until the displacement plus the
// step's move reaches skin/2, and rebuilds after invalidate(); lists rebuilt from the reference
// positions (a restart) are the lists the run had.
TEST(NeighbourGrid, VerletCriterionKeepsEveryPairAndUpdateRebuildsOnlyWhenItMust) {
  constexpr double kSkin = kCell - kSupport;  // 0.2 h
  Particles ps = mixed_set(1500, 21);
  NeighbourGrid g;
  g.rebuild(ps, kCell);
  EXPECT_TRUE(g.covers(ps, kSkin));
  EXPECT_TRUE(g.missing_pairs(ps, kSupport).empty());
  for (unsigned k = 0; k < 3; ++k) {  // three steps of moves below half the skin in total
    for (std::size_t i = 0; i < ps.size(); ++i)
      if (ps.kind[i] == Kind::fluid) {
        ps.x[i] += 0.16 * kSkin * std::cos(0.7 * double(i) + k);
        ps.y[i] += 0.16 * kSkin * std::sin(0.7 * double(i) + k);
      }
    ASSERT_TRUE(g.covers(ps, kSkin)) << "step " << k;
    EXPECT_TRUE(g.missing_pairs(ps, kSupport).empty()) << "step " << k;
    EXPECT_FALSE(g.update(ps, kCell, kSkin, 0.0)) << "rebuilt although no particle moved skin/2";
  }
  EXPECT_TRUE(g.update(ps, kCell, kSkin, 0.5 * kSkin)) << "the next step could break the criterion";
  // Past skin/2 the criterion fails, and pairs can be missed: one particle pushed far from its place.
  const std::size_t i0 = 5;
  ps.x[i0] += 5 * kCell;
  EXPECT_FALSE(g.covers(ps, kSkin));
  EXPECT_FALSE(g.missing_pairs(ps, kSupport).empty());
  EXPECT_TRUE(g.update(ps, kCell, kSkin, 0.0));
  EXPECT_TRUE(g.missing_pairs(ps, kSupport).empty());
  // Inserted or removed particles: invalid until rebuilt.
  g.invalidate();
  EXPECT_FALSE(g.covers(ps, kSkin));
  EXPECT_TRUE(g.update(ps, kCell, kSkin, 0.0));
  add_fluid(ps, 0.0, 0.0);
  EXPECT_FALSE(g.valid_for(ps));
  EXPECT_TRUE(g.update(ps, kCell, kSkin, 0.0));
}

TEST(NeighbourGrid, ListsRebuiltFromTheReferencePositionsAreTheSame) {
  Particles ps = mixed_set(900, 22);
  NeighbourGrid g;
  g.rebuild(ps, kCell);
  for (std::size_t i = 0; i < ps.size(); ++i) ps.x[i] += 0.3 * (kCell - kSupport) * std::sin(double(i));
  const std::vector<std::uint32_t> ids = ps.id;
  NeighbourGrid h;  // as after a restart: the store in its order, the reference positions saved
  h.rebuild(ps, kCell, g.x_reference(), g.y_reference());
  EXPECT_EQ(ps.id, ids) << "the store is already in the order of its reference positions";
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const auto a = g.fluid_neighbours(i), b = h.fluid_neighbours(i), c = g.wall_neighbours(i), d = h.wall_neighbours(i);
    ASSERT_EQ(std::vector<std::uint32_t>(a.first, a.first + a.n), std::vector<std::uint32_t>(b.first, b.first + b.n));
    ASSERT_EQ(std::vector<std::uint32_t>(c.first, c.first + c.n), std::vector<std::uint32_t>(d.first, d.first + d.n));
  }
  EXPECT_EQ(g.max_displacement(ps), h.max_displacement(ps));
}

// A periodic x (domain.periodic_x): every pair within the radius by the nearest image in x, as
// sets (the seam's column comes in stencil order), on strips of exactly three cells and wider.
void expect_periodic_lists(const Particles& ps, const NeighbourGrid& g, double radius, double length, bool exact) {
  for (std::size_t i = 0; i < ps.size(); ++i) {
    std::set<std::uint32_t> want, got;
    for (std::size_t j = 0; j < ps.size(); ++j) {
      double dx = ps.x[i] - ps.x[j];
      dx -= length * std::nearbyint(dx / length);
      const double dy = ps.y[i] - ps.y[j];
      if (j == i || dx * dx + dy * dy >= radius * radius) continue;
      if (ps.kind[j] == Kind::fluid || ps.kind[i] == Kind::fluid) want.insert(static_cast<std::uint32_t>(j));
    }
    for (const auto sp : {g.fluid_neighbours(i), g.wall_neighbours(i)})
      for (std::size_t k = 0; k < sp.n; ++k) EXPECT_TRUE(got.insert(sp.first[k]).second) << "listed twice: " << i;
    if (exact) {
      EXPECT_EQ(got, want) << "particle " << i;
    } else {
      for (auto j : want) EXPECT_TRUE(got.count(j)) << i << "-" << j;
    }
  }
}

TEST(NeighbourGrid, PeriodicStripListsMatchBruteForceWithTheNearestImage) {
  for (const double cells : {3.0, 3.7, 6.0}) {
    const double length = cells * kCell, x0 = -0.013;
    std::mt19937_64 rng(21);
    std::uniform_real_distribution<double> X(x0, x0 + length), Y(0.0, 0.1);
    Particles ps;
    for (std::size_t i = 0; i < 600; ++i) {
      const Kind k = i % 4 == 0 ? Kind::wall_dummy : Kind::fluid;
      ps.add(k, X(rng), Y(rng), 0, 0, 1000, 0.1);
    }
    NeighbourGrid g;
    g.set_periodic_x(x0, length);
    g.rebuild(ps, kCell);
    EXPECT_EQ(g.period_x(), length);
    expect_periodic_lists(ps, g, kCell, length, true);
    // Moves below skin/2, then the wrap into the strip the run does after a step: still covered.
    move_below_half_the_skin(ps, 22);
    for (std::size_t i = 0; i < ps.size(); ++i) {
      if (ps.x[i] < x0) ps.x[i] += length;
      if (ps.x[i] >= x0 + length) ps.x[i] -= length;
    }
    EXPECT_TRUE(g.covers(ps, 0.2 * kH)) << "a wrap is no displacement";
    expect_periodic_lists(ps, g, kSupport, length, false);
    EXPECT_TRUE(g.missing_pairs(ps, kSupport).empty());
  }
}
