# expect: 6:3: objects: expected a list, got a mapping
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
objects:
  name: cube
