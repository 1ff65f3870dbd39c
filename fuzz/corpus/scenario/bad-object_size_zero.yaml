# expect: 7:17: size[1]: must be > 0, got 0
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
objects:
  - name: cube
    size: [0.1, 0, 0.1]
