# Position tracking: a known start (sigma 0.1 m, 5 deg), a loop through the living room, the
# corridor, room B and the kitchen, typical LiDAR noise.
name: tracking
description: known start, loop living room -> corridor -> room B -> kitchen
trials: 8
duration_s: 40
lidar: {noise: {sigma_hit: 0.01, p_rand: 0.01, p_max: 0.01}}
route:
  waypoints: [[2.0, 3.0], [3.75, 3.2], [3.75, 4.75], [6.0, 4.75], [6.0, 7.0], [6.0, 4.75],
              [3.75, 4.75], [3.75, 3.2], [7.0, 3.2], [9.0, 3.2], [9.0, 1.35], [9.0, 3.2],
              [7.0, 3.2]]
  loop: true
  max_speed_mps: 0.6
task:
  type: tracking
  initial_sigma_xy_m: 0.1
  initial_sigma_yaw_deg: 5
