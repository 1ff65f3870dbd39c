# expect: 7:49: action_fails takes 'on_attempt' or 'probability', not both
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
faults:
  - name: f
    action_fails: {action: Pick, on_attempt: 1, probability: 0.5}
