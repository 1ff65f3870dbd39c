# expect: 7:27: no_expansion_after: unknown event or fault 'nothing'
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
expect:
  facts:
    - no_expansion_after: nothing
