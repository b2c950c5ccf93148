# Slip: aggressive driving (1.2 m/s, 4 m/s^2, a stiff motor ramp) back and forth over the wet
# kitchen tiles (friction 0.2): the wheels spin and the encoders over-report.
name: slip
description: aggressive driving over the wet kitchen tiles (friction 0.2)
trials: 4
duration_s: 30
lidar: {noise: {sigma_hit: 0.01, p_rand: 0.01, p_max: 0.01}}
robot:
  drive: {max_acceleration: 6.0}
route:
  waypoints: [[7.0, 3.2], [8.3, 3.2], [8.3, 1.35], [10.9, 1.35], [8.3, 1.35], [8.3, 3.2]]
  loop: true
  max_speed_mps: 1.2
  max_accel_mps2: 4.0
  max_omega_radps: 3.0
task: {type: tracking}
