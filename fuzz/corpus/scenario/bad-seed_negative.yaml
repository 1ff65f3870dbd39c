# expect: 2:7: seed: must be >= 0, got -3
seed: -3
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
