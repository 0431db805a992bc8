// WorldParams::validate: the world's parameter checks (the dynamics: world.cpp).
#include <cmath>

#include "detail/angles.hpp"
#include "detail/fields.hpp"
#include "gtsom_nav/world.hpp"

namespace gtsom_nav {

using detail::kPi;
using detail::kTwoPi;

void WorldParams::validate() const {
  // The upper bounds keep every derived Box2D quantity (single precision: time step, density,
  // ray end points) finite and meaningful; none limits a sensible robot.
  auto in = [](double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; };
  detail::check(&WorldParams::robot_radius, in(robot_radius, 1e-3, 100.0), "must be ",
                "in [0.001, 100] (metres)", ", got ", detail::g(robot_radius));
  detail::check(&WorldParams::robot_mass, in(robot_mass, 1e-6, 1e6), "must be ",
                "in [1e-6, 1e6] (kg)", ", got ", detail::g(robot_mass));
  detail::check(&WorldParams::forward_step, in(forward_step, 1e-4, 100.0), "must be ",
                "in [0.0001, 100] (metres)", ", got ", detail::g(forward_step));
  detail::check(&WorldParams::turn_angle,
                std::isfinite(turn_angle) && turn_angle > 0 && turn_angle <= kPi, "must be ",
                "in (0, pi] (radians)", ", got ", detail::g(turn_angle));
  detail::check(&WorldParams::forward_speed, in(forward_speed, 1e-3, 1e3), "must be ",
                "in [0.001, 1000] (m/s)", ", got ", detail::g(forward_speed));
  detail::check(&WorldParams::substeps, substeps >= 1 && substeps <= 10000, "must be ",
                "in [1, 10000]", ", got ", detail::g(substeps));
  detail::check(&WorldParams::substeps, forward_step / substeps <= 2.0, "must be ",
                "large enough that forward_step / substeps <= 2 m (Box2D's b2_maxTranslation)",
                ", got ", detail::g(substeps));
  detail::check(&WorldParams::velocity_iterations,
                velocity_iterations >= 1 && velocity_iterations <= 1000, "must be ", "in [1, 1000]",
                ", got ", detail::g(velocity_iterations));
  detail::check(&WorldParams::position_iterations,
                position_iterations >= 1 && position_iterations <= 1000, "must be ", "in [1, 1000]",
                ", got ", detail::g(position_iterations));
  detail::check(&WorldParams::n_rays, n_rays >= 1 && n_rays <= 4096, "must be ", "in [1, 4096]",
                ", got ", detail::g(n_rays));
  detail::check(&WorldParams::fov, std::isfinite(fov) && fov > 0 && fov <= kTwoPi + 1e-9,
                "must be ", "in (0, 2 pi] (radians)", ", got ", detail::g(fov));
  detail::check(&WorldParams::range_max, in(range_max, 1e-3, 1e4), "must be ",
                "in [0.001, 10000] (metres)", ", got ", detail::g(range_max));
  detail::check(&WorldParams::range_noise_sigma, in(range_noise_sigma, 0.0, 1e4), "must be ",
                "in [0, 10000] (metres)", ", got ", detail::g(range_noise_sigma));
  detail::check(&WorldParams::odom_alpha1, in(odom_alpha1, 0.0, 1e6), "must be ", "finite and >= 0",
                ", got ", detail::g(odom_alpha1));
  detail::check(&WorldParams::odom_alpha2, in(odom_alpha2, 0.0, 1e6), "must be ", "finite and >= 0",
                ", got ", detail::g(odom_alpha2));
  detail::check(&WorldParams::odom_alpha3, in(odom_alpha3, 0.0, 1e6), "must be ", "finite and >= 0",
                ", got ", detail::g(odom_alpha3));
  detail::check(&WorldParams::odom_alpha4, in(odom_alpha4, 0.0, 1e6), "must be ", "finite and >= 0",
                ", got ", detail::g(odom_alpha4));
  detail::check(&WorldParams::move_reward, std::isfinite(move_reward), "must be ", "finite",
                ", got ", detail::g(move_reward));
  detail::check(&WorldParams::turn_reward, std::isfinite(turn_reward), "must be ", "finite",
                ", got ", detail::g(turn_reward));
  detail::check(&WorldParams::collision_reward, std::isfinite(collision_reward), "must be ",
                "finite", ", got ", detail::g(collision_reward));
  detail::check(&WorldParams::goal_reward, std::isfinite(goal_reward), "must be ", "finite",
                ", got ", detail::g(goal_reward));
  detail::check(&WorldParams::goal_radius, in(goal_radius, 0.0, 1e4), "must be ",
                "in [0, 10000] (metres; 0 = the maze's)", ", got ", detail::g(goal_radius));
  detail::check(&WorldParams::max_steps, max_steps >= 1, "must be ", ">= 1", ", got ",
                detail::g(max_steps));
}

}  // namespace gtsom_nav
