# expect: 9:9: at: must be >= 0, got -1
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
objects:
  - name: cube
events:
  - name: e
    at: -1
    remove_object: cube
