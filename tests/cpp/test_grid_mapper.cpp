// Tests of the GridMapper: parameters and mode names, every bad input, values by hand (dead
// reckoning, ATE) and the map (built at true poses it lies on the walls; it survives an
// episode reset). Localization: test_grid_mapper_localization.cpp; checkpoints:
// test_grid_mapper_checkpoint.cpp.
#include "grid_mapper_test_util.hpp"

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
  for (auto m :
       {LocalizationMode::icp_slam, LocalizationMode::scan_to_map, LocalizationMode::odometry,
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
  s = flat_scan();
  s.range_max = 1e300;  // finite, but MRPT's float range would be inf
  EXPECT_NE(invalid_argument_message([&] { m.update(s, Odometry{}); }).find("kMaxCoordinate"),
            std::string::npos);
  EXPECT_THROW(m.update(flat_scan(), Odometry{std::nan(""), 0.0, 0.0}), std::invalid_argument);
  const Pose2D bad_truth{0.0, std::nan(""), 0.0};
  EXPECT_THROW(m.update(flat_scan(), Odometry{}, &bad_truth), std::invalid_argument);
  EXPECT_THROW(m.reset_episode({std::nan(""), 0.0, 0.0}), std::invalid_argument);

  EXPECT_EQ(m.steps(), 1u);
  EXPECT_EQ(m.pose().x, before.x);
  EXPECT_EQ(m.occupancy_grid().probability, grid_before.probability);
}

// Regression: odometry of 1e6 m after one step segfaulted (the grid tried to grow to 4e7
// cells a side); a far start pose too. Now both are refused in every mode, naming the field
// and the limit, and the mapper works on as before.
TEST(GridMapper, PosesBeyondTheMapsMaximumSizeAreRefused) {
  for (auto mode : {LocalizationMode::scan_to_map, LocalizationMode::icp_slam,
                    LocalizationMode::odometry, LocalizationMode::ground_truth}) {
    GridMapperParams p = params_for(mode);
    p.max_map_size = 100.0;
    GridMapper m(p, 1);
    const Pose2D start{0.0, 0.0, 0.0};
    m.reset_episode(start, nullptr);
    const Pose2D truth{0.1, 0.0, 0.0};
    m.update(flat_scan(), Odometry{0.1, 0.0, 0.0}, &truth);
    const Pose2D before = m.pose();
    const OccupancyGrid grid_before = m.occupancy_grid();

    const Pose2D far_truth{1e4, 0.0, 0.0};
    const std::string msg = invalid_argument_message(
        [&] { m.update(flat_scan(), Odometry{1e4, 0.0, 0.0}, &far_truth); });
    EXPECT_NE(msg.find("max_map_size = 100 m"), std::string::npos) << msg;
    EXPECT_NE(msg.find("odometry"), std::string::npos) << msg;
    EXPECT_NE(invalid_argument_message([&] {
                m.update(flat_scan(), Odometry{1e6, 0.0, 0.0}, &far_truth);
              }).find("largest coordinate"),
              std::string::npos);
    EXPECT_THROW(m.update(flat_scan(), Odometry{0.0, 95.0, 0.0}, &far_truth),
                 std::invalid_argument);
    EXPECT_NE(
        invalid_argument_message([&] { m.reset_episode({1e7, 0.0, 0.0}); }).find("start pose"),
        std::string::npos);
    EXPECT_THROW(m.reset_episode({0.0, -1e10, 0.0}), std::invalid_argument);
    EXPECT_EQ(m.steps(), 1u);
    EXPECT_EQ(m.pose().x, before.x);
    EXPECT_EQ(m.occupancy_grid().probability, grid_before.probability);

    // Within the limit (the map grows from ~10 m to ~90 m wide): accepted.
    const Pose2D near_truth{40.0, 0.0, 0.0};
    m.reset_episode(near_truth, nullptr);
    EXPECT_NO_THROW(m.update(flat_scan(), Odometry{0.1, 0.0, 0.0}, &near_truth));
    EXPECT_EQ(m.steps(), 2u);
  }
}

TEST(GridMapper, AFreshMapperRefusesCoordinatesBeyondWhatAFloatGridHolds) {
  GridMapper m(params_for(LocalizationMode::odometry), 1);
  const std::string msg = invalid_argument_message([&] { m.reset_episode({2e5, 0.0, 0.0}); });
  EXPECT_NE(msg.find("largest coordinate"), std::string::npos) << msg;
  EXPECT_THROW(m.reset_episode({0.0, 1e20, 0.0}), std::invalid_argument);
  EXPECT_NO_THROW(m.reset_episode({9e4, -9e4, 0.0}));  // a fresh grid centres on the start
  EXPECT_NO_THROW(m.update(flat_scan(), Odometry{0.1, 0.0, 0.0}));
  GridMapperParams p;
  p.max_map_size = 5.0;  // < 2 initial_half_extent
  EXPECT_NE(invalid_argument_message([&] { p.validate(); }).find("max_map_size"),
            std::string::npos);
  p.max_map_size = 1e4;  // 200000 cells of 5 cm
  EXPECT_THROW(p.validate(), std::invalid_argument);
}

TEST(OccupancyGrid, ValidateRefusesMapsTooLargeOrTooFar) {
  OccupancyGrid g;
  g.width = 4;
  g.height = 3;
  g.probability.assign(12, 0.5f);
  EXPECT_NO_THROW(g.validate());
  g.origin_x = 1e300;
  EXPECT_NE(invalid_argument_message([&] { g.validate(); }).find("kMaxCoordinate"),
            std::string::npos);
  g.origin_x = 0.0;
  g.width = 50000;
  g.probability.assign(50000 * 3, 0.5f);
  EXPECT_NE(invalid_argument_message([&] { g.validate(); }).find("at most 40000 a side"),
            std::string::npos);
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
// without the work-around for MRPT's aperture/n ray spacing (docs/design.md §9.4: 45% near a wall).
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

// ---- real scans: no returns and the sensor's pose (more in test_real_scans.py) --------------

TEST(GridMapper, ScansOfNoReturnsInsertNothingInEveryMode) {
  for (const LocalizationMode mode : {LocalizationMode::scan_to_map, LocalizationMode::icp_slam,
                                      LocalizationMode::odometry, LocalizationMode::ground_truth}) {
    GridMapperParams p;
    p.mode = mode;
    GridMapper m(p, 0);
    RangeScan s;
    s.ranges.assign(16, 1.0);
    s.angle_min = -kPi;
    s.angle_increment = 2.0 * kPi / 16.0;
    s.valid.assign(16, 0);
    s.sensor_pose = {0.3, 0.1, 0.5};
    m.reset_episode({0.0, 0.0, 0.0}, &s);
    const Pose2D truth{0.1, 0.0, 0.0};
    m.update(s, {0.1, 0.0, 0.0}, &truth);
    for (const float v : m.occupancy_grid().probability) ASSERT_EQ(v, 0.5f) << to_string(mode);
  }
}

TEST(GridMapper, ValidFlagsOfTheWrongLengthOrValueAreRefusedNamingThem) {
  GridMapper m(GridMapperParams{}, 0);
  RangeScan s;
  s.ranges.assign(16, 1.0);
  s.angle_min = -kPi;
  s.angle_increment = 2.0 * kPi / 16.0;
  s.valid.assign(15, 1);
  EXPECT_NE(invalid_argument_message([&] {
              m.reset_episode({0, 0, 0}, &s);
            }).find("RangeScan.valid has 15 flags for 16 rays"),
            std::string::npos);
  s.valid.assign(16, 1);
  s.valid[3] = 2;
  EXPECT_NE(invalid_argument_message([&] {
              m.reset_episode({0, 0, 0}, &s);
            }).find("RangeScan.valid[3] = 2"),
            std::string::npos);
  s.valid.clear();
  s.sensor_pose.theta = std::nan("");
  EXPECT_NE(invalid_argument_message([&] {
              m.reset_episode({0, 0, 0}, &s);
            }).find("RangeScan.sensor_pose must be finite"),
            std::string::npos);
}
