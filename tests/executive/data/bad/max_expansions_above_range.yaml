# expect: 6:19: max_expansions: must be <= 1000000, got 99999999999
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
limits:
  max_expansions: 99999999999
