// MRPT simplemaps (pose + scan pairs) into an occupancy grid (rawlog.hpp): parsed in a guarded
// child first, as rawlogs are (rawlog.cpp), and the grid's extent bounded before MRPT
// allocates it.
#include <mrpt/io/CMemoryStream.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/maps/CSimpleMap.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/poses/CPose3D.h>
#include <mrpt/poses/CPose3DPDF.h>
#include <mrpt/serialization/CArchive.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "detail/require.hpp"
#include "grid_mapper/occupancy_export.hpp"
#include "gtsom_nav/maze.hpp"
#include "gtsom_nav/rawlog.hpp"
#include "gtsom_nav/types.hpp"
#include "io/rawlog_walk.hpp"

namespace gtsom_nav {

namespace {

// Calls visit(pose index, the robot's pose, scan) for each 2-D laser scan of the simplemap, in
// order (an entry without a pose or a frame, and other observations, are passed over).
template <class Visit>
void for_each_scan(const mrpt::maps::CSimpleMap& sm, Visit&& visit) {
  for (std::size_t i = 0; i < sm.size(); ++i) {
    mrpt::poses::CPose3DPDF::ConstPtr pdf;
    mrpt::obs::CSensoryFrame::ConstPtr sf;
    sm.get(i, pdf, sf);
    if (!pdf || !sf) continue;
    const mrpt::poses::CPose3D robot = pdf->getMeanVal();
    for (const auto& obs : *sf) {
      if (!obs || !IS_CLASS(*obs, mrpt::obs::CObservation2DRangeScan)) continue;
      visit(i, robot, static_cast<const mrpt::obs::CObservation2DRangeScan&>(*obs));
    }
  }
}

}  // namespace

OccupancyGrid simplemap_to_occupancy_grid(const std::string& path, double resolution) {
  using detail::fail;
  if (!(resolution >= 0.01 && resolution <= 1.0))
    fail("simplemap_to_occupancy_grid: resolution must be in [0.01, 1] m, got ", resolution);
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) fail(path, ": cannot open the file");
  }
  bool gzip_error = false;
  const std::vector<unsigned char> bytes = rawlog::read_bytes(path, gzip_error);
  if (gzip_error) fail(path, ": corrupt or truncated gzip data");
  auto parse = [&](mrpt::maps::CSimpleMap& sm) {
    mrpt::io::CMemoryStream mem;
    mem.assignMemoryNotOwn(bytes.data(), bytes.size());
    auto archive = mrpt::serialization::archiveFrom(mem);
    archive >> sm;
  };
  std::uint64_t entry = 0, offset = 0;
  std::string message;
  const rawlog::Guarded g = rawlog::run_guarded(
      [&](const rawlog::Report&) {
        mrpt::maps::CSimpleMap sm;
        parse(sm);
      },
      bytes.size(), entry, offset, message);
  if (g == rawlog::Guarded::threw)
    fail(path, ": not an MRPT simplemap (", rawlog::printable(message), ")");
  if (g == rawlog::Guarded::died)
    fail(path, ": not an MRPT simplemap, or corrupt (MRPT's deserializer would crash on it)");
  mrpt::maps::CSimpleMap sm;
  try {
    parse(sm);
  } catch (const std::exception& e) {
    fail(path, ": not an MRPT simplemap (", rawlog::printable(e.what()), ")");
  }
  // The grid's extent, bounded before MRPT allocates it: the first allocation's square, and
  // around every pose the reach of its scans (maxRange, the sensor's offset, and the margin
  // MRPT adds when it grows the grid). A pose far out (a simplemap moved by 1e7 m) made MRPT
  // grow a float grid until it crashed, or write a map our reader refuses; refused here at
  // the first pose that takes the map beyond what a map may hold (MAX_GRID_CELLS cells, and
  // kMaxCoordinate metres from the origin).
  constexpr double kInitialHalf = 10.0;
  constexpr double kGrowMargin = 2.0;  // metres MRPT may add beyond a scan when it resizes
  double bx0 = -kInitialHalf, bx1 = kInitialHalf, by0 = -kInitialHalf, by1 = kInitialHalf;
  for_each_scan(sm, [&](std::size_t i, const mrpt::poses::CPose3D& robot,
                        const mrpt::obs::CObservation2DRangeScan& s) {
    const double reach = static_cast<double>(s.maxRange) +
                         std::hypot(s.sensorPose.x(), s.sensorPose.y()) + kGrowMargin;
    const double x = robot.x(), y = robot.y();
    if (!(std::isfinite(x) && std::isfinite(y) && std::isfinite(reach)))
      fail(path, ": pose ", i, ": the pose or its scan's maxRange is not finite");
    bx0 = std::min(bx0, x - reach);
    bx1 = std::max(bx1, x + reach);
    by0 = std::min(by0, y - reach);
    by1 = std::max(by1, y + reach);
    const double cells = std::ceil((bx1 - bx0) / resolution) * std::ceil((by1 - by0) / resolution);
    const double far = std::max({-bx0, bx1, -by0, by1});
    if (far > kMaxCoordinate || cells > static_cast<double>(kMaxGridCells)) {
      std::ostringstream why;
      if (far > kMaxCoordinate)
        why << "reaches beyond " << kMaxCoordinate << " m of the origin (kMaxCoordinate)";
      else
        why << "is more than MAX_GRID_CELLS (" << kMaxGridCells << ") cells of " << resolution
            << " m";
      using detail::g;
      fail(path, ": pose ", i, " at (", g(x), ", ", g(y), ") m, with its scan's reach of ",
           g(reach), " m, takes the map to x ", g(bx0), " .. ", g(bx1), " m, y ", g(by0), " .. ",
           g(by1), " m, which ", why.str(), "; refused before building the map");
    }
  });
  mrpt::maps::COccupancyGridMap2D grid(-kInitialHalf, kInitialHalf, -kInitialHalf, kInitialHalf,
                                       static_cast<float>(resolution));
  auto& o = grid.insertionOptions;
  o.considerInvalidRangesAsFreeSpace = false;  // a no return is neither wall nor free space
  o.wideningBeamsWithDistance = false;
  o.decimation = 1;
  std::size_t scans = 0;
  for_each_scan(sm, [&](std::size_t, const mrpt::poses::CPose3D& robot,
                        const mrpt::obs::CObservation2DRangeScan& scan) {
    mrpt::obs::CObservation2DRangeScan s = scan;  // a copy: its aperture is widened below
    const std::size_t n = s.getScanSize();
    if (n < 2) return;
    // The grid spaces rays aperture/n apart, everything else aperture/(n-1): widen the
    // aperture and turn the sensor by half a ray so that its rays land where they were.
    const double ap = s.aperture;
    const double half_ray = ap / (2.0 * static_cast<double>(n - 1));
    s.aperture = static_cast<float>(ap * static_cast<double>(n) / static_cast<double>(n - 1));
    const auto& sp = s.sensorPose;
    s.sensorPose = mrpt::poses::CPose3D(sp.x(), sp.y(), sp.z(),
                                        sp.yaw() + (s.rightToLeft ? half_ray : -half_ray),
                                        sp.pitch(), sp.roll());
    o.maxDistanceInsertion = s.maxRange;
    grid.insertObservation(s, robot);
    ++scans;
  });
  if (scans == 0) fail(path, ": the simplemap holds no 2D laser scan");
  return grid_mapper::to_occupancy_grid(grid);
}

}  // namespace gtsom_nav
