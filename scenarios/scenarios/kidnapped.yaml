# The kidnapped robot: tracking on the loop, then at a seeded time in [15, 20] s the robot is
# teleported to a random free pose at least 3 m away. The localizer is not told.
name: kidnapped
description: tracking, then a teleport >= 3 m at a random time in [15, 20] s
trials: 12
duration_s: 45
lidar: {noise: {sigma_hit: 0.01, p_rand: 0.01, p_max: 0.01}}
route:
  random_tour: {goals: 8, clearance_m: 0.35}
  max_speed_mps: 0.5
task:
  type: kidnapped
  kidnap_window_s: [15, 20]
  min_distance_m: 3.0
