# The chapter's exercise on Augmented MCL's two timescales: with recovery_alpha_fast equal to
# recovery_alpha_slow the two averages w_fast and w_slow are the same number at every step, so
# p_inject = max(0, 1 - w_fast / w_slow) is 0 and the filter never injects: blind by
# construction. Two events show what that costs and what it saves, beside the usual gains
# (0.1 / 0.001):
# - a glitch at 8 s: every range garbage for 0.6 s, so that a filter gated at update_min_d
#   0.25 m sees it at one or two corrections (at 0.5 m/s); w_avg collapses there, the usual
#   gains inject for a few corrections (a false alarm while localized), the blind filter does
#   not;
# - a kidnap >= 3 m at a seeded time in [15, 20] s: the usual gains notice and recover, the
#   blind filter stays where it was, like plain MCL.
name: blind_detector
description: the chapter's blind detector (alpha_fast = alpha_slow) on a glitch and a kidnap
trials: 12
duration_s: 45
lidar: {noise: {sigma_hit: 0.01, p_rand: 0.01, p_max: 0.01}}
route:
  random_tour: {goals: 8, clearance_m: 0.35}
  max_speed_mps: 0.5
task:
  type: kidnapped
  kidnap_window_s: [15, 20]
  min_distance_m: 3.0
events:
  - {at_s: 8, lidar_glitch: {duration_s: 0.6}}
localizers:
  - name: amcl
    spec: {type: amcl}
  - name: amcl_blind
    spec: {type: amcl, recovery_alpha_fast: 0.1, recovery_alpha_slow: 0.1}
