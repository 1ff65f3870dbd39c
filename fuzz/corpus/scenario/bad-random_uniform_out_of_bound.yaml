# expect: 7:11: mass: must be > 0, got the range [-1, 1]
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
objects:
  - name: cube
    mass: {uniform: [-1, 1]}
