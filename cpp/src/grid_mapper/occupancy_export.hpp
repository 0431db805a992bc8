#pragma once
// An MRPT occupancy grid as the library's OccupancyGrid: one conversion for the mapper's map
// (GridMapper::occupancy_grid) and for maps built from recorded data (the simplemap reader).
#include <mrpt/maps/COccupancyGridMap2D.h>

#include "gtsom_nav/grid_mapper.hpp"

namespace gtsom_nav::grid_mapper {

/// Row-major, row 0 at y_min (MRPT's layout). MRPT stores the probability of being free
/// (1 = free, as in an image), hence 1 - value.
inline OccupancyGrid to_occupancy_grid(const mrpt::maps::COccupancyGridMap2D& g) {
  OccupancyGrid out;
  out.resolution = g.getResolution();
  out.origin_x = g.getXMin();
  out.origin_y = g.getYMin();
  out.width = g.getSizeX();
  out.height = g.getSizeY();
  out.probability.resize(out.width * out.height);
  const auto& raw = g.getRawMap();
  for (std::size_t i = 0; i < raw.size() && i < out.probability.size(); ++i)
    out.probability[i] = 1.0f - mrpt::maps::COccupancyGridMap2D::l2p(raw[i]);
  return out;
}

}  // namespace gtsom_nav::grid_mapper
