# expect: 6:12: tick_hz: must be in (0, 1000], got 0
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
limits:
  tick_hz: 0
