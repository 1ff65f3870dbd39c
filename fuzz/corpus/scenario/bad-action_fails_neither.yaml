# expect: 7:19: action_fails needs 'on_attempt: N' (the N-th attempt fails) or 'probability: P' (each attempt fails with P)
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
faults:
  - name: f
    action_fails: {action: Pick}
