# expect: 5:12: step_hz: must be at most 1000000 in magnitude, got 1e+300
robot:
  urdf: ../robots/tiny.urdf
physics:
  step_hz: 1e300
goals: [battery_ok]
