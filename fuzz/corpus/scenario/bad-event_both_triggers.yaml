# expect: 10:5: event 'e' has both 'at' and 'when': give one
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
objects:
  - name: cube
events:
  - name: e
    at: 2
    when: {holding: cube}
    remove_object: cube
