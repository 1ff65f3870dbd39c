# expect: 7:47: probability: must be between 0 and 1, got 1.5
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
faults:
  - name: flaky
    action_fails: {action: Pick, probability: 1.5}
