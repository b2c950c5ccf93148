# The chapter's kidnap claim, under its conditions: twelve seeded kidnaps, M = 2048 fixed
# (no KLD), uniform injection. The chapter: plain MCL re-localized once in twelve, Augmented
# MCL nine times "with a median of about five filter steps between the teleport and a
# converged, correct estimate". Steps are filter corrections (not scans). 48 trials (four times
# the chapter's twelve) so that the intervals can tell 1/12 from 4/12.
name: chapter_kidnap
description: "chapter claim: MCL ~1/12 kidnaps recovered, Augmented MCL ~9/12 in ~5 steps"
trials: 48
duration_s: 45
lidar: {noise: {sigma_hit: 0.01, p_rand: 0.01, p_max: 0.01}}
route:
  random_tour: {goals: 8, clearance_m: 0.35}
  max_speed_mps: 0.5
task:
  type: kidnapped
  kidnap_window_s: [15, 20]
  min_distance_m: 3.0
localizers:
  - name: mcl
    spec: {type: mcl, max_particles: 2048}
  - name: amcl
    spec: {type: amcl, kld: false, max_particles: 2048}
