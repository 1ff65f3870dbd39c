# expect: 9:19: max_sim_time: less than min_sim_time (20 > 10): no run can pass
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
expect:
  min_sim_time: 20
  max_sim_time: 40
  replan:
    max_sim_time: 10
