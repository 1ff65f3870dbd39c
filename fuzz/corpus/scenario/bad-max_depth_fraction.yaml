# expect: 6:14: max_depth: expected an integer, got '2.5'
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
limits:
  max_depth: 2.5
