# expect: 6:5: event 'e' does nothing: give one of move_object, teleport_object, take_held_object, add_object, remove_object, start_mover, stop_mover, set_battery
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
events:
  - name: e
    at: 2
