# Random ranges for batch runs over seeds: six ranges, drawn in the order they are written.
seed: 7
robot:
  urdf: ../robots/tiny.urdf
  start: {x: {uniform: [-1, 1]}, y: 0}
objects:
  - name: cube
    position: [{uniform: [1.5, 2.5]}, 0, 0.05]
    mass: {uniform: [0.1, 0.5]}
    color: {choice: [red, green, blue]}
faults:
  - name: grasp_fails
    action_fails: {action: Pick, on_attempt: {uniform: [1, 3]}}
goals:
  - {choice: ["in_region(cube, left_zone)", "in_region(cube, right_zone)"]}
regions:
  - name: left_zone
    min: [-2, 1, 0]
    max: [-1, 2, 1]
  - name: right_zone
    min: [1, 1, 0]
    max: [2, 2, 1]
