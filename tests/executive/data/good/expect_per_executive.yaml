# An expect: block with overrides for the replanning baseline (docs/scenario-format.md, expect).
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
expect:
  outcome: unachievable
  unachievable_condition: battery_ok
  max_sim_time: 20
  facts:
    - never_started: "Pick(*)"
  replan:
    outcome: goal_reached
    facts:
      - started: "MoveTo(*)"
      - never_started: "Push(*)"
