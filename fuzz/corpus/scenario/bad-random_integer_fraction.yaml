# expect: 7:46: on_attempt: an integer range needs integer bounds, got [1, 2.5]
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
faults:
  - name: f
    action_fails: {action: Pick, on_attempt: {uniform: [1, 2.5]}}
