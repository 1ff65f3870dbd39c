# expect: 7:46: on_attempt: must be >= 1, got 0
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
faults:
  - name: first
    action_fails: {action: Pick, on_attempt: 0}
