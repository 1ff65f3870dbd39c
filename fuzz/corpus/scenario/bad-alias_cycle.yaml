# expect: 5:10: objects[0]: expected a mapping, got a list
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
objects: &loop [*loop]
