// scan_to_map's ReferencePoints (cpp/src/grid_mapper/reference_points.cpp) against MRPT's own
// CSimplePointsMap::determineMatching2D (its k-d tree): the same pairs and ratio (what CICP's
// classic algorithm reads), on random walls and scans. The squared distances agree to float
// rounding of the moved scan points (~1e-6 m here), not bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <unordered_map>

#include "grid_mapper/impl.hpp"

namespace {

using gtsom_nav::grid_mapper::ReferencePoints;

// Points along random walls (as a mapped building's occupied cells), and a scan of points near
// some of them plus strays, in the scan's own frame.
void fill(std::mt19937_64& rng, ReferencePoints& ours, mrpt::maps::CSimplePointsMap& theirs,
          mrpt::maps::CSimplePointsMap& scan) {
  std::uniform_real_distribution<double> u(-15.0, 15.0), e(-0.03, 0.03), t(0.0, 1.0);
  for (int w = 0; w < 40; ++w) {
    const double ax = u(rng), ay = u(rng), bx = ax + 0.3 * u(rng), by = ay + 0.3 * u(rng);
    for (int k = 0; k < 60; ++k) {
      const double f = t(rng);
      const auto x = static_cast<float>(ax + f * (bx - ax) + e(rng));
      const auto y = static_cast<float>(ay + f * (by - ay) + e(rng));
      ours.add(x, y);
      theirs.insertPointFast(x, y, 0.0f);
    }
  }
  theirs.mark_as_modified();
  ours.mark_as_modified();
  for (std::size_t i = 0; i < 181; ++i) {
    std::size_t j = static_cast<std::size_t>(t(rng) * static_cast<double>(theirs.size()));
    if (j >= theirs.size()) j = theirs.size() - 1;
    float x = 0, y = 0;
    theirs.getPoint(j, x, y);
    if (i % 7 == 0) x = static_cast<float>(u(rng));  // strays
    scan.insertPointFast(static_cast<float>(x + 0.1 * e(rng)), y, 0.0f);
  }
  scan.mark_as_modified();
}

TEST(ReferencePoints, MatchesAsMrptsKdTreeDoes) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> shift(-0.2, 0.2), turn(-0.05, 0.05);
  for (int trial = 0; trial < 20; ++trial) {
    ReferencePoints ours;
    ours.set_bucket_size(trial % 2 == 0 ? 0.2 : 0.3);
    mrpt::maps::CSimplePointsMap theirs, scan;
    fill(rng, ours, theirs, scan);
    for (int pose = 0; pose < 5; ++pose) {
      const mrpt::poses::CPose2D at(shift(rng), shift(rng), turn(rng));
      mrpt::maps::TMatchingParams p;
      p.maxDistForCorrespondence = pose == 4 ? 2.0f : 0.2f;
      p.maxAngularDistForCorrespondence = pose >= 3 ? 0.087f : 0.0026f;
      p.decimation_other_map_points = 1 + static_cast<std::size_t>(pose % 3);
      p.offset_other_map_points = static_cast<std::size_t>(pose % 3 == 2 ? 1 : 0);
      p.angularDistPivotPoint = mrpt::math::TPoint3D(at.x(), at.y(), 0);
      mrpt::tfest::TMatchingPairList a, b;
      mrpt::maps::TMatchingExtraResults ea, eb;
      ours.determineMatching2D(&scan, at, a, p, ea);
      theirs.determineMatching2D(&scan, at, b, p, eb);
      ASSERT_EQ(a.size(), b.size()) << "trial " << trial << " pose " << pose;
      ASSERT_GT(a.size(), 0u);
      for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i].localIdx, b[i].localIdx);
        EXPECT_EQ(a[i].globalIdx, b[i].globalIdx);
        // Distances within float rounding of coordinates of ~15 m (~1e-6 m).
        EXPECT_NEAR(std::sqrt(a[i].errorSquareAfterTransformation),
                    std::sqrt(b[i].errorSquareAfterTransformation), 1e-5);
      }
      EXPECT_EQ(ea.correspondencesRatio, eb.correspondencesRatio);
      EXPECT_NEAR(std::sqrt(ea.sumSqrDist), std::sqrt(eb.sumSqrDist), 1e-5);
    }
  }
}

TEST(ReferencePoints, ResetAndReindexKeepEveryPointFindable) {
  ReferencePoints ours;
  ours.set_bucket_size(0.2);
  // Points far apart grow the buckets several times; every one must still be its own nearest.
  const float xs[] = {0.0f, 40.0f, -35.0f, 3.0f, 120.0f, -80.0f};
  for (float x : xs) ours.add(x, 0.5f * x);
  ours.reindex();
  mrpt::maps::CSimplePointsMap scan;
  for (float x : xs) scan.insertPointFast(x + 0.01f, 0.5f * x, 0.0f);
  mrpt::maps::TMatchingParams p;
  p.maxDistForCorrespondence = 0.05f;
  mrpt::tfest::TMatchingPairList pairs;
  mrpt::maps::TMatchingExtraResults extra;
  ours.determineMatching2D(&scan, mrpt::poses::CPose2D(0, 0, 0), pairs, p, extra);
  ASSERT_EQ(pairs.size(), 6u);
  for (const auto& m : pairs) EXPECT_EQ(m.globalIdx, m.localIdx);
  ours.reset();
  EXPECT_EQ(ours.size(), 0u);
  ours.determineMatching2D(&scan, mrpt::poses::CPose2D(0, 0, 0), pairs, p, extra);
  EXPECT_TRUE(pairs.empty());
}

// Packing (the periodic rebuild, a checkpoint's load) changes where the points lie, not the
// answers: a reference packed part way, then grown past its buckets, then packed again, pairs
// every scan point with the same reference point (index, coordinates, float distance) as one
// that never packed, including among exact duplicates (ties: the smaller index).
TEST(ReferencePoints, PackedAndRecentPointsAnswerAsUnpacked) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> shift(-0.2, 0.2), turn(-0.05, 0.05), far(-60.0, 60.0);
  for (int trial = 0; trial < 12; ++trial) {
    ReferencePoints plain, packed;
    plain.set_bucket_size(0.2);
    packed.set_bucket_size(0.2);
    mrpt::maps::CSimplePointsMap all, scan;
    ReferencePoints staging;
    fill(rng, staging, all, scan);
    const std::size_t n = all.size();
    for (std::size_t i = 0; i < n; ++i) {
      float x = 0, y = 0;
      all.getPoint(i, x, y);
      if (i % 97 == 5 && i > 0) all.getPoint(i - 1, x, y);  // an exact duplicate: a tie
      if (trial % 3 == 1 && i == 2 * n / 3) {               // far away: the buckets grow
        x = static_cast<float>(far(rng));
        y = static_cast<float>(far(rng));
      }
      plain.add(x, y);
      packed.add(x, y);
      if (i == n / 3) packed.pack();
      if (trial % 2 == 0 && i == n / 2) packed.pack();
    }
    plain.mark_as_modified();
    packed.mark_as_modified();
    for (int pose = 0; pose < 4; ++pose) {
      const mrpt::poses::CPose2D at(shift(rng), shift(rng), turn(rng));
      mrpt::maps::TMatchingParams p;
      p.maxDistForCorrespondence = pose == 3 ? 1.0f : 0.2f;
      p.maxAngularDistForCorrespondence = 0.02f;
      p.angularDistPivotPoint = mrpt::math::TPoint3D(at.x(), at.y(), 0);
      mrpt::tfest::TMatchingPairList a, b;
      mrpt::maps::TMatchingExtraResults ea, eb;
      plain.determineMatching2D(&scan, at, a, p, ea);
      packed.determineMatching2D(&scan, at, b, p, eb);
      ASSERT_EQ(a.size(), b.size()) << "trial " << trial << " pose " << pose;
      ASSERT_GT(a.size(), 0u);
      for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i].localIdx, b[i].localIdx);
        EXPECT_EQ(a[i].globalIdx, b[i].globalIdx);
        EXPECT_EQ(a[i].global.x, b[i].global.x);
        EXPECT_EQ(a[i].global.y, b[i].global.y);
        EXPECT_EQ(a[i].errorSquareAfterTransformation, b[i].errorSquareAfterTransformation);
      }
      EXPECT_EQ(ea.correspondencesRatio, eb.correspondencesRatio);
      EXPECT_EQ(ea.sumSqrDist, eb.sumSqrDist);
    }
  }
}

// scan_to_map's cell table answers as a hash map of keys would: the same index for a key seen
// before, the fresh one for a new key, over cells packed from coordinates on both sides of zero
// (as GridMapper's cell_key packs them), runs along walls and arbitrary 64-bit keys.
TEST(CellTable, AnswersAsAHashMapOfKeys) {
  gtsom_nav::grid_mapper::CellTable table;
  std::unordered_map<std::int64_t, std::size_t> expected;
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<std::int64_t> coord(-300, 300);
  auto pack = [](std::int64_t gx, std::int64_t gy) {
    return static_cast<std::int64_t>((static_cast<std::uint64_t>(gx) << 32) ^
                                     (static_cast<std::uint64_t>(gy) & 0xffffffffULL));
  };
  std::size_t next = 0;
  auto check = [&](std::int64_t key) {
    const auto [it, fresh] = expected.try_emplace(key, next);
    const auto got = table.find_or_insert(key, next);
    ASSERT_EQ(got.second, fresh) << key;
    ASSERT_EQ(got.first, it->second) << key;
    if (fresh) ++next;
  };
  for (int i = 0; i < 20000; ++i) {
    const int kind = i % 3;
    if (kind == 0) {
      check(pack(coord(rng), coord(rng)));
    } else if (kind == 1) {  // a wall: a run of neighbouring cells
      const std::int64_t x = coord(rng), y = coord(rng);
      for (int k = 0; k < 12; ++k) check(pack(x + k, y - k / 2));
    } else {
      check(static_cast<std::int64_t>(rng()));
    }
  }
  EXPECT_GT(next, 10000u);
  EXPECT_LT(next, 20000u * 5);  // keys did repeat
  table.clear();
  EXPECT_TRUE(table.find_or_insert(pack(0, 0), 7).second);
  EXPECT_EQ(table.find_or_insert(pack(0, 0), 9).first, 7u);
}

}  // namespace
