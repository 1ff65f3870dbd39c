# expect: 7:12: a random range is a mapping with the single key 'uniform'; this one has other keys
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
objects:
  - name: cube
    mass: {uniform: [0.1, 0.5], choice: [0.2]}
