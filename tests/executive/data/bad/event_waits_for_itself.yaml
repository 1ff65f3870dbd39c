# expect: 8:40: event 'lonely' waits for itself: it can never fire
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
objects:
  - name: cube
events:
  - {name: lonely, when: {event_fired: lonely}, remove_object: cube}
