# expect: 5:35: position[2]: must be at most 1000000 in magnitude, got 1e+300
robot:
  urdf: ../robots/tiny.urdf
objects:
  - {name: cube, position: [0, 0, 1e300]}
goals: [battery_ok]
