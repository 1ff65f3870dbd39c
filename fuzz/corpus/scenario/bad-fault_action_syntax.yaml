# expect: 7:34: action: bad action name 'Pick(': missing ')'
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
faults:
  - name: f
    action_fails: {action: "Pick(", on_attempt: 1}
