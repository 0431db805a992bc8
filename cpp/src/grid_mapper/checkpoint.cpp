// GridMapper's checkpoint: one frame (tag "GRID_MAPPER", detail/binary_io.hpp) whose payload
// is written field by field in native byte order, no padding bytes, so that equal mappers
// write equal bytes; its sections follow the order of Impl's members. What is stored and why:
// grid_mapper.hpp, "Checkpoints".
#include <cmath>
#include <sstream>
#include <string>

#include "detail/fields.hpp"
#include "grid_mapper/impl.hpp"

namespace gtsom_nav {

namespace grid_mapper {

void write_tpose(std::ostream& os, const mrpt::math::TPose2D& p) {
  io::write_pod(os, p.x);
  io::write_pod(os, p.y);
  io::write_pod(os, p.phi);
}

mrpt::math::TPose2D read_tpose(std::istream& is, const char* what) {
  mrpt::math::TPose2D p;
  p.x = io::read_finite(is, what);
  p.y = io::read_finite(is, what);
  p.phi = io::read_finite(is, what);
  return p;
}

void write_points(std::ostream& os, const mrpt::maps::CPointsMap& m) {
  io::write_vector(os, m.getPointsBufferRef_x());
  io::write_vector(os, m.getPointsBufferRef_y());
  io::write_vector(os, m.getPointsBufferRef_z());
}

void read_points(std::istream& is, mrpt::maps::CPointsMap& m, const char* what) {
  constexpr std::uint64_t kMaxPoints = std::uint64_t{1} << 28;
  const auto x = io::read_vector<float>(is, what, kMaxPoints);
  const auto y = io::read_vector<float>(is, what, kMaxPoints);
  const auto z = io::read_vector<float>(is, what, kMaxPoints);
  if (y.size() != x.size() || z.size() != x.size()) {
    io::corrupt(std::string(what) + ": sizes differ");
  }
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i]) || !std::isfinite(z[i]))
      io::corrupt(std::string(what) + ": a point is not finite");
  }
  m.clear();
  m.setAllPoints(x, y, z);  // in order: the order shapes the k-d tree built from them
}

namespace {

void write_pose(std::ostream& os, const mrpt::poses::CPose2D& p) { write_tpose(os, p.asTPose()); }
mrpt::poses::CPose2D read_pose(std::istream& is, const char* what) {
  return mrpt::poses::CPose2D(read_tpose(is, what));
}
void write_dist(std::ostream& os, const IcpSlam::Dist& d) {
  io::write_pod(os, d.lin);
  io::write_pod(os, d.ang);
  write_tpose(os, d.last_update);
}
void read_dist(std::istream& is, IcpSlam::Dist& d) {
  d.lin = io::read_finite(is, "icp_slam distance counter");
  d.ang = io::read_finite(is, "icp_slam distance counter");
  d.last_update = read_tpose(is, "icp_slam distance counter");
}

}  // namespace

// icp_slam: the points map (every point, in order), the pose bookkeeping, the last match's
// covariance, the two displacement counters and the odometry flag: all of IcpSlam's state.
void IcpSlam::save(std::ostream& os) const {
  write_points(os, points);
  write_pose(os, odometry);
  io::write_pod<std::uint8_t>(os, has_odometry ? 1 : 0);
  io::write_pod<std::uint8_t>(os, has_localization ? 1 : 0);
  io::write_pod<std::int64_t>(os, odometry_tick);
  io::write_pod<std::int64_t>(os, localization_tick);
  write_pose(os, last_localization);
  write_pose(os, localization_odometry);
  for (int i = 0; i < 9; ++i) io::write_pod(os, match_cov.data()[i]);
  write_dist(os, since_icp);
  io::write_pod<std::uint8_t>(os, has_insertion ? 1 : 0);
  write_dist(os, since_insertion);
  io::write_pod<std::uint8_t>(os, odometry_since_icp ? 1 : 0);
}

void IcpSlam::load(std::istream& is) {
  read_points(is, points, "icp_slam points map");
  odometry = read_pose(is, "icp_slam odometry");
  has_odometry = io::read_bool(is, "icp_slam odometry flag");
  has_localization = io::read_bool(is, "icp_slam localization flag");
  odometry_tick = io::read_pod<std::int64_t>(is, "icp_slam clock");
  localization_tick = io::read_pod<std::int64_t>(is, "icp_slam clock");
  last_localization = read_pose(is, "icp_slam localization");
  localization_odometry = read_pose(is, "icp_slam localization");
  for (int i = 0; i < 9; ++i) match_cov.data()[i] = io::read_finite(is, "icp_slam covariance");
  read_dist(is, since_icp);
  has_insertion = io::read_bool(is, "icp_slam insertion flag");
  read_dist(is, since_insertion);
  odometry_since_icp = io::read_bool(is, "icp_slam odometry flag");
  if (odometry_tick < 0 || localization_tick < 0) io::corrupt("icp_slam clock");
}

}  // namespace grid_mapper

namespace {
constexpr const char* kTag = "GRID_MAPPER";
// 2: one frame whose checksum covers the whole frame; the parameters in their field list's
// order; icp_slam's own state instead of CMetricMapBuilderICP's private fields.
// 3: GridMapperParams.max_map_size.
// 4: GridMapperParams.icp_decimation.
constexpr std::uint32_t kVersion = 4;
}  // namespace

using namespace grid_mapper;

void GridMapper::save(std::ostream& os) const {
  const Impl& m = *impl_;
  std::ostringstream out(std::ios::binary);

  // Parameters and the generator.
  detail::write_fields(out, m.params);
  {
    std::ostringstream text;
    text << m.rng;  // the standard's text form: exact
    io::write_string(out, text.str());
  }
  // Scan geometry.
  io::write_pod<std::uint8_t>(out, m.have_geometry ? 1 : 0);
  io::write_pod<std::uint64_t>(out, m.n_rays);
  for (double v : {m.angle_min, m.angle_increment, m.range_max}) io::write_pod(out, v);
  io::write_pod<std::uint8_t>(out, m.reversed ? 1 : 0);
  // Pose, covariance, counters, statistics.
  io::write_pod<std::uint8_t>(out, m.started ? 1 : 0);
  for (double v : {m.estimate.x, m.estimate.y, m.estimate.theta}) io::write_pod(out, v);
  for (int i = 0; i < 9; ++i) io::write_pod(out, m.cov.data()[i]);
  io::write_pod<std::uint64_t>(out, m.total_steps);
  io::write_pod<std::int64_t>(out, m.tick);
  io::write_pod<std::uint64_t>(out, m.episodes.size());
  for (const MapperEpisodeRecord& e : m.episodes) {
    io::write_pod<std::uint64_t>(out, e.steps);
    io::write_pod<std::uint64_t>(out, e.evaluated_steps);
    io::write_pod(out, e.ate);
    io::write_pod(out, e.final_position_error);
  }
  io::write_pod(out, m.sum_sq_error);
  m.grid.save_state(out);

  switch (m.params.mode) {
    case LocalizationMode::scan_to_map: {
      write_points(out, m.reference);
      io::write_pod<std::uint64_t>(out, m.cell_hits.size());
      for (const auto& h : m.cell_hits) {
        io::write_pod(out, h.key);
        io::write_pod(out, h.sx);
        io::write_pod(out, h.sy);
        io::write_pod<std::uint64_t>(out, h.n);
        io::write_pod<std::uint8_t>(out, h.in_reference ? 1 : 0);
      }
      io::write_pod<std::uint64_t>(out, m.steps_since_rebuild);
      break;
    }
    case LocalizationMode::icp_slam:
      m.icp->save(out);
      break;
    case LocalizationMode::mcl: {
      m.prior->save_state(out);
      const auto& particles = m.mcl->m_particles;
      io::write_pod<std::uint64_t>(out, particles.size());
      for (const auto& part : particles) {
        write_tpose(out, part.d);
        io::write_pod(out, part.log_w);
      }
      break;
    }
    case LocalizationMode::odometry:
    case LocalizationMode::ground_truth:
      break;
  }

  io::write_frame(os, kTag, kVersion, out.str());
  if (!os) throw std::runtime_error("GridMapper.save: write failed");
}

GridMapper GridMapper::load(std::istream& is) {
  std::string payload;
  try {
    payload = io::read_frame(is, kTag, kVersion);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string("GridMapper.load: ") + e.what());
  }
  std::istringstream in(payload, std::ios::binary);
  try {
    GridMapperParams params;
    detail::read_fields(in, params);
    if (static_cast<std::uint8_t>(params.mode) > static_cast<std::uint8_t>(LocalizationMode::mcl))
      io::corrupt("unknown mode");
    try {
      params.validate();
    } catch (const std::invalid_argument& e) {
      io::corrupt(e.what());
    }
    auto impl = std::make_unique<Impl>(params, 0);
    Impl& m = *impl;
    io::read_text_state(in, "generator state", m.rng);
    m.configure_grid(Pose2D{});
    switch (params.mode) {
      case LocalizationMode::icp_slam:
        m.configure_icp();
        break;
      case LocalizationMode::scan_to_map:
        m.configure_scan_to_map();
        break;
      default:
        break;
    }

    m.have_geometry = io::read_bool(in, "scan geometry");
    const auto n_rays = io::read_pod<std::uint64_t>(in, "scan geometry");
    m.angle_min = io::read_finite(in, "scan geometry");
    m.angle_increment = io::read_finite(in, "scan geometry");
    m.range_max = io::read_finite(in, "scan geometry");
    m.reversed = io::read_bool(in, "scan geometry");
    if (m.have_geometry) {
      if (n_rays < 2 || n_rays > (1 << 20) || !(m.range_max > 0.0) || m.angle_increment == 0.0 ||
          m.reversed != (m.angle_increment < 0.0)) {
        io::corrupt("scan geometry");
      }
      m.n_rays = static_cast<std::size_t>(n_rays);
      m.grid.insertionOptions.maxDistanceInsertion = static_cast<float>(m.range_max);
    }

    m.started = io::read_bool(in, "started");
    m.estimate.x = io::read_finite(in, "pose");
    m.estimate.y = io::read_finite(in, "pose");
    m.estimate.theta = io::read_finite(in, "pose");
    for (int i = 0; i < 9; ++i) m.cov.data()[i] = io::read_finite(in, "covariance");
    m.total_steps = static_cast<std::size_t>(io::read_pod<std::uint64_t>(in, "steps"));
    m.tick = io::read_pod<std::int64_t>(in, "clock");
    if (m.tick < 0) io::corrupt("clock");
    const auto n_episodes = io::read_pod<std::uint64_t>(in, "episodes");
    if (n_episodes > payload.size() / 32) io::corrupt("episode count");
    m.episodes.resize(static_cast<std::size_t>(n_episodes));
    for (MapperEpisodeRecord& e : m.episodes) {
      e.steps = static_cast<std::size_t>(io::read_pod<std::uint64_t>(in, "episode stats"));
      e.evaluated_steps =
          static_cast<std::size_t>(io::read_pod<std::uint64_t>(in, "episode stats"));
      e.ate = io::read_pod<double>(in, "episode stats");  // NaN before an evaluated step
      e.final_position_error = io::read_pod<double>(in, "episode stats");
      if (e.evaluated_steps > e.steps) io::corrupt("episode stats");
    }
    if (m.started != !m.episodes.empty()) io::corrupt("episodes and the started flag disagree");
    m.sum_sq_error = io::read_pod<double>(in, "episode error sum");
    m.grid.load_state(in, "grid");

    switch (params.mode) {
      case LocalizationMode::scan_to_map: {
        read_points(in, m.reference, "reference points");
        m.reference.reindex();
        const auto n = io::read_pod<std::uint64_t>(in, "cell echoes");
        if (n > payload.size() / 33) io::corrupt("count of cell echoes");
        m.cell_hits.reserve(static_cast<std::size_t>(n));
        for (std::uint64_t i = 0; i < n; ++i) {
          Impl::CellHits h;
          h.key = io::read_pod<std::int64_t>(in, "cell echoes");
          h.sx = io::read_finite(in, "cell echoes");
          h.sy = io::read_finite(in, "cell echoes");
          h.n = io::read_pod<std::uint64_t>(in, "cell echoes");
          h.in_reference = io::read_bool(in, "cell echoes");
          if (h.n == 0) io::corrupt("a cell without echoes");
          if (!m.cell_index.find_or_insert(h.key, m.cell_hits.size()).second)
            io::corrupt("duplicate cell");
          m.cell_hits.push_back(h);
        }
        m.steps_since_rebuild =
            static_cast<std::size_t>(io::read_pod<std::uint64_t>(in, "rebuild counter"));
        if (m.steps_since_rebuild >= params.icp_reference_rebuild_interval)
          io::corrupt("rebuild counter");
        break;
      }
      case LocalizationMode::icp_slam:
        m.icp->load(in);
        break;
      case LocalizationMode::mcl: {
        m.prior = std::make_shared<Grid>();
        m.prior->load_state(in, "prior map");
        m.configure_mcl_filter();
        const auto n = io::read_pod<std::uint64_t>(in, "particles");
        if (n != params.mcl_particles) io::corrupt("particle count differs from mcl_particles");
        auto& particles = m.mcl->m_particles;
        particles.resize(static_cast<std::size_t>(n));
        for (auto& part : particles) {
          part.d = read_tpose(in, "particles");
          part.log_w = io::read_pod<double>(in, "particles");
          if (std::isnan(part.log_w)) io::corrupt("a particle weight is NaN");
        }
        break;
      }
      case LocalizationMode::odometry:
      case LocalizationMode::ground_truth:
        break;
    }
    if (in.peek() != std::char_traits<char>::eof()) io::corrupt("bytes left over after the state");
    return GridMapper(std::move(impl));
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string("GridMapper.load: ") + e.what());
  } catch (const std::logic_error& e) {  // MRPT's and ours: an inconsistent checkpoint
    throw std::runtime_error(std::string("GridMapper.load: checkpoint corrupt: ") + e.what());
  }
}

}  // namespace gtsom_nav
