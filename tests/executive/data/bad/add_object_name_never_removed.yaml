# expect: 9:17: add_object: an object named 'cube' is in the world and no event removes it: give the new object another name, or remove 'cube' first with a remove_object event
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
objects:
  - name: cube
events:
  - name: another_cube
    add_object: {name: cube, position: [1, 0, 0.05]}
    at: 2
