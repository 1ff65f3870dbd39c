# expect: 7:26: conflict_resolved: only 'true' can be expected (leave the fact out otherwise)
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
expect:
  facts:
    - conflict_resolved: false
