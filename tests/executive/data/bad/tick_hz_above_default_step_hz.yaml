# expect: 6:12: physics.step_hz 240 / limits.tick_hz 1000 gives 0 physics steps per tick; it must give 1 to 1000 (with none, simulated time never advances)
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
limits:
  tick_hz: 1000
