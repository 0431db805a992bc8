// GridMapper checkpoints: a resumed mapper continues bit for bit in every mode; equal mappers
// write equal bytes; foreign, older, newer, truncated and corrupt streams are refused.
#include "grid_mapper_test_util.hpp"

// ---- checkpoints: save, load, resume -------------------------------------------------------

namespace {

// One input of a mapper, as the World gave it: an episode start or a step.
struct Event {
  bool reset = false;
  RangeScan scan;
  Odometry odometry;
  Pose2D true_pose;
};

// A seeded, collision-avoiding random walk in the cross maze. Episodes end as the World ends
// them, and also at the steps in `forced_resets`, in the middle of an episode.
std::vector<Event> record_world(int steps, std::uint64_t world_seed, std::uint64_t action_seed,
                                const std::vector<int>& forced_resets) {
  gtsom_nav::World w(gtsom_nav::Maze::builtin("cross"), {}, world_seed);
  std::mt19937_64 rng(action_seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Event> out;
  bool need_reset = true;
  for (int k = 0; k < steps; ++k) {
    if (need_reset ||
        std::find(forced_resets.begin(), forced_resets.end(), k) != forced_resets.end()) {
      const gtsom_nav::WorldStep& r = w.reset();
      out.push_back({true, r.scan, {}, r.true_pose});
    }
    const bool room = w.last_step().scan.ranges[8] > 0.5 + 0.15 + 0.1;  // ray 8: straight ahead
    const int a = room && u(rng) < 0.7 ? 2 : (u(rng) < 0.5 ? 0 : 1);
    const gtsom_nav::WorldStep& st = w.step(static_cast<gtsom_nav::Action>(a));
    out.push_back({false, st.scan, st.odometry, st.true_pose});
    need_reset = st.outcome != gtsom_nav::Outcome::running;
  }
  return out;
}

// Feeds events [from, to) and returns what each update() returned.
std::vector<MapperUpdate> feed(GridMapper& m, const std::vector<Event>& ev, std::size_t from,
                               std::size_t to) {
  std::vector<MapperUpdate> out;
  for (std::size_t i = from; i < to; ++i) {
    if (ev[i].reset) {
      m.reset_episode(ev[i].true_pose, &ev[i].scan);
    } else {
      out.push_back(m.update(ev[i].scan, ev[i].odometry, &ev[i].true_pose));
    }
  }
  return out;
}

std::string to_bytes(const GridMapper& m) {
  std::ostringstream os(std::ios::binary);
  m.save(os);
  return os.str();
}

GridMapper from_bytes(const std::string& bytes) {
  std::istringstream is(bytes, std::ios::binary);
  return GridMapper::load(is);
}

// Checkpoints compared without printing kilobytes of binary on failure.
::testing::AssertionResult same_bytes(const std::string& a, const std::string& b) {
  if (a == b) return ::testing::AssertionSuccess();
  std::size_t i = 0;
  while (i < a.size() && i < b.size() && a[i] == b[i]) ++i;
  return ::testing::AssertionFailure()
         << "checkpoints of " << a.size() << " and " << b.size() << " bytes differ from byte " << i;
}

// Bit for bit: NaN equals NaN, 0.0 differs from -0.0.
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expect_same_pose(const Pose2D& a, const Pose2D& b, const std::string& where) {
  EXPECT_TRUE(same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.theta, b.theta))
      << where << ": (" << a.x << ", " << a.y << ", " << a.theta << ") vs (" << b.x << ", " << b.y
      << ", " << b.theta << ")";
}

void expect_same_cov(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b, const std::string& where) {
  for (int i = 0; i < 9; ++i)
    EXPECT_TRUE(same_bits(a.data()[i], b.data()[i])) << where << ": covariance entry " << i;
}

void expect_same_updates(const std::vector<MapperUpdate>& a, const std::vector<MapperUpdate>& b,
                         const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string where = what + ", update " + std::to_string(i);
    expect_same_pose(a[i].pose, b[i].pose, where);
    expect_same_cov(a[i].covariance, b[i].covariance, where);
    EXPECT_EQ(a[i].has_covariance, b[i].has_covariance) << where;
    EXPECT_EQ(a[i].corrected, b[i].corrected) << where;
    EXPECT_TRUE(same_bits(a[i].position_error, b[i].position_error)) << where;
    if (::testing::Test::HasFailure()) return;  // one report, not thousands
  }
}

// Everything a mapper shows: pose, covariance, statistics, step count and the whole grid.
void expect_same_mapper(const GridMapper& a, const GridMapper& b, const std::string& what) {
  expect_same_pose(a.pose(), b.pose(), what);
  expect_same_cov(a.covariance(), b.covariance(), what);
  EXPECT_EQ(a.steps(), b.steps()) << what;
  const auto& ea = a.episode_records();
  const auto& eb = b.episode_records();
  ASSERT_EQ(ea.size(), eb.size()) << what;
  for (std::size_t i = 0; i < ea.size(); ++i) {
    EXPECT_EQ(ea[i].steps, eb[i].steps) << what << ", episode " << i;
    EXPECT_EQ(ea[i].evaluated_steps, eb[i].evaluated_steps) << what << ", episode " << i;
    EXPECT_TRUE(same_bits(ea[i].ate, eb[i].ate)) << what << ", episode " << i;
    EXPECT_TRUE(same_bits(ea[i].final_position_error, eb[i].final_position_error))
        << what << ", episode " << i;
  }
  const OccupancyGrid ga = a.occupancy_grid(), gb = b.occupancy_grid();
  EXPECT_TRUE(same_bits(ga.resolution, gb.resolution)) << what;
  EXPECT_TRUE(same_bits(ga.origin_x, gb.origin_x) && same_bits(ga.origin_y, gb.origin_y)) << what;
  ASSERT_EQ(ga.width, gb.width) << what;
  ASSERT_EQ(ga.height, gb.height) << what;
  EXPECT_TRUE(ga.probability == gb.probability) << what << ": grids differ";
}

// A prior map for mcl: a ground_truth run through the same maze.
OccupancyGrid cross_prior_map() {
  GridMapper m(params_for(LocalizationMode::ground_truth), 1);
  const auto ev = record_world(800, 77, 78, {});
  feed(m, ev, 0, ev.size());
  return m.occupancy_grid();
}

std::optional<OccupancyGrid> prior_for(LocalizationMode mode) {
  if (mode != LocalizationMode::mcl) return std::nullopt;
  static const OccupancyGrid prior = cross_prior_map();
  return prior;
}

std::size_t index_of_step(const std::vector<Event>& ev, int step) {
  int k = 0;
  for (std::size_t i = 0; i < ev.size(); ++i) {
    if (!ev[i].reset && k++ == step) return i;
  }
  return ev.size();
}

class GridMapperCheckpoint : public ::testing::TestWithParam<LocalizationMode> {};

}  // namespace

// A mapper saved at any point and loaded continues bit for bit like the original: the same
// updates, statistics, grid, and the same checkpoint bytes at the end. Saved after
// construction (before the first episode), right after a forced episode start (before its
// first update), and in the middle of an episode, with more episode starts after each save
// (one of them forced, mid-episode).
TEST_P(GridMapperCheckpoint, ResumedMapperContinuesBitForBit) {
  const LocalizationMode mode = GetParam();
  const int steps = mode == LocalizationMode::mcl ? 360 : 700;
  const auto ev = record_world(steps, 31, 32, {steps / 4, 3 * steps / 4});
  const std::size_t n_resets = static_cast<std::size_t>(
      std::count_if(ev.begin(), ev.end(), [](const Event& e) { return e.reset; }));
  ASSERT_GE(n_resets, 3u);
  // Where to save: event indices, each followed by at least one more episode start.
  const std::size_t after_reset = index_of_step(ev, steps / 4);  // the forced reset's first step
  ASSERT_TRUE(ev[after_reset - 1].reset);
  const std::size_t mid = index_of_step(ev, steps / 2 + 7);
  ASSERT_FALSE(ev[mid].reset);
  ASSERT_FALSE(ev[mid - 1].reset);
  const std::vector<std::size_t> cuts = {0, after_reset, mid};
  for (std::size_t c : cuts) {
    ASSERT_TRUE(std::any_of(ev.begin() + static_cast<std::ptrdiff_t>(c), ev.end(),
                            [](const Event& e) { return e.reset; }))
        << "the resumed part must contain an episode start";
  }

  const GridMapperParams p = params_for(mode);
  // The reference: never saved.
  GridMapper ref(p, 11, prior_for(mode));
  const auto ref_updates = feed(ref, ev, 0, ev.size());
  if (mode == LocalizationMode::scan_to_map || mode == LocalizationMode::icp_slam) {
    // The matcher's state is exercised: matches accepted after the last cut (icp_slam's
    // 16-ray matches against its sparse points map are rarely accepted, see its doc).
    const auto accepted = std::count_if(ref_updates.begin() + steps / 2 + 7, ref_updates.end(),
                                        [](const MapperUpdate& u) { return u.corrected; });
    EXPECT_GE(accepted, mode == LocalizationMode::scan_to_map ? 100 : 5);
  }
  // The original: saved at every cut, continued.
  GridMapper orig(p, 11, prior_for(mode));
  std::vector<std::string> saved;
  std::vector<std::size_t> updates_before;  // update() calls before each cut
  std::vector<MapperUpdate> orig_updates;
  std::size_t at = 0;
  for (std::size_t c : cuts) {
    const auto part = feed(orig, ev, at, c);
    orig_updates.insert(orig_updates.end(), part.begin(), part.end());
    saved.push_back(to_bytes(orig));
    updates_before.push_back(orig_updates.size());
    at = c;
  }
  const auto last = feed(orig, ev, at, ev.size());
  orig_updates.insert(orig_updates.end(), last.begin(), last.end());
  expect_same_updates(ref_updates, orig_updates, "saving changed the original's future");
  expect_same_mapper(ref, orig, "original vs reference");
  const std::string end = to_bytes(ref);
  EXPECT_TRUE(same_bytes(to_bytes(orig), end));

  for (std::size_t k = 0; k < cuts.size(); ++k) {
    const std::string what = "loaded at event " + std::to_string(cuts[k]);
    // A loaded mapper writes the bytes it was loaded from, then continues like the original.
    GridMapper back = from_bytes(saved[k]);
    EXPECT_TRUE(same_bytes(to_bytes(back), saved[k])) << what;
    EXPECT_EQ(back.params().mode, mode);
    EXPECT_EQ(back.steps(), updates_before[k]) << what;
    const std::vector<MapperUpdate> ref_rest(
        ref_updates.begin() + static_cast<std::ptrdiff_t>(updates_before[k]), ref_updates.end());
    expect_same_updates(ref_rest, feed(back, ev, cuts[k], ev.size()), what);
    expect_same_mapper(ref, back, what + " vs reference");
    // The whole internal state, not only what the accessors show: equal bytes.
    EXPECT_TRUE(same_bytes(to_bytes(back), end)) << what;
    EXPECT_FALSE(same_bytes(end, saved[k])) << what << ": the state must have moved on";
  }
}

INSTANTIATE_TEST_SUITE_P(EveryMode, GridMapperCheckpoint,
                         ::testing::Values(LocalizationMode::scan_to_map,
                                           LocalizationMode::icp_slam, LocalizationMode::odometry,
                                           LocalizationMode::ground_truth, LocalizationMode::mcl),
                         [](const ::testing::TestParamInfo<LocalizationMode>& info) {
                           return gtsom_nav::to_string(info.param);
                         });

namespace {

// A scan_to_map checkpoint of a mapper that has seen a little of the maze.
std::string small_checkpoint() {
  GridMapper m(params_for(LocalizationMode::scan_to_map), 3);
  const auto ev = record_world(60, 5, 6, {});
  feed(m, ev, 0, ev.size());
  return to_bytes(m);
}

std::string load_error(const std::string& bytes) {
  try {
    from_bytes(bytes);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no error)";
}

// Offsets in the layout: u32 tag length, the tag, u32 version, u64 payload size, payload,
// u64 checksum.
constexpr std::size_t kVersionAt = 4 + 11;
constexpr std::size_t kPayloadAt = kVersionAt + 4 + 8;
// In the payload: the mode (1 byte), the 30 other parameters (232 bytes), then the length of
// the generator's state.
constexpr std::size_t kRngLengthAt = 1 + 232;

// Replaces the payload's bytes at `at` and re-seals the checksum: a stream whose framing is
// intact but whose contents are not.
std::string resealed(std::string bytes, std::size_t at, const std::string& patch) {
  bytes.replace(kPayloadAt + at, patch.size(), patch);
  // The checksum covers the whole frame before it.
  const std::uint64_t h = gtsom_nav::detail::io::fnv1a(bytes.data(), bytes.size() - 8);
  bytes.replace(bytes.size() - 8, 8, std::string(reinterpret_cast<const char*>(&h), 8));
  return bytes;
}

}  // namespace

TEST(GridMapperCheckpoint, EqualMappersWriteEqualBytes) {
  GridMapper a(params_for(LocalizationMode::scan_to_map), 3),
      b(params_for(LocalizationMode::scan_to_map), 3);
  EXPECT_TRUE(same_bytes(to_bytes(a), to_bytes(b)));
  const auto ev = record_world(60, 5, 6, {});
  feed(a, ev, 0, ev.size());
  EXPECT_FALSE(same_bytes(to_bytes(a), to_bytes(b)));
  feed(b, ev, 0, ev.size());
  EXPECT_TRUE(same_bytes(to_bytes(a), to_bytes(b)));
  EXPECT_TRUE(same_bytes(to_bytes(a), small_checkpoint()));
  // The seed is part of the state (mcl draws from it), and so are the parameters.
  GridMapper c(params_for(LocalizationMode::scan_to_map), 4);
  GridMapperParams p = params_for(LocalizationMode::scan_to_map);
  p.resolution = 0.1;
  GridMapper d(p, 3);
  const std::string fresh = to_bytes(GridMapper(params_for(LocalizationMode::scan_to_map), 3));
  EXPECT_FALSE(same_bytes(to_bytes(c), fresh));
  EXPECT_FALSE(same_bytes(to_bytes(d), fresh));
}

TEST(GridMapperCheckpoint, LoadConsumesExactlyItsBytes) {
  // Checkpoints can be embedded in a larger stream (an Agent's), one after the other.
  GridMapper a(params_for(LocalizationMode::odometry), 1);
  const auto ev = record_world(40, 5, 6, {});
  feed(a, ev, 0, ev.size());
  GridMapper b(params_for(LocalizationMode::scan_to_map), 2);
  std::stringstream s(std::ios::in | std::ios::out | std::ios::binary);
  a.save(s);
  b.save(s);
  s << "tail";
  GridMapper a2 = GridMapper::load(s);
  GridMapper b2 = GridMapper::load(s);
  std::string tail;
  s >> tail;
  EXPECT_EQ(tail, "tail");
  EXPECT_TRUE(same_bytes(to_bytes(a2), to_bytes(a)));
  EXPECT_TRUE(same_bytes(to_bytes(b2), to_bytes(b)));
  EXPECT_EQ(a2.params().mode, LocalizationMode::odometry);
}

TEST(GridMapperCheckpoint, TruncatedStreamsAreRefused) {
  const std::string bytes = small_checkpoint();
  for (std::size_t len : {std::size_t{0}, std::size_t{3}, kVersionAt, kVersionAt + 4, kPayloadAt,
                          kPayloadAt + 1, bytes.size() / 2, bytes.size() - 8, bytes.size() - 1}) {
    const std::string msg = load_error(bytes.substr(0, len));
    EXPECT_NE(msg.find("truncated"), std::string::npos) << "length " << len << ": " << msg;
    EXPECT_EQ(msg.rfind("GridMapper.load: ", 0), 0u) << msg;
  }
}

TEST(GridMapperCheckpoint, ForeignStreamsAreRefused) {
  std::ostringstream os(std::ios::binary);
  gtsom_nav::Gtsom(3).save(os);
  EXPECT_NE(load_error(os.str()).find("not a GRID_MAPPER checkpoint"), std::string::npos)
      << load_error(os.str());
  EXPECT_NE(load_error(std::string(200, 'x')).find("not a GRID_MAPPER checkpoint"),
            std::string::npos);
  std::string bytes = small_checkpoint();
  bytes[6] = 'X';  // inside the tag
  EXPECT_NE(load_error(bytes).find("not a GRID_MAPPER checkpoint"), std::string::npos);
}

TEST(GridMapperCheckpoint, FutureVersionsAreRefused) {
  std::string bytes = small_checkpoint();
  const std::uint32_t v5 = 5;
  bytes.replace(kVersionAt, 4, std::string(reinterpret_cast<const char*>(&v5), 4));
  const std::string msg = load_error(bytes);
  EXPECT_NE(msg.find("format version 5"), std::string::npos) << msg;
  EXPECT_NE(msg.find("reads version 4 only"), std::string::npos) << msg;
}

TEST(GridMapperCheckpoint, OlderVersionsAreRefused) {
  std::string bytes = small_checkpoint();
  const std::uint32_t v3 = 3;
  bytes.replace(kVersionAt, 4, std::string(reinterpret_cast<const char*>(&v3), 4));
  const std::string msg = load_error(bytes);
  EXPECT_NE(msg.find("format version 3; this build reads version 4 only"), std::string::npos)
      << msg;
}

TEST(GridMapperCheckpoint, CorruptStreamsAreRefused) {
  const std::string bytes = small_checkpoint();
  // A flipped byte anywhere in the payload, its size or the checksum.
  for (std::size_t at : {kVersionAt + 4, kPayloadAt - 1, kPayloadAt, kPayloadAt + 100,
                         bytes.size() / 2, bytes.size() - 9, bytes.size() - 1}) {
    std::string b = bytes;
    b[at] = static_cast<char>(b[at] ^ 0x10);
    const std::string msg = load_error(b);
    const bool in_size = at >= kVersionAt + 4 && at < kPayloadAt;  // refused as a bad size too
    EXPECT_TRUE(msg.find("checksum mismatch") != std::string::npos ||
                (in_size && (msg.find("checkpoint corrupt: payload size") != std::string::npos ||
                             msg.find("truncated") != std::string::npos)))
        << "byte " << at << ": " << msg;
  }
  // An absurd payload size.
  {
    std::string b = bytes;
    const std::uint64_t huge = ~std::uint64_t{0};
    b.replace(kVersionAt + 4, 8, std::string(reinterpret_cast<const char*>(&huge), 8));
    EXPECT_NE(load_error(b).find("checkpoint corrupt: payload size"), std::string::npos)
        << load_error(b);
  }
  // Sealed, but inconsistent: an unknown mode, a bad parameter, a huge count.
  EXPECT_NE(load_error(resealed(bytes, 0, std::string(1, '\x09'))).find("unknown mode"),
            std::string::npos);
  const double bad_resolution = -1.0;
  const std::string msg = load_error(
      resealed(bytes, 1, std::string(reinterpret_cast<const char*>(&bad_resolution), 8)));
  EXPECT_NE(msg.find("checkpoint corrupt: GridMapperParams.resolution"), std::string::npos) << msg;
  const std::uint64_t huge = std::uint64_t{1} << 40;
  const std::string m2 = load_error(
      resealed(bytes, kRngLengthAt, std::string(reinterpret_cast<const char*>(&huge), 8)));
  EXPECT_NE(m2.find("checkpoint corrupt: count of generator state"), std::string::npos) << m2;
  // Payload and framing sizes that disagree.
  std::string shorter = bytes;
  const std::uint64_t one_less = bytes.size() - kPayloadAt - 8 - 1;
  shorter.replace(kVersionAt + 4, 8, std::string(reinterpret_cast<const char*>(&one_less), 8));
  EXPECT_NE(load_error(shorter).find("checksum mismatch"), std::string::npos);
}

TEST(GridMapperCheckpoint, MclKeepsItsPriorMapAndParticles) {
  const auto prior = *prior_for(LocalizationMode::mcl);
  GridMapper m(params_for(LocalizationMode::mcl), 5, prior);
  const auto ev = record_world(50, 8, 9, {});
  feed(m, ev, 0, ev.size());
  GridMapper back = from_bytes(to_bytes(m));
  const OccupancyGrid g = back.occupancy_grid();
  EXPECT_EQ(g.width, prior.width);
  EXPECT_EQ(g.height, prior.height);
  EXPECT_TRUE(g.probability == m.occupancy_grid().probability);
  expect_same_mapper(m, back, "mcl round trip");
}
