# expect: 7:19: count: must be >= 1, got 0
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
faults:
  - name: f
    slip: {count: 0}
