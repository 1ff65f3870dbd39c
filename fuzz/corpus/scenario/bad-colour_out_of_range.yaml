# expect: 7:13: color[0]: must be between 0 and 1, got 1.2
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
objects:
  - name: cube
    color: [1.2, 0, 0]
