# The chapter's grid claim: on one logged route the grid's steady-state error is set by its
# cell size, "about 0.8 m with 0.8 m cells, about 0.16 m with 0.3 m cells, roughly half a cell
# once the cells are small enough to resolve the corridor", and its cost rises with the cell
# count whatever the robot's state. The built-in tracking loop, the grid at four cell sizes.
name: chapter_grid
description: "chapter claim: the grid's error is about half a cell"
trials: 4
duration_s: 30
lidar: {noise: {sigma_hit: 0.01, p_rand: 0.01, p_max: 0.01}}
route:
  waypoints: [[2.0, 3.0], [3.75, 3.2], [3.75, 4.75], [6.0, 4.75], [6.0, 7.0], [6.0, 4.75],
              [3.75, 4.75], [3.75, 3.2], [7.0, 3.2], [9.0, 3.2], [9.0, 1.35], [9.0, 3.2],
              [7.0, 3.2]]
  loop: true
  max_speed_mps: 0.5
task: {type: tracking, initial_sigma_xy_m: 0.1, initial_sigma_yaw_deg: 5}
sweep: {grid.xy_resolution: [0.8, 0.5, 0.3, 0.15]}
localizers:
  - name: grid
    spec: {type: grid}
