# expect: 5:12: physics.step_hz 4 / limits.tick_hz 10 gives 0 physics steps per tick; it must give 1 to 1000 (with none, simulated time never advances)
robot:
  urdf: ../robots/tiny.urdf
physics:
  step_hz: 4
goals: [battery_ok]
