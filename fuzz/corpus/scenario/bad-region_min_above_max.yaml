# expect: 7:10: min: greater than max in z (1.2 > 0.8)
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
regions:
  - name: shelf
    min: [0, 0, 1.2]
    max: [1, 1, 0.8]
