// GridMapper localization: scan matching beats odometry, icp_slam and mcl behave, runs are
// deterministic and independent, ROS map files, and the mapper with the Box2D World.
#include "grid_mapper_test_util.hpp"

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
