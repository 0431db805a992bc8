// mcl: MRPT's particle filter (CMonteCarloLocalization2D) on a prior map, with the
// likelihood-field sensor model and the mapper's odometry motion model.
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/poses/CPosePDFGaussian.h>
#include <mrpt/random/RandomGenerators.h>

#include <algorithm>
#include <cmath>

#include "grid_mapper/impl.hpp"

namespace gtsom_nav {

namespace grid_mapper {

std::mutex& mrpt_global_random_mutex() {
  static std::mutex m;
  return m;
}

}  // namespace grid_mapper

using namespace grid_mapper;

void GridMapper::Impl::configure_mcl(const OccupancyGrid& map) {
  map.validate();
  prior = std::make_shared<Grid>();
  const float x0 = static_cast<float>(map.origin_x), y0 = static_cast<float>(map.origin_y);
  const float r = static_cast<float>(map.resolution);
  prior->setSize(x0, x0 + r * static_cast<float>(map.width), y0,
                 y0 + r * static_cast<float>(map.height), r, 0.5f);
  // setSize may round the size; copy the cells that exist in both.
  const std::size_t w = std::min<std::size_t>(map.width, prior->getSizeX());
  const std::size_t h = std::min<std::size_t>(map.height, prior->getSizeY());
  for (std::size_t row = 0; row < h; ++row)
    for (std::size_t col = 0; col < w; ++col)
      prior->setCell(static_cast<int>(col), static_cast<int>(row),
                     1.0f - map.probability[row * map.width + col]);  // MRPT: p(free)
  configure_mcl_filter();
}

// The likelihood model on `prior`, the filter and its options (all from the parameters).
void GridMapper::Impl::configure_mcl_filter() {
  auto& lo = prior->likelihoodOptions;
  lo.likelihoodMethod = mrpt::maps::COccupancyGridMap2D::lmLikelihoodField_Thrun;
  lo.LF_decimation = 1;  // 16 rays: use them all (the default 5 keeps 3)
  lo.LF_stdHit = static_cast<float>(params.mcl_sigma_hit);
  lo.LF_maxCorrsDistance = 0.5f;
  lo.LF_zHit = 0.95f;
  lo.LF_zRandom = 0.05f;
  lo.enableLikelihoodCache = true;

  mcl = std::make_unique<mrpt::slam::CMonteCarloLocalization2D>(params.mcl_particles);
  mcl->options.metricMap = prior;
  mcl->setMinLoggingLevel(mrpt::system::LVL_ERROR);
  mcl->logging_enable_console_output = false;
  pf.setMinLoggingLevel(mrpt::system::LVL_ERROR);
  pf.logging_enable_console_output = false;
  pf.m_options.PF_algorithm = mrpt::bayes::CParticleFilter::pfStandardProposal;
  pf.m_options.resamplingMethod = mrpt::bayes::CParticleFilter::prSystematic;
  pf.m_options.adaptiveSampleSize = false;
  pf.m_options.BETA = 0.5;
}

// Reseeds MRPT's process-wide generator from this mapper's own one (caller holds the lock).
void GridMapper::Impl::reseed_mrpt_random() {
  mrpt::random::getRandomGenerator().randomize(static_cast<std::uint32_t>(rng() >> 32));
}

void GridMapper::Impl::mcl_reset(const Pose2D& s) {
  std::lock_guard<std::mutex> lock(mrpt_global_random_mutex());
  reseed_mrpt_random();
  const double sx = params.mcl_init_std_xy, st = params.mcl_init_std_theta;
  if (sx == 0.0 && st == 0.0) {
    mcl->resetDeterministic(mrpt::math::TPose2D(s.x, s.y, s.theta), params.mcl_particles);
  } else {
    // Uniform box of the same standard deviation: half-width sqrt(3)*sd.
    const double hx = std::sqrt(3.0) * sx, ht = std::sqrt(3.0) * st;
    mcl->resetUniform(s.x - hx, s.x + hx, s.y - hx, s.y + hx, s.theta - ht, s.theta + ht,
                      static_cast<int>(params.mcl_particles));
  }
}

Pose2D GridMapper::Impl::mcl_step(const RangeScan& s, const Odometry& d, Eigen::Matrix3d& out_cov) {
  mrpt::obs::CActionRobotMovement2D act;
  const Eigen::Matrix3d c = increment_covariance(d, params);
  mrpt::math::CMatrixDouble33 mc;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) mc(i, j) = c(i, j);
  act.poseChange = std::make_shared<mrpt::poses::CPosePDFGaussian>(
      mrpt::poses::CPose2D(d.dx, d.dy, d.dtheta), mc);
  act.rawOdometryIncrementReading = mrpt::poses::CPose2D(d.dx, d.dy, d.dtheta);
  act.estimationMethod = mrpt::obs::CActionRobotMovement2D::emOdometry;
  act.timestamp = next_time();
  mrpt::obs::CActionCollection actions;
  actions.insert(act);
  mrpt::obs::CSensoryFrame sf;
  auto obs = mrpt::obs::CObservation2DRangeScan::Create();
  fill_scan(s, *obs, false);
  obs->timestamp = act.timestamp;
  sf.insert(obs);
  {
    std::lock_guard<std::mutex> lock(mrpt_global_random_mutex());
    reseed_mrpt_random();
    pf.executeOn(*mcl, &actions, &sf);
  }
  const auto [cov6, mean] = mcl->getCovarianceAndMean();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out_cov(i, j) = cov6(i, j);
  return from_mrpt(mean);
}

}  // namespace gtsom_nav
