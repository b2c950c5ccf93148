# Timed events: a person walks into the corridor at 4 s, room B's door closes at 10 s and opens
# again at 20 s, the person leaves at 24 s. The localizer's map has the door open throughout.
name: events
description: a person appears and leaves, room B's door closes and reopens
trials: 3
duration_s: 30
lidar: {noise: {sigma_hit: 0.01, p_rand: 0.01, p_max: 0.01}}
route:
  waypoints: [[2.0, 3.0], [3.75, 3.2], [3.75, 4.75], [10.5, 4.75], [3.75, 4.75], [3.75, 3.2]]
  loop: true
  max_speed_mps: 0.5
task: {type: tracking}
events:
  - {at_s: 4, person_appears: {name: visitor, route: [[8.0, 4.75], [11.0, 4.75]], speed_mps: 0.8}}
  - {at_s: 10, door: room_b, state: closed}
  - {at_s: 20, door: room_b, state: open}
  - {at_s: 24, person_leaves: visitor}
