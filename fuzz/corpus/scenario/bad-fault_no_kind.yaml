# expect: 6:5: fault 'f' needs a kind: action_fails, arm_breaks or slip
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
faults:
  - name: f
