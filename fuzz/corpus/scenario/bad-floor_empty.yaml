# expect: 7:8: the floor is empty: min.x (5) must be below max.x (-5)
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
floor:
  min: [5, -5]
  max: [-5, 5]
