// The GTSOM on streams of well-separated prototypes: growth to the data, holding its size,
// one group per prototype, forgetting a prototype it stops seeing; the library's reading (the
// defaults) and the paper's with the stimulus and guard variants.
#include <gtest/gtest.h>

#include <cstdlib>
#include <random>
#include <vector>

#include "gtsom_nav/gtsom.hpp"

using gtsom_nav::Gtsom;
using gtsom_nav::GtsomParams;
using gtsom_nav::GtsomStep;
using gtsom_nav::StimulusMode;
using gtsom_nav::UnitId;

namespace {

GtsomParams no_memory(GtsomParams p) {
  p.temporal_memory = false;
  return p;
}

// The paper's reading without temporal memory.
GtsomParams no_memory() { return no_memory(GtsomParams::paper()); }

}  // namespace

namespace {

// Samples around k = 3 prototypes far apart (pairwise distance >= 6), noise sigma = 0.1, in
// blocks of 100 steps at one prototype (as a robot stays a while in one place).
struct PrototypeStream {
  explicit PrototypeStream(unsigned seed) : rng(seed) {}
  Eigen::VectorXd sample(int k) {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(4);
    if (k > 0) x[k - 1] = 6.0;
    for (int i = 0; i < 4; ++i) x[i] += noise(rng);
    return x;
  }
  int nearest_prototype(const Eigen::VectorXd& w) const {
    int nearest = 0;
    double best = w.norm();
    for (int k = 1; k <= 2; ++k) {
      Eigen::VectorXd c = Eigen::VectorXd::Zero(4);
      c[k - 1] = 6.0;
      if ((w - c).norm() < best) best = (w - c).norm(), nearest = k;
    }
    return nearest;
  }
  std::mt19937 rng;
  std::normal_distribution<double> noise{0.0, 0.1};
};

// The seed of the growth test; GTSOM_GROWTH_SEED overrides it (to check other seeds by hand).
unsigned growth_seed() {
  const char* env = std::getenv("GTSOM_GROWTH_SEED");
  return env ? static_cast<unsigned>(std::atoi(env)) : 1u;
}

// `steps` steps on prototypes 0..k-1, a block of 100 steps at one drawn at random; returns the
// unit count after every 1000 steps, and counts the units removed into *removed if given.
std::vector<int> feed(Gtsom& g, PrototypeStream& stream, int k, int steps, int* removed = nullptr) {
  std::uniform_int_distribution<int> pick(0, k - 1);
  int proto = 0;
  std::vector<int> sizes;
  for (int t = 0; t < steps; ++t) {
    if (t % 100 == 0) proto = pick(stream.rng);
    const GtsomStep s = g.step(stream.sample(proto));
    if (removed) *removed += static_cast<int>(s.removed.size());
    if (t % 1000 == 999) sizes.push_back(g.n_units());
  }
  return sizes;
}

// No steady growth over the second half of 40,000 steps (sizes: one per 1000 steps).
void expect_holds_its_size(const std::vector<int>& sizes) {
  const int at_20k = sizes[19];
  for (int i = 20; i < 40; ++i) EXPECT_LE(sizes[i], at_20k * 3 / 2) << "at step " << (i + 1) * 1000;
}

// Every group lies around a single prototype and every prototype has exactly one.
void expect_one_group_per_prototype(const Gtsom& g, const PrototypeStream& stream, int k) {
  std::vector<int> groups_at(k, 0);
  for (const auto& group : g.groups()) {
    const int proto = stream.nearest_prototype(g.weight(group.front()));
    ASSERT_LT(proto, k) << "a group around an abandoned prototype";
    ++groups_at[proto];
    for (UnitId id : group) {
      EXPECT_EQ(stream.nearest_prototype(g.weight(id)), proto) << "a group spans two prototypes";
    }
  }
  EXPECT_EQ(groups_at, std::vector<int>(k, 1));
}

}  // namespace

// With the GWR reading of the stimulus and the min-age removal guard, the network grows to
// the data, one group per prototype, holds its size, and forgets a prototype it stops seeing.
// (Under the literal reading, every unit stimulated, it keeps inserting units at this noise
// level: see the docs.)
TEST(GtsomGrowth, GrowsToThePrototypesThenHoldsAndForgetsAnUnvisitedOne) {
  GtsomParams p = no_memory();
  p.stimulus = StimulusMode::winner_and_neighbours;
  p.removal_guard = gtsom_nav::RemovalGuard::min_age;
  Gtsom g(4, p);
  PrototypeStream stream(growth_seed());
  const std::vector<int> sizes = feed(g, stream, 3, 40000);
  EXPECT_GT(sizes[19], 10);
  expect_holds_its_size(sizes);
  expect_one_group_per_prototype(g, stream, 3);
  // group_of(u) is the component groups() lists for u, whichever member asks.
  for (const auto& group : g.groups()) {
    for (UnitId id : group) EXPECT_EQ(g.group_of(id), group);
  }
  EXPECT_THROW(g.group_of(-5), std::out_of_range);

  // Stop visiting prototype 2: its units' habituation recovers past 0.99 and they go.
  int removed = 0;
  feed(g, stream, 2, 20000, &removed);
  EXPECT_GT(removed, 0);
  for (UnitId id : g.ids()) {
    EXPECT_NE(stream.nearest_prototype(g.weight(id)), 2) << "a unit of prototype 2 survived";
  }
  EXPECT_EQ(g.groups().size(), 2u);
}

// Under the literal reading every unit is stimulated; far units (distance 6) still settle
// at h* = 1 / (1 + e^-6) > 0.99, so an unvisited prototype is forgotten there too, with the
// min-age guard. (With the once-habituated guard, units of a dense blob that never fell below
// h_T = 0.7 are never removed.)
TEST(GtsomRemoval, LiteralReadingForgetsAFarPrototype) {
  GtsomParams p = no_memory();
  p.removal_guard = gtsom_nav::RemovalGuard::min_age;
  Gtsom g(4, p);
  PrototypeStream stream(3);
  feed(g, stream, 3, 20000);
  int near2 = 0;
  for (UnitId id : g.ids()) near2 += stream.nearest_prototype(g.weight(id)) == 2;
  ASSERT_GT(near2, 0);
  feed(g, stream, 2, 20000);
  for (UnitId id : g.ids()) EXPECT_NE(stream.nearest_prototype(g.weight(id)), 2);
}

// The defaults (winner-only stimulus, kappa = 0.1, min-age guard, removal at 0.999): the same
// growth, hold and one group per prototype; an abandoned prototype's units recover past 0.999
// in ~34k steps without a win and go.
TEST(GtsomGrowth, DefaultsGrowHoldAndForget) {
  Gtsom g(4, no_memory(GtsomParams{}));
  PrototypeStream stream(growth_seed());
  const std::vector<int> sizes = feed(g, stream, 3, 40000);
  EXPECT_GE(sizes[19], 3);
  expect_holds_its_size(sizes);
  expect_one_group_per_prototype(g, stream, 3);

  int removed = 0;
  feed(g, stream, 2, 60000, &removed);
  EXPECT_GT(removed, 0);
  expect_one_group_per_prototype(g, stream, 2);
}

// The unit cap holds even where the data asks for more.
TEST(GtsomCap, MaxUnitsStopsInsertion) {
  GtsomParams p = no_memory();
  p.max_units = 3;
  p.habituation_threshold = 1.0;
  Gtsom g(4, p);
  PrototypeStream stream(5);
  for (int t = 0; t < 5000; ++t) g.step(stream.sample((t / 100) % 3));
  EXPECT_LE(g.n_units(), 3);
}
