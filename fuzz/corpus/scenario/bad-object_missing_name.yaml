# expect: 6:5: missing required key 'name' in object
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
objects:
  - shape: box
    mass: 0.2
