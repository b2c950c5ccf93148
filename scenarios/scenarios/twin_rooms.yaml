# The chapter's twin rooms: a global start in room A. Rooms A and C are mirror images about
# x = 6 and translates by (8, 0) but for the doorway; a translated twin sees nearly the same
# scan, so the belief may hold both rooms (two modes of >= 20% mass each) until the robot's
# scans reach the doorway. See twin_rooms_translated for the seeded version.
# Start and route as twin_rooms_translated (paired): a loop in the east half of room A,
# out through the doorway at ~20 s, along the corridor to (6, 4.75) by ~34 s.
name: twin_rooms
description: global start in room A (mirror of room C), leave through the corridor
trials: 6
duration_s: 40
lidar: {noise: {sigma_hit: 0.01}}
start: {x: 2.7, y: 6.5, yaw_deg: 0, jitter_xy_m: 0.15, jitter_yaw_deg: 20}
route:
  waypoints: [[3.3, 6.5], [3.3, 6.1], [2.6, 6.1], [2.6, 6.6], [3.2, 6.6], [3.2, 6.0], [1.95, 6.0], [1.95, 4.75], [3.75, 4.75], [6.0, 4.75]]
  max_speed_mps: 0.4
task: {type: global}
regions:
  - {name: room_a, rect: [0.0, 5.5, 4.0, 9.0]}
  - {name: room_c, rect: [8.0, 5.5, 12.0, 9.0]}
