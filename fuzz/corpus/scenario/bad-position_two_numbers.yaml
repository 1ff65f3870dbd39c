# expect: 7:15: position: expected a list of 3 numbers, got 2
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
objects:
  - name: cube
    position: [1, 2]
