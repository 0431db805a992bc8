#pragma once
/// \file collision_check.hpp
/// What a range scan says about the robot's next forward step, before it is taken: the
/// sensor's prediction of a collision (ExplorationParams::predict_collisions).

#include "gtsom_nav/types.hpp"

namespace gtsom_nav {

/// Whether a straight forward move of `distance` metres would bring the robot's disc of
/// `radius` metres into a return of `scan`, the scan taken at the robot's pose: some valid ray's
/// end point (placed in the robot's frame through scan.sensor_pose) lies within `radius` of the
/// segment from the robot's centre to `distance` ahead of it. Exact for the returns seen; a wall
/// between two rays that no ray hits is not seen (one degree apart, a gap of 9 mm at 0.5 m).
/// A ray marked invalid (no return) is skipped. Throws std::invalid_argument for a radius or a
/// distance that is negative or not finite.
bool forward_blocked(const RangeScan& scan, double radius, double distance);

}  // namespace gtsom_nav
