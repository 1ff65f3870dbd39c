# A regression expectation of the other kind: the run must end "unachievable", naming the
# condition (with a wildcard).
robot:
  urdf: ../robots/tiny.urdf
objects:
  - name: cube
regions:
  - name: shelf
    min: [0, 0, 1]
    max: [1, 1, 2]
goals:
  - in_region(cube, shelf)
expect:
  outcome: unachievable
  unachievable_condition: "in_region(*, shelf)"
