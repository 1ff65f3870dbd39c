<?xml version="1.0"?>
<!-- The smallest robot the scenario tests need: a base and two one-link arms. The loader only
     checks that the file exists; the tests' arm_names callback names the arms "left" and
     "right" for any file that holds a <robot> element. -->
<robot name="tiny">
  <link name="base"/>
  <link name="left_link"/>
  <link name="right_link"/>
  <joint name="left_joint" type="revolute">
    <parent link="base"/>
    <child link="left_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.57" upper="1.57" effort="10" velocity="1"/>
  </joint>
  <joint name="right_joint" type="revolute">
    <parent link="base"/>
    <child link="right_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.57" upper="1.57" effort="10" velocity="1"/>
  </joint>
</robot>
