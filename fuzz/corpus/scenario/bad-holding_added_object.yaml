# expect: 4:32: object: 'apple' is not there at the start: event 'spawn' adds it later
robot:
  urdf: ../robots/tiny.urdf
  holding: {arm: left, object: apple}
goals: [battery_ok]
events:
  - name: spawn
    at: 2
    add_object: {name: apple, shape: sphere, radius: 0.04}
