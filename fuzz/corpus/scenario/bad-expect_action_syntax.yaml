# expect: 7:27: halted: bad action name 'MoveTo(ball': missing ')'
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
expect:
  facts:
    - halted: "MoveTo(ball"
