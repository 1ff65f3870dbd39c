# expect: 8:39: event 'first' waits for 'second', 'second' for 'first': none of them can fire
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
objects:
  - name: cube
events:
  - {name: first, when: {event_fired: second}, remove_object: cube}
  - {name: second, when: {event_fired: first}, delay: 1, set_battery: 10}
