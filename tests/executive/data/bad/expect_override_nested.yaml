# expect: 8:5: 'pabt' inside expect's replan overrides: give each executive's overrides in expect: itself
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
expect:
  outcome: goal_reached
  replan:
    pabt: {max_sim_time: 10}
