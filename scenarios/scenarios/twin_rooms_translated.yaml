# Twin rooms with the initial particles seeded in exactly translated pairs (x, y, th) and
# (x + 8, y, th): every hypothesis in room A has its twin in room C from the first step, and the
# twin sees the same scan (rooms A and C are translates but for the doorway, 10 cm further east
# in C; world/tests/symmetry.rs). This is the chapter's ambiguity: the belief should hold both
# rooms (two modes of >= 20% mass each) until the robot's scans reach through the doorway or it
# leaves room A. (A mirrored twin sees the mirror image of the scan, which is not ambiguous.)
# The start is in the east half of room A, where the likelihood field cannot tell the twins
# apart (ln p(z|A) - ln p(z|C) < 1 for the true scan); near the doorway it can (10-20 nats).
name: twin_rooms_translated
description: twin rooms, initial particles in translated pairs (x, y) and (x + 8, y)
trials: 6
duration_s: 40
lidar: {noise: {sigma_hit: 0.01}}
start: {x: 2.7, y: 6.5, yaw_deg: 0, jitter_xy_m: 0.15, jitter_yaw_deg: 20}
route:
  waypoints: [[3.3, 6.5], [3.3, 6.1], [2.6, 6.1], [2.6, 6.6], [3.2, 6.6], [3.2, 6.0], [1.95, 6.0], [1.95, 4.75], [3.75, 4.75], [6.0, 4.75]]
  max_speed_mps: 0.4
task:
  type: global
  seeding: {translated_pairs: {dx: 8.0, particles: 2000}}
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
  # Nav2's default `likelihood_field` (1 + sum of cubed beam terms) is far flatter than the
  # product: the twins' small differences do not add up over beams, so both modes survive.
  - name: mcl_nav2_lf
    spec: {type: mcl, max_particles: 2000, laser_model_type: likelihood_field}
  - name: amcl_nav2_lf
    spec: {type: amcl, max_particles: 2000, min_particles: 300, laser_model_type: likelihood_field}
