# Door change, the reverse: room B's door is open in the world but drawn closed in the map;
# the robot drives into room B through the doorway the map says is a wall.
name: door_open_in_world
description: room B door open in the world, closed in the map; drive through it
trials: 4
duration_s: 30
lidar: {noise: {sigma_hit: 0.01, p_rand: 0.01, p_max: 0.01}}
doors: {room_b: open}
localizer_map: {doors: {room_b: closed}}
route:
  waypoints: [[2.0, 3.0], [3.75, 3.2], [3.75, 4.75], [6.0, 4.75], [6.0, 7.0], [6.0, 4.75],
              [3.75, 4.75], [3.75, 3.2]]
  loop: true
  max_speed_mps: 0.5
task: {type: tracking}
