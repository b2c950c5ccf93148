# A long run: five minutes of random tours through the whole flat, with a few people.
name: long_run
description: five minutes of random tours with 3 people
trials: 2
duration_s: 300
lidar: {noise: {sigma_hit: 0.01, p_rand: 0.01, p_max: 0.01}}
crowd: {people: 3}
route:
  random_tour: {goals: 40, clearance_m: 0.35}
  max_speed_mps: 0.6
task: {type: tracking}
