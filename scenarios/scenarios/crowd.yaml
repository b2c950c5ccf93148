# Crowd mode: 0, 5, 10 and 20 people on random tours while the robot tracks its loop, with
# beam rejection off, chi_rej 0.6 and chi_rej 0.1 (Table 8.4's dynamic-environment test), and
# Nav2's beam skipping (do_beamskip with Nav2's distance 0.5 m and thresholds 0.3 / 0.9).
name: crowd
description: people on random tours; beam rejection off / chi_rej 0.6 / chi_rej 0.1 / Nav2 beam skipping
trials: 4
duration_s: 30
lidar: {noise: {sigma_hit: 0.01, p_rand: 0.01, p_max: 0.01}}
route:
  waypoints: [[2.0, 3.0], [3.75, 3.2], [3.75, 4.75], [6.0, 4.75], [6.0, 7.0], [6.0, 4.75],
              [3.75, 4.75], [3.75, 3.2], [7.0, 3.2], [9.0, 3.2], [9.0, 1.35], [9.0, 3.2],
              [7.0, 3.2]]
  loop: true
  max_speed_mps: 0.5
task: {type: tracking}
sweep:
  crowd.people: [0, 5, 10, 20]
localizers:
  - name: amcl_no_rejection
    spec: {type: amcl, max_particles: 1000, min_particles: 300}
  - name: amcl_chi_rej_0.6
    spec: {type: amcl, max_particles: 1000, min_particles: 300, chi_rej: 0.6}
  - name: amcl_chi_rej_0.1
    spec: {type: amcl, max_particles: 1000, min_particles: 300, chi_rej: 0.1}
  - name: amcl_beamskip
    spec: {type: amcl, max_particles: 1000, min_particles: 300, do_beamskip: true}
