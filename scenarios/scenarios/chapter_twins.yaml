# The chapter's twin-room claim: "two clusters coexist for a dozen steps before one wins" with
# the tempering slider up (kappa > 1), "about three steps" at kappa = 1. Measured on the
# translated twins (the pair a 360-degree LiDAR cannot tell apart; the chapter's widget seeds
# mirrored pairs, which such a LiDAR tells apart at the first scan: see twin_rooms_mirrored),
# MCL with the proper likelihood field at kappa = 1, 3, 10, 30. Ambiguity is counted in filter
# corrections at which both rooms each held >= 20% of the mass (`bimodal steps`).
name: chapter_twins
description: "chapter claim: twins stay ambiguous ~12 steps at kappa > 1, ~3 at kappa = 1"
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
sweep: {mcl.kappa: [1, 3, 10, 30]}
localizers:
  - name: mcl
    spec: {type: mcl, max_particles: 2000}
