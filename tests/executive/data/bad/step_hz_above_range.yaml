# expect: 5:12: step_hz: must be in (0, 10000], got 1000000
robot:
  urdf: ../robots/tiny.urdf
physics:
  step_hz: 1e6
goals: [battery_ok]
