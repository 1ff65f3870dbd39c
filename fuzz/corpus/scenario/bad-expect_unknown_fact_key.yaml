# expect: 7:7: unknown key 'haltd' in an expected fact (did you mean 'halted'?); allowed: halted, started, never_started, completed, event_fired, fault_fired, no_expansion_after, fallback_over, conflict_resolved, action_order
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
expect:
  facts:
    - haltd: "MoveTo(ball)"
