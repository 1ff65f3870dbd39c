# expect: 7:11: mass: must be > 0, got -0.2
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
objects:
  - name: cube
    mass: -0.2
