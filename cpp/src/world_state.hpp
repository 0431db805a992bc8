#pragma once
// World::State: what a World checkpoint holds beyond the maze and params (private). world.cpp
// copies it out of and into the simulation; world_checkpoint.cpp writes and reads its bytes.
#include <cstdint>
#include <random>

#include "gtsom_nav/world.hpp"

namespace gtsom_nav {

struct World::State {
  std::mt19937_64 rng;                                // the world's generator
  std::normal_distribution<double> normal{0.0, 1.0};  // and its cached normal draw
  std::int64_t episodes = 0;
  int start_index = 0;  // which of the maze's starts the latest episode began at
  bool over = false;
  WorldStep last;  // the latest observation; its pose is where the robot stands
};

}  // namespace gtsom_nav
