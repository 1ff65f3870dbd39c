# expect: 6:12: tick_hz: must be > 0, got 0
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
limits:
  tick_hz: 0
