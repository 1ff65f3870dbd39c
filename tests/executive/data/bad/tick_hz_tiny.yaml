# expect: 6:12: physics.step_hz 240 / limits.tick_hz 1e-09 gives 240000000000 physics steps per tick; it must give 1 to 1000
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
limits:
  tick_hz: 1e-9
