# expect: 7:21: action_order: expected a list of at least 2 actions, got 1
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
expect:
  facts:
    - action_order: [Pick]
