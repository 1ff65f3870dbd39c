# expect: 6:38: action: unknown action 'Pik' (did you mean 'Pick'?); the actions are MoveTo, Pick, Place, PutDown
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
faults:
  - {name: f, action_fails: {action: Pik, on_attempt: 1}}
