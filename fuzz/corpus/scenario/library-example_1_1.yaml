name: example_1_1
description: >
  The thesis' Example 1.1: pick up the ball and place it into the bin. On the way to the bin
  someone takes the ball out of the gripper and throws it in front of the robot. The subtree
  approaching the bin is halted (its precondition, holding the ball, no longer holds) and the
  robot approaches the ball again, picks it up and finishes, without any new expansion: every
  subtree it needs is already in the tree.
seed: 11

robot:
  urdf: robots/single_arm.urdf
  start: {x: -2.5, y: 0.0, theta: 0.0}
  arm_start: {arm: [0.0, -1.2, 2.4, 0.3]}

floor: {min: [-4, -3], max: [4, 3]}

objects:
  - {name: ball, shape: sphere, radius: 0.03, position: [{uniform: [-1.7, -1.3]}, {uniform: [0.3, 0.7]}, 0.03], mass: 0.1, color: orange}

regions:
  - {name: bin, min: [2.2, -0.3, 0.0], max: [2.8, 0.3, 0.3]}

events:
  - name: ball_taken_and_thrown
    when: {holding: ball}
    delay: {uniform: [3.0, 5.0]}
    take_held_object: {object: ball, position: [{uniform: [0.2, 0.6]}, {uniform: [-0.7, -0.3]}, 0.3], velocity: [{uniform: [0.2, 0.4]}, 0.0, 0.0]}

goals:
  - in_region(ball, bin)

limits: {max_sim_time: 90}

expect:
  outcome: goal_reached
  max_sim_time: 70
  facts:
    - event_fired: ball_taken_and_thrown
    - halted: "MoveTo(arm, bin#*)"
    - no_expansion_after: ball_taken_and_thrown
    - action_order: ["Pick*(arm, ball)", "Pick*(arm, ball)", "Place(arm, ball, bin#*)"]
