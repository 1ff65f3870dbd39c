# expect: 7:3: unachievable_condition needs 'outcome: unachievable'
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
expect:
  outcome: goal_reached
  unachievable_condition: battery_ok
