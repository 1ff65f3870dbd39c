<?xml version="1.0" encoding="UTF-8"?>
<!-- The paper's hand-written safety subtree: keep the battery ok, or go and recharge. -->
<root BTCPP_format="4" main_tree_to_execute="safety">
  <BehaviorTree ID="safety">
    <ReactiveFallback name="battery safe">
      <battery_ok name="battery ok"/>
      <ReactiveSequence name="recharge">
        <robot_at name="at the charger" place="charger"/>
        <Recharge/>
      </ReactiveSequence>
    </ReactiveFallback>
  </BehaviorTree>
</root>
