<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveSequence name="goals">
      <ReactiveFallback name="ball">
        <BallFound name="Ball Found"/>
        <FindBall name="Find Ball"/>
      </ReactiveFallback>
      <Parallel name="watch" success_count="2" failure_count="2">
        <Safe name="Safe"/>
        <Lit name="Lit"/>
        <Quietx name="Quiet &lt;&amp;&gt; &quot;x&quot;"/>
      </Parallel>
      <Fallback name="try both">
        <A name="A"/>
        <B name="B"/>
      </Fallback>
      <Sequence name="decorated">
        <Inverter name="not">
          <BatteryLow name="Battery Low"/>
        </Inverter>
        <ForceSuccess name="optional">
          <DoorOpen name="Door Open"/>
        </ForceSuccess>
        <MaxTries name="tries" max_failures="3">
          <Grasped name="Grasped"/>
        </MaxTries>
        <Timeout name="limit" msec="2500">
          <Arrived name="Arrived"/>
        </Timeout>
        <Repeat name="thrice" num_cycles="3">
          <Beeped name="Beeped"/>
        </Repeat>
        <ForceFailure name="never">
          <Unused name="Unused"/>
        </ForceFailure>
      </Sequence>
      <ReactiveFallback name="holding(cube)">
        <holding name="holding(cube)" object="cube"/>
        <Fallback name="holding(cube) alternatives">
          <ReactiveSequence name="Pick(cube)">
            <near name="near(cube)" object="cube"/>
            <hand_empty name="hand_empty"/>
            <Pick name="Pick(cube)" object="cube"/>
          </ReactiveSequence>
          <ReactiveSequence name="Scoop(cube)">
            <Scoop name="Scoop(cube)"/>
          </ReactiveSequence>
        </Fallback>
      </ReactiveFallback>
    </ReactiveSequence>
  </BehaviorTree>
  <TreeNodesModel>
    <Condition ID="A"/>
    <Condition ID="Arrived"/>
    <Condition ID="B"/>
    <Condition ID="BallFound"/>
    <Condition ID="BatteryLow"/>
    <Condition ID="Beeped"/>
    <Condition ID="DoorOpen"/>
    <Action ID="FindBall"/>
    <Condition ID="Grasped"/>
    <Condition ID="Lit"/>
    <Decorator ID="MaxTries">
      <input_port name="max_failures" type="unsigned int">failures of the child after which it fails without ticking it</input_port>
    </Decorator>
    <Action ID="Pick">
      <input_port name="object" type="std::string">object</input_port>
    </Action>
    <Condition ID="Quietx"/>
    <Condition ID="Safe"/>
    <Action ID="Scoop"/>
    <Condition ID="Unused"/>
    <Condition ID="hand_empty"/>
    <Condition ID="holding">
      <input_port name="object" type="std::string">object</input_port>
    </Condition>
    <Condition ID="near">
      <input_port name="object" type="std::string">object</input_port>
    </Condition>
  </TreeNodesModel>
</root>
