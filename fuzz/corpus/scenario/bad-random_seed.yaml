# expect: 2:7: seed: cannot be random: random ranges are drawn from the seed
seed: {uniform: [1, 10]}
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
