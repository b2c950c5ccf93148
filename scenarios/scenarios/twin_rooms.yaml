# The chapter's twin rooms: a global start in room A, whose mirror image is room C. The belief
# should hold both rooms (two modes of >= 20% mass each) until the robot leaves room A.
name: twin_rooms
description: global start in room A (mirror of room C), leave through the corridor
trials: 6
duration_s: 40
lidar: {noise: {sigma_hit: 0.01}}
start: {x: 0.8, y: 6.2, yaw_deg: 0}
route:
  waypoints: [[3.1, 6.2], [3.1, 6.9], [3.1, 6.2], [1.95, 6.2], [1.95, 4.75], [3.75, 4.75], [6.0, 4.75]]
  max_speed_mps: 0.4
task: {type: global}
regions:
  - {name: room_a, rect: [0.0, 5.5, 4.0, 9.0]}
  - {name: room_c, rect: [8.0, 5.5, 12.0, 9.0]}
