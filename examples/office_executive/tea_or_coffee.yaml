# Disjunctive and negated goals (the book's Remark 7.1; docs/scenario-format.md, goals): the
# person takes tea or coffee, and the kitchen door is to be left shut. The kitchen makes coffee
# only: PA-BT puts Fallback(served(tea), served(coffee)) in the tree, grows both alternatives,
# finds no way to make tea and serves the coffee; then it closes the door the robot opened on
# its way, a goal achieved by an action that deletes door_open(kitchen_door). The replanning
# baseline plans for the alternative it can reach, the coffee, and closes the door on its way
# back, before serving: a plan two seconds shorter than the tree's order.
name: office_tea_or_coffee
domain: {name: office, plugin: office_domain.so}
facts: [robot_at(office)]
goals:
  - any_of: [served(tea), served(coffee)]
  - not: door_open(kitchen_door)
limits: {max_sim_time: 60}
expect:
  outcome: goal_reached
  max_sim_time: 30
  facts:
    - never_started: Serve(tea)
    - completed: CloseDoor(kitchen_door)
    - action_order: [OpenDoor(kitchen_door), MakeCoffee(coffee), Serve(coffee), CloseDoor(kitchen_door)]
  replan:
    max_sim_time: 15
    facts:
      - never_started: Serve(tea)
      - action_order: [OpenDoor(kitchen_door), MakeCoffee(coffee), CloseDoor(kitchen_door), Serve(coffee)]
