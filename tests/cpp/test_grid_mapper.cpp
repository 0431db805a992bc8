// Tests of the GridMapper: values by hand (dead reckoning, ATE, the ROS files), properties
// (a map built at true poses lies on the walls, scan matching beats odometry, the map
// survives an episode reset), determinism, and every bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <random>
#include <sstream>
#include <string>

#include "cross_maze_fixture.hpp"
#include "detail/binary_io.hpp"
#include "gtsom_nav/grid_mapper.hpp"
#include "gtsom_nav/gtsom.hpp"
#include "gtsom_nav/maze.hpp"
#include "gtsom_nav/world.hpp"

using gtsom_nav::MapperEpisodeRecord;
using gtsom_nav::GridMapper;
using gtsom_nav::GridMapperParams;
using gtsom_nav::LocalizationMode;
using gtsom_nav::MapperUpdate;
using gtsom_nav::OccupancyGrid;
using gtsom_nav::Odometry;
using gtsom_nav::Pose2D;
using gtsom_nav::RangeScan;
using gtsom_nav::Segment;
using gtsom_nav::testing::CrossMazeSim;
using gtsom_nav::testing::kPi;

namespace {

GridMapperParams params_for(LocalizationMode mode) {
  GridMapperParams p;
  p.mode = mode;
  return p;
}

RangeScan flat_scan(double r = 1.0, int n = 16) {
  RangeScan s;
  s.angle_min = -kPi;
  s.angle_increment = 2.0 * kPi / n;
  s.range_max = 4.0;
  s.ranges.assign(static_cast<std::size_t>(n), r);
  return s;
}

struct RunResult {
  double ate = 0.0;  // over the whole run
  std::vector<Pose2D> poses;
  OccupancyGrid grid;
};

// Drives the simulated robot with a collision-free random walk, `episode_len` steps per
// episode from the four arm ends in turn, and feeds the mapper.
RunResult run(GridMapper& m, std::uint64_t sim_seed, int steps, int episode_len = 100,
              CrossMazeSim::Config cfg = {}) {
  CrossMazeSim sim(cfg, sim_seed);
  const auto starts = gtsom_nav::testing::cross_maze_starts();
  RunResult out;
  double sq = 0.0;
  for (int k = 0; k < steps; ++k) {
    if (k % episode_len == 0) {
      const Pose2D s = starts[static_cast<std::size_t>(k / episode_len) % starts.size()];
      sim.place(s);
      const RangeScan first = sim.scan();
      m.reset_episode(s, &first);
    }
    const auto st = sim.step(sim.random_action());
    const MapperUpdate u = m.update(st.scan, st.odometry, &st.true_pose);
    sq += u.position_error * u.position_error;
    out.poses.push_back(u.pose);
  }
  out.ate = std::sqrt(sq / steps);
  out.grid = m.occupancy_grid();
  return out;
}

void expect_same(const RunResult& a, const RunResult& b) {
  ASSERT_EQ(a.poses.size(), b.poses.size());
  for (std::size_t i = 0; i < a.poses.size(); ++i) {
    ASSERT_EQ(a.poses[i].x, b.poses[i].x) << "step " << i;
    ASSERT_EQ(a.poses[i].y, b.poses[i].y) << "step " << i;
    ASSERT_EQ(a.poses[i].theta, b.poses[i].theta) << "step " << i;
  }
  EXPECT_EQ(a.grid.width, b.grid.width);
  EXPECT_EQ(a.grid.height, b.grid.height);
  EXPECT_EQ(a.grid.origin_x, b.grid.origin_x);
  EXPECT_EQ(a.grid.origin_y, b.grid.origin_y);
  EXPECT_EQ(a.grid.probability, b.grid.probability);
}

template <class F>
std::string invalid_argument_message(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "<no std::invalid_argument thrown>";
}

}  // namespace

// ---- parameters and modes ------------------------------------------------------------

TEST(GridMapperParams, DefaultsAreValidAndScanToMap) {
  GridMapperParams p;
  EXPECT_NO_THROW(p.validate());
  EXPECT_EQ(p.mode, LocalizationMode::scan_to_map);
  EXPECT_DOUBLE_EQ(p.resolution, 0.05);
}

TEST(GridMapperParams, BadValuesNameTheField) {
  GridMapperParams p;
  p.resolution = 0.0;
  EXPECT_NE(invalid_argument_message([&] { p.validate(); }).find("resolution"), std::string::npos);
  p.resolution = -0.05;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p.resolution = std::nan("");
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = GridMapperParams{};
  p.hit_probability = 0.5;
  EXPECT_NE(invalid_argument_message([&] { p.validate(); }).find("hit_probability"),
            std::string::npos);
  p = GridMapperParams{};
  p.icp_min_goodness = 1.5;
  EXPECT_NE(invalid_argument_message([&] { p.validate(); }).find("icp_min_goodness"),
            std::string::npos);
  p = GridMapperParams{};
  p.icp_heading_retries = 17;
  EXPECT_NE(invalid_argument_message([&] { p.validate(); }).find("icp_heading_retries"),
            std::string::npos);
  p = GridMapperParams{};
  p.mcl_particles = 0;
  EXPECT_NE(invalid_argument_message([&] { p.validate(); }).find("mcl_particles"),
            std::string::npos);
  p = GridMapperParams{};
  p.odom_alpha3 = -1.0;
  EXPECT_NE(invalid_argument_message([&] { p.validate(); }).find("odom_alpha3"), std::string::npos);
  p = GridMapperParams{};
  p.mode = static_cast<LocalizationMode>(42);
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = GridMapperParams{};
  p.resolution = 0.0;
  EXPECT_THROW(GridMapper(p, 1), std::invalid_argument);
}

TEST(LocalizationMode, NamesRoundTripAndUnknownNamesRaise) {
  for (auto m : {LocalizationMode::icp_slam, LocalizationMode::scan_to_map, LocalizationMode::odometry,
                 LocalizationMode::ground_truth, LocalizationMode::mcl}) {
    EXPECT_EQ(gtsom_nav::localization_mode_from_string(gtsom_nav::to_string(m)), m);
  }
  EXPECT_EQ(gtsom_nav::to_string(LocalizationMode::icp_slam), "icp_slam");
  const std::string msg =
      invalid_argument_message([] { gtsom_nav::localization_mode_from_string("slam"); });
  EXPECT_NE(msg.find("'slam'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("scan_to_map"), std::string::npos) << msg;
}

// ---- bad input -------------------------------------------------------------------------

TEST(GridMapper, UpdateBeforeResetIsALogicError) {
  GridMapper m(params_for(LocalizationMode::odometry), 1);
  EXPECT_THROW(m.update(flat_scan(), Odometry{}), std::logic_error);
}

TEST(GridMapper, BadScansRaiseAndChangeNothing) {
  GridMapper m(params_for(LocalizationMode::scan_to_map), 1);
  m.reset_episode({0.0, 0.0, 0.0});
  m.update(flat_scan(), Odometry{0.1, 0.0, 0.0});
  const Pose2D before = m.pose();
  const OccupancyGrid grid_before = m.occupancy_grid();

  RangeScan s = flat_scan(1.0, 15);  // another ray count than the first scan's
  EXPECT_NE(invalid_argument_message([&] { m.update(s, Odometry{}); }).find("16"),
            std::string::npos);
  s = flat_scan();
  s.ranges[3] = std::nan("");
  EXPECT_NE(invalid_argument_message([&] { m.update(s, Odometry{}); }).find("ranges[3]"),
            std::string::npos);
  s = flat_scan();
  s.ranges[0] = -0.1;
  EXPECT_THROW(m.update(s, Odometry{}), std::invalid_argument);
  s = flat_scan();
  s.ranges[0] = 4.5;  // beyond range_max
  EXPECT_THROW(m.update(s, Odometry{}), std::invalid_argument);
  s = flat_scan();
  s.angle_increment *= 0.5;  // geometry differs from the first scan
  EXPECT_THROW(m.update(s, Odometry{}), std::invalid_argument);
  s = flat_scan();
  s.ranges.clear();
  EXPECT_THROW(m.update(s, Odometry{}), std::invalid_argument);
  EXPECT_THROW(m.update(flat_scan(), Odometry{std::nan(""), 0.0, 0.0}), std::invalid_argument);
  const Pose2D bad_truth{0.0, std::nan(""), 0.0};
  EXPECT_THROW(m.update(flat_scan(), Odometry{}, &bad_truth), std::invalid_argument);
  EXPECT_THROW(m.reset_episode({std::nan(""), 0.0, 0.0}), std::invalid_argument);

  EXPECT_EQ(m.steps(), 1u);
  EXPECT_EQ(m.pose().x, before.x);
  EXPECT_EQ(m.occupancy_grid().probability, grid_before.probability);
}

TEST(GridMapper, GroundTruthModeNeedsTheTruePose) {
  GridMapper m(params_for(LocalizationMode::ground_truth), 1);
  m.reset_episode({});
  EXPECT_THROW(m.update(flat_scan(), Odometry{}), std::invalid_argument);
}

TEST(GridMapper, PriorMapIsRequiredByMclAndRefusedByTheOthers) {
  EXPECT_THROW(GridMapper(params_for(LocalizationMode::mcl), 1), std::invalid_argument);
  OccupancyGrid g;
  g.width = 2;
  g.height = 2;
  g.probability = {0.5f, 0.5f, 0.5f, 0.5f};
  EXPECT_THROW(GridMapper(params_for(LocalizationMode::odometry), 1, g), std::invalid_argument);
  g.probability = {0.5f, 0.5f, 0.5f};  // not height*width
  EXPECT_THROW(GridMapper(params_for(LocalizationMode::mcl), 1, g), std::invalid_argument);
  g.probability = {0.5f, 0.5f, 0.5f, 1.5f};
  EXPECT_THROW(GridMapper(params_for(LocalizationMode::mcl), 1, g), std::invalid_argument);
}

// ---- values by hand --------------------------------------------------------------------

TEST(GridMapper, OdometryModeComposesIncrementsInTheRobotFrame) {
  GridMapper m(params_for(LocalizationMode::odometry), 1);
  m.reset_episode({1.0, 2.0, kPi / 2});                                    // facing +y
  m.update(flat_scan(), Odometry{1.0, 0.0, 0.0});                          // to (1, 3)
  m.update(flat_scan(), Odometry{0.0, 0.0, -kPi / 2});                     // now facing +x
  const MapperUpdate u = m.update(flat_scan(), Odometry{0.5, 0.25, 0.0});  // 0.25 m to the left
  EXPECT_NEAR(u.pose.x, 1.5, 1e-12);
  EXPECT_NEAR(u.pose.y, 3.25, 1e-12);
  EXPECT_NEAR(u.pose.theta, 0.0, 1e-12);
  EXPECT_FALSE(u.corrected);
  ASSERT_TRUE(u.has_covariance);
  // Dead reckoning only ever grows the uncertainty.
  EXPECT_GT(u.covariance.trace(), 0.0);
  const double t1 = u.covariance.trace();
  const MapperUpdate u2 = m.update(flat_scan(), Odometry{0.5, 0.0, 0.0});
  EXPECT_GT(u2.covariance.trace(), t1);
  EXPECT_TRUE(u2.covariance.isApprox(u2.covariance.transpose()));
}

TEST(GridMapper, HeadingIsWrappedToMinusPiPi) {
  GridMapper m(params_for(LocalizationMode::odometry), 1);
  m.reset_episode({0.0, 0.0, 3.0});
  const MapperUpdate u = m.update(flat_scan(), Odometry{0.0, 0.0, 1.0});
  EXPECT_NEAR(u.pose.theta, 4.0 - 2.0 * kPi, 1e-12);
}

TEST(GridMapper, AtePerEpisodeIsTheRmsPositionError) {
  GridMapper m(params_for(LocalizationMode::odometry), 1);
  m.reset_episode({0.0, 0.0, 0.0});
  const Pose2D t1{0.3, 0.4, 0.0};  // the estimate stays at the origin: error 0.5
  m.update(flat_scan(), Odometry{}, &t1);
  m.update(flat_scan(), Odometry{}, &t1);
  m.update(flat_scan(), Odometry{});  // no truth: not evaluated
  m.reset_episode({0.0, 0.0, 0.0});
  const Pose2D t2{0.0, 0.0, 1.0}, t3{1.0, 0.0, 0.0};  // errors 0 and 1
  m.update(flat_scan(), Odometry{}, &t2);
  const MapperUpdate u = m.update(flat_scan(), Odometry{}, &t3);
  EXPECT_DOUBLE_EQ(u.position_error, 1.0);
  const auto& e = m.episode_records();
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0].steps, 3u);
  EXPECT_EQ(e[0].evaluated_steps, 2u);
  EXPECT_DOUBLE_EQ(e[0].ate, 0.5);
  EXPECT_DOUBLE_EQ(e[0].final_position_error, 0.5);
  EXPECT_DOUBLE_EQ(e[1].ate, std::sqrt(0.5));
  EXPECT_DOUBLE_EQ(e[1].final_position_error, 1.0);
}

TEST(GridMapper, DistanceToSegment) {
  const Segment w{{0.0, 0.0}, {2.0, 0.0}};
  EXPECT_DOUBLE_EQ(gtsom_nav::distance_to_segment(1.0, 0.5, w), 0.5);
  EXPECT_DOUBLE_EQ(gtsom_nav::distance_to_segment(3.0, 0.0, w), 1.0);  // past the end
  EXPECT_DOUBLE_EQ(gtsom_nav::distance_to_segment(-3.0, 4.0, w), 5.0);
}

// ---- the map ---------------------------------------------------------------------------

// A map built at the true poses has its occupied cells on the walls. This is what fails
// without the work-around for MRPT's aperture/n ray spacing (FIELD_NOTES: 45% near a wall).
TEST(GridMapper, MapAtTruePosesLiesOnTheWalls) {
  GridMapper m(params_for(LocalizationMode::ground_truth), 1);
  run(m, 7, 1200);  // 1 cm range noise spreads the echoes over the wall's cells
  const auto acc = m.map_accuracy(gtsom_nav::testing::cross_maze_walls());
  ASSERT_GT(acc.occupied_cells, 400u);  // the walls are 32 m long: 640 cells of 5 cm
  EXPECT_EQ(acc.occupied_correct, acc.occupied_cells);
  EXPECT_GE(acc.accuracy, 0.98);
  EXPECT_EQ(acc.observed_cells, acc.occupied_cells + acc.free_cells);
  EXPECT_EQ(acc.correct_cells, acc.occupied_correct + acc.free_correct);
  // Against walls moved 0.25 m diagonally (off every wall's line) the same map is wrong.
  std::vector<Segment> shifted = gtsom_nav::testing::cross_maze_walls();
  for (auto& w : shifted) {
    w.a += Eigen::Vector2d(0.25, 0.25);
    w.b += Eigen::Vector2d(0.25, 0.25);
  }
  EXPECT_LT(m.map_accuracy(shifted).occupied_correct, acc.occupied_cells / 10);
}

TEST(GridMapper, ReversedRayOrderGivesTheSameMap) {
  GridMapper a(params_for(LocalizationMode::ground_truth), 1);
  GridMapper b(params_for(LocalizationMode::ground_truth), 1);
  CrossMazeSim sim({}, 3);
  sim.place({2.0, 0.0, 0.3});
  RangeScan s = sim.scan();
  RangeScan r = s;  // the same rays listed clockwise
  std::reverse(r.ranges.begin(), r.ranges.end());
  r.angle_min = s.angle_min + s.angle_increment * static_cast<double>(s.ranges.size() - 1);
  r.angle_increment = -s.angle_increment;
  const Pose2D p = sim.pose();
  a.reset_episode(p);
  b.reset_episode(p);
  a.update(s, Odometry{}, &p);
  b.update(r, Odometry{}, &p);
  EXPECT_EQ(a.occupancy_grid().probability, b.occupancy_grid().probability);
}

TEST(GridMapper, EpisodeResetKeepsTheMapAndSetsThePose) {
  GridMapper m(params_for(LocalizationMode::scan_to_map), 1);
  run(m, 5, 150, 1000);
  const OccupancyGrid before = m.occupancy_grid();
  const auto acc_before = m.map_accuracy(gtsom_nav::testing::cross_maze_walls());
  const Pose2D start{0.0, -3.5, kPi / 2};
  m.reset_episode(start);
  EXPECT_EQ(m.pose().x, start.x);
  EXPECT_EQ(m.pose().y, start.y);
  EXPECT_EQ(m.pose().theta, start.theta);
  EXPECT_TRUE(m.covariance().isZero());
  EXPECT_EQ(m.occupancy_grid().probability, before.probability);
  EXPECT_EQ(m.map_accuracy(gtsom_nav::testing::cross_maze_walls()).observed_cells,
            acc_before.observed_cells);
  EXPECT_EQ(m.episode_records().size(), 2u);
  EXPECT_EQ(m.episode_records().back().steps, 0u);
  EXPECT_TRUE(std::isnan(m.episode_records().back().ate));
}

// ---- localization ----------------------------------------------------------------------

TEST(GridMapper, ScanToMapBeatsOdometryOnASeededNoisyRun) {
  GridMapper odo(params_for(LocalizationMode::odometry), 1);
  GridMapper s2m(params_for(LocalizationMode::scan_to_map), 1);
  const double ate_odo = run(odo, 11, 800).ate;
  const double ate_s2m = run(s2m, 11, 800).ate;
  EXPECT_LE(ate_s2m, 0.10);
  EXPECT_LE(3.0 * ate_s2m, ate_odo) << "scan_to_map " << ate_s2m << " odometry " << ate_odo;
  const auto acc = s2m.map_accuracy(gtsom_nav::testing::cross_maze_walls());
  EXPECT_GE(acc.accuracy, 0.95);
  EXPECT_GT(acc.accuracy, odo.map_accuracy(gtsom_nav::testing::cross_maze_walls()).accuracy);
}

TEST(GridMapper, IcpSlamStartsAtTheResetPoseAndTracksAStillRobot) {
  GridMapper m(params_for(LocalizationMode::icp_slam), 1);
  CrossMazeSim sim({}, 2);
  const Pose2D start{3.5, 0.0, kPi};
  sim.place(start);
  const RangeScan first = sim.scan();
  m.reset_episode(start, &first);
  EXPECT_EQ(m.pose().x, start.x);
  // Standing still with odometry that claims 5 cm of motion: ICP pulls the pose back.
  MapperUpdate u;
  for (int i = 0; i < 3; ++i) u = m.update(sim.scan(), Odometry{0.05, 0.0, 0.0}, &start);
  EXPECT_TRUE(u.corrected);
  EXPECT_LT(u.position_error, 0.05);
  // A second episode elsewhere: the builder is told the new start.
  const Pose2D start2{-3.5, 0.0, 0.0};
  m.reset_episode(start2);
  EXPECT_NEAR(m.pose().x, start2.x, 1e-9);
  EXPECT_NEAR(m.pose().y, start2.y, 1e-9);
  EXPECT_NEAR(m.pose().theta, start2.theta, 1e-9);
  sim.place(start2);
  u = m.update(sim.scan(), Odometry{}, &start2);
  EXPECT_LT(u.position_error, 0.05);
}

TEST(GridMapper, MclLocalizesOnAMapBuiltEarlier) {
  GridMapper builder(params_for(LocalizationMode::ground_truth), 1);
  run(builder, 21, 400);
  GridMapper mcl(params_for(LocalizationMode::mcl), 3, builder.occupancy_grid());
  GridMapper odo(params_for(LocalizationMode::odometry), 3);
  const double ate_mcl = run(mcl, 22, 300).ate;
  const double ate_odo = run(odo, 22, 300).ate;
  EXPECT_LE(ate_mcl, 0.10);
  EXPECT_LT(ate_mcl, ate_odo);
  // The prior map is kept as it was.
  EXPECT_EQ(mcl.occupancy_grid().probability.size(), builder.occupancy_grid().probability.size());
}

// ---- determinism, independence -----------------------------------------------------------

TEST(GridMapper, TwoSeededRunsGiveIdenticalMapsAndPoses) {
  for (auto mode :
       {LocalizationMode::scan_to_map, LocalizationMode::icp_slam, LocalizationMode::odometry}) {
    GridMapper a(params_for(mode), 9), b(params_for(mode), 9);
    expect_same(run(a, 4, 300), run(b, 4, 300));
  }
}

TEST(GridMapper, MclRunsDependOnlyOnTheirOwnSeed) {
  GridMapper builder(params_for(LocalizationMode::ground_truth), 1);
  run(builder, 21, 300);
  const OccupancyGrid prior = builder.occupancy_grid();
  GridMapperParams p = params_for(LocalizationMode::mcl);
  p.mcl_particles = 100;
  GridMapper alone(p, 5, prior);
  const RunResult ref = run(alone, 8, 120);
  // The same mapper interleaved step by step with another one (other seed) that also draws
  // from MRPT's process-wide generator: its results must not change.
  GridMapper a(p, 5, prior), other(p, 6, prior);
  CrossMazeSim sim_a({}, 8), sim_o({}, 99);
  const auto starts = gtsom_nav::testing::cross_maze_starts();
  RunResult got;
  for (int k = 0; k < 120; ++k) {
    if (k % 100 == 0) {
      const Pose2D s = starts[static_cast<std::size_t>(k / 100) % starts.size()];
      sim_a.place(s);
      sim_o.place(s);
      const RangeScan fa = sim_a.scan(), fo = sim_o.scan();
      a.reset_episode(s, &fa);
      other.reset_episode(s, &fo);
    }
    const auto sa = sim_a.step(sim_a.random_action());
    const auto so = sim_o.step(sim_o.random_action());
    got.poses.push_back(a.update(sa.scan, sa.odometry, &sa.true_pose).pose);
    other.update(so.scan, so.odometry, &so.true_pose);
  }
  got.grid = a.occupancy_grid();
  expect_same(ref, got);
  GridMapper c(p, 6, prior);
  EXPECT_NE(run(c, 8, 120).poses.back().x, ref.poses.back().x);  // the seed matters
}

// ---- ROS map files -------------------------------------------------------------------------

TEST(GridMapper, SaveRosMapWritesYamlAndATrinaryPgm) {
  GridMapper m(params_for(LocalizationMode::ground_truth), 1);
  run(m, 7, 200);
  const auto dir = std::filesystem::temp_directory_path() / "gtsom_nav_test_ros_map";
  std::filesystem::create_directories(dir);
  const std::string yaml = (dir / "map.yaml").string();
  m.save_ros_map(yaml, {{3.5, 0.0, 0.5}, {0.0, -3.5, 1.5}}, std::array<double, 2>{-3.5, 0.25});

  std::ifstream y(yaml);
  std::stringstream ys;
  ys << y.rdbuf();
  const std::string text = ys.str();
  EXPECT_NE(text.find("image: map.pgm\n"), std::string::npos) << text;
  EXPECT_NE(text.find("resolution: 0.05"), std::string::npos) << text;
  EXPECT_NE(text.find("negate: 0\n"), std::string::npos);
  EXPECT_NE(text.find("occupied_thresh: 0.65\n"), std::string::npos);
  EXPECT_NE(text.find("free_thresh: 0.196\n"), std::string::npos);
  EXPECT_NE(text.find("starts: [[3.5, 0, 0.5], [0, -3.5, 1.5]]\n"), std::string::npos) << text;
  EXPECT_NE(text.find("goal: [-3.5, 0.25]\n"), std::string::npos) << text;
  EXPECT_THROW(m.save_ros_map(yaml, {{0.0, std::nan(""), 0.0}}), std::invalid_argument);

  const OccupancyGrid g = m.occupancy_grid();
  std::ifstream p(dir / "map.pgm", std::ios::binary);
  std::string magic, comment_hash;
  p >> magic;
  EXPECT_EQ(magic, "P5");
  p >> std::ws;
  std::string comment;
  std::getline(p, comment);
  EXPECT_EQ(comment[0], '#');
  std::size_t w = 0, h = 0, maxval = 0;
  p >> w >> h >> maxval;
  p.get();  // the single whitespace before the pixels
  ASSERT_EQ(w, g.width);
  ASSERT_EQ(h, g.height);
  EXPECT_EQ(maxval, 255u);
  std::vector<unsigned char> px(w * h);
  p.read(reinterpret_cast<char*>(px.data()), static_cast<std::streamsize>(px.size()));
  ASSERT_TRUE(p.good());
  std::size_t occupied = 0;
  for (std::size_t r = 0; r < h; ++r) {
    for (std::size_t c = 0; c < w; ++c) {
      const float prob = g.probability[r * w + c];
      const unsigned char v = px[(h - 1 - r) * w + c];  // image rows run top (max y) down
      const unsigned char expected = prob > 0.5f ? 0 : (prob < 0.5f ? 254 : 205);
      ASSERT_EQ(v, expected) << "cell " << r << "," << c;
      occupied += v == 0;
    }
  }
  EXPECT_GT(occupied, 300u);
  std::filesystem::remove_all(dir);
  EXPECT_THROW(m.save_ros_map("/nonexistent-dir/x/map.yaml"), std::runtime_error);
}

// ---- with the Box2D World ------------------------------------------------------------------

namespace {

std::vector<Segment> maze_walls(const gtsom_nav::Maze& maze) { return maze.walls(); }

// A collision-avoiding random walk in the World; episodes end as the World ends them.
double drive_world(GridMapper& m, gtsom_nav::World& w, int steps, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double sq = 0.0;
  bool need_reset = true;
  for (int k = 0; k < steps; ++k) {
    if (need_reset) {
      const gtsom_nav::WorldStep& r = w.reset();
      m.reset_episode(r.true_pose, &r.scan);
    }
    const RangeScan& s = w.last_step().scan;
    const bool room = s.ranges[8] > 0.5 + 0.15 + 0.1;  // ray 8 looks straight ahead
    const int a = room && u(rng) < 0.7 ? 2 : (u(rng) < 0.5 ? 0 : 1);
    const gtsom_nav::WorldStep& st = w.step(static_cast<gtsom_nav::Action>(a));
    need_reset = st.outcome != gtsom_nav::Outcome::running;
    sq += std::pow(m.update(st.scan, st.odometry, &st.true_pose).position_error, 2);
  }
  return std::sqrt(sq / steps);
}

}  // namespace

TEST(GridMapperWithWorld, ScanToMapBeatsOdometryInTheCrossMaze) {
  const auto maze = gtsom_nav::Maze::builtin("cross");
  gtsom_nav::World w1(maze, {}, 1002), w2(maze, {}, 1002);
  GridMapper s2m(params_for(LocalizationMode::scan_to_map), 1);
  GridMapper odo(params_for(LocalizationMode::odometry), 1);
  const double ate_s2m = drive_world(s2m, w1, 1000, 5);
  const double ate_odo = drive_world(odo, w2, 1000, 5);
  EXPECT_LE(ate_s2m, 0.10);
  EXPECT_LE(3.0 * ate_s2m, ate_odo) << "scan_to_map " << ate_s2m << " odometry " << ate_odo;
  EXPECT_GE(s2m.map_accuracy(maze_walls(maze)).accuracy, 0.95);
}

// The ROS round trip: a map saved as map_server YAML + PGM, read back as a Maze
// (Maze::from_occupancy, the map_server convention), has its walls where the maze's are.
TEST(GridMapperWithWorld, SavedMapReadsBackAsAMazeWithTheSameWalls) {
  const auto maze = gtsom_nav::Maze::builtin("cross");
  gtsom_nav::World w(maze, {}, 3);
  GridMapper m(params_for(LocalizationMode::ground_truth), 1);
  drive_world(m, w, 1500, 4);
  const auto dir = std::filesystem::temp_directory_path() / "gtsom_nav_test_round_trip";
  std::filesystem::create_directories(dir);
  m.save_ros_map((dir / "cross.yaml").string());

  // Read back what map_server would: origin from the YAML, pixels from the PGM.
  std::ifstream y(dir / "cross.yaml");
  std::string line, image;
  double res = 0.0, ox = 0.0, oy = 0.0;
  while (std::getline(y, line)) {
    if (line.rfind("image: ", 0) == 0) image = line.substr(7);
    if (line.rfind("resolution: ", 0) == 0) res = std::stod(line.substr(12));
    if (line.rfind("origin: [", 0) == 0) std::sscanf(line.c_str(), "origin: [%lf, %lf", &ox, &oy);
  }
  ASSERT_EQ(image, "cross.pgm");
  std::ifstream p(dir / image, std::ios::binary);
  std::string magic, comment;
  std::size_t width = 0, height = 0, maxval = 0;
  p >> magic >> std::ws;
  std::getline(p, comment);
  p >> width >> height >> maxval;
  p.get();
  std::vector<unsigned char> px(width * height);
  p.read(reinterpret_cast<char*>(px.data()), static_cast<std::streamsize>(px.size()));
  ASSERT_TRUE(p.good());
  std::vector<std::uint8_t> occupied(px.size());
  for (std::size_t i = 0; i < px.size(); ++i) occupied[i] = px[i] == 0 ? 1 : 0;  // p > 0.65
  const auto back =
      gtsom_nav::Maze::from_occupancy(occupied, static_cast<int>(width), static_cast<int>(height),
                                      res, {ox, oy, 0.0}, maze.starts(), maze.goal());
  std::filesystem::remove_all(dir);

  // Every wall read back lies within a cell and a half of a true wall (a cell's outline is
  // half a cell from its centre, the centre within a cell of the wall) ...
  const auto truth = maze_walls(maze);
  double worst = 0.0;
  for (const auto& s : back.walls()) {
    for (double t = 0.0; t <= 1.0; t += 0.1) {
      const double x = s.a.x() + t * (s.b.x() - s.a.x()), y = s.a.y() + t * (s.b.y() - s.a.y());
      double d = 1e9;
      for (const auto& w : truth) d = std::min(d, gtsom_nav::distance_to_segment(x, y, w));
      worst = std::max(worst, d);
    }
  }
  EXPECT_LE(worst, 1.5 * res + 1e-9);
  // ... and the mapper's occupied cells lie on the walls read back.
  const auto acc = m.map_accuracy(maze_walls(back));
  EXPECT_EQ(acc.occupied_correct, acc.occupied_cells);
}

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
                         ::testing::Values(LocalizationMode::scan_to_map, LocalizationMode::icp_slam,
                                           LocalizationMode::odometry,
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
// In the payload: the mode (1 byte), the 28 other parameters (220 bytes), then the length of
// the generator's state.
constexpr std::size_t kRngLengthAt = 1 + 220;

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
  const std::uint32_t v3 = 3;
  bytes.replace(kVersionAt, 4, std::string(reinterpret_cast<const char*>(&v3), 4));
  const std::string msg = load_error(bytes);
  EXPECT_NE(msg.find("format version 3"), std::string::npos) << msg;
  EXPECT_NE(msg.find("reads version 2 only"), std::string::npos) << msg;
}

TEST(GridMapperCheckpoint, OlderVersionsAreRefused) {
  std::string bytes = small_checkpoint();
  const std::uint32_t v1 = 1;
  bytes.replace(kVersionAt, 4, std::string(reinterpret_cast<const char*>(&v1), 4));
  const std::string msg = load_error(bytes);
  EXPECT_NE(msg.find("format version 1; this build reads version 2 only"), std::string::npos)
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
