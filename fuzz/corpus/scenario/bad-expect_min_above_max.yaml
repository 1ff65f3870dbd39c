# expect: 7:17: min_sim_time: greater than max_sim_time (20 > 10): no run can pass
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
expect:
  max_sim_time: 10
  min_sim_time: 20
