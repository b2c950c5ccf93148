# Door change: room B's door is closed in the world but drawn open in the localizer's map.
# The robot drives the corridor past it.
name: door_closed_in_world
description: room B door closed in the world, open in the map
trials: 4
duration_s: 30
lidar: {noise: {sigma_hit: 0.01, p_rand: 0.01, p_max: 0.01}}
doors: {room_b: closed}
localizer_map: {doors: {room_b: open}}
route:
  waypoints: [[2.0, 3.0], [3.75, 3.2], [3.75, 4.75], [10.5, 4.75], [3.75, 4.75], [3.75, 3.2]]
  loop: true
  max_speed_mps: 0.5
task: {type: tracking}
