# expect: 7:22: uniform: lo (0.5) is greater than hi (0.1)
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
objects:
  - name: cube
    mass: {uniform: [0.5, 0.1]}
