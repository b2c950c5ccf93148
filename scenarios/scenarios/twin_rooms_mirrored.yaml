# Twin rooms with the initial particles seeded in exactly mirrored pairs about x = 6: every
# hypothesis in room A has its twin in room C from the first step.
# Start and route as twin_rooms_translated (paired): a loop in the east half of room A,
# out through the doorway at ~20 s, along the corridor to (6, 4.75) by ~34 s.
name: twin_rooms_mirrored
description: twin rooms, initial particles in mirrored pairs about x = 6
trials: 6
duration_s: 40
lidar: {noise: {sigma_hit: 0.01}}
start: {x: 2.7, y: 6.5, yaw_deg: 0, jitter_xy_m: 0.15, jitter_yaw_deg: 20}
route:
  waypoints: [[3.3, 6.5], [3.3, 6.1], [2.6, 6.1], [2.6, 6.6], [3.2, 6.6], [3.2, 6.0], [1.95, 6.0], [1.95, 4.75], [3.75, 4.75], [6.0, 4.75]]
  max_speed_mps: 0.4
task:
  type: global
  seeding: {mirrored_pairs: {axis_x: 6.0, particles: 2000}}
regions:
  - {name: room_a, rect: [0.0, 5.5, 4.0, 9.0]}
  - {name: room_c, rect: [8.0, 5.5, 12.0, 9.0]}
localizers:
  - name: mcl
    spec: {type: mcl, max_particles: 2000}
  - name: amcl
    spec: {type: amcl, max_particles: 2000, min_particles: 300}
  - name: amcl_from_sensor
    spec: {type: amcl, max_particles: 2000, min_particles: 300, injector: from_sensor}
  - name: mixture_mcl
    spec: {type: mixture_mcl, max_particles: 2000}
  - name: grid
    spec: {type: grid}
