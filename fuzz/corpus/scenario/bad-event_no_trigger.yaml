# expect: 8:5: event 'e' needs a trigger: 'at: SECONDS' or 'when: FACT'
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
objects:
  - name: cube
events:
  - name: e
    remove_object: cube
