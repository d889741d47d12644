<?xml version="1.0"?>
<!-- Axes whose squared norm overflows or underflows a double. -->
<robot name="axes">
  <link name="base"/>
  <link name="a"/>
  <link name="b"/>
  <joint name="huge" type="continuous">
    <parent link="base"/><child link="a"/>
    <axis xyz="1e200 1e200 0"/>
  </joint>
  <joint name="tiny" type="continuous">
    <parent link="a"/><child link="b"/>
    <axis xyz="1e-160 -1e-160 0"/>
  </joint>
</robot>
