# expect: 9:40: event_fired: unknown event 'firts' (did you mean 'first'?)
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
objects:
  - name: cube
events:
  - {name: first, at: 1, remove_object: cube}
  - {name: second, when: {event_fired: firts}, set_battery: 10}
