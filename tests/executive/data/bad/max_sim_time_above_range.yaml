# expect: 6:17: max_sim_time: must be in (0, 1000000], got the range [10, 10000000]
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
limits:
  max_sim_time: {uniform: [10, 1e7]}
