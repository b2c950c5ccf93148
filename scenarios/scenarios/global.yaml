# Global localization: the belief starts uniform over free space; the robot drives from the
# living room into the corridor and room B.
name: global
description: uniform start, drive living room -> corridor -> room B
trials: 8
duration_s: 40
lidar: {noise: {sigma_hit: 0.01, p_rand: 0.01, p_max: 0.01}}
route:
  waypoints: [[1.5, 3.2], [3.75, 3.2], [3.75, 4.75], [6.0, 4.75], [6.0, 7.0], [6.0, 4.75],
              [10.0, 4.75]]
  max_speed_mps: 0.5
task: {type: global}
