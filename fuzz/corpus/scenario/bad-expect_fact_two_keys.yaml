# expect: 7:23: an expected fact has one key; write 'completed' as its own list item
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
expect:
  facts:
    - {started: Pick, completed: Pick}
