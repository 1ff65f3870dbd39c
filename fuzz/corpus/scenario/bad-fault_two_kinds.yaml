# expect: 8:5: fault 'f' is one fault: 'arm_breaks' and 'slip' cannot be combined (use two faults)
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
faults:
  - name: f
    arm_breaks: {arm: left}
    slip: {after: 1}
