name: grasp_failure
description: >
  A failed grasp. Holding the bottle has two alternatives, a top-down grasp (Pick) and a side
  grasp (PickSide). The first grasp attempt fails (an injected fault); the fallback moves on to
  the side grasp, which succeeds, without any re-planning.
seed: 13

robot:
  urdf: robots/single_arm.urdf
  start: {x: -2.0, y: 0.0, theta: 0.0}
  arm_start: {arm: [0.0, -1.2, 2.4, 0.3]}

floor: {min: [-4, -3], max: [4, 3]}

objects:
  - {name: bottle, shape: cylinder, radius: 0.025, length: 0.2, position: [{uniform: [-1.2, -0.8]}, {uniform: [0.1, 0.5]}, 0.1], color: blue}

regions:
  - {name: shelf_zone, min: [1.5, -0.3, 0.0], max: [2.1, 0.3, 0.3]}

faults:
  - name: first_grasp_fails
    action_fails: {action: Pick, on_attempt: 1}

goals:
  - in_region(bottle, shelf_zone)

limits: {max_sim_time: 90}

expect:
  outcome: goal_reached
  max_sim_time: 70
  facts:
    - fault_fired: first_grasp_fails
    - fallback_over: [Pick, PickSide]
    - completed: "PickSide(arm, bottle)"
