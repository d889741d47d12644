<?xml version="1.0"?>
<!-- Link a, joint a, link j_a and joint j_a: every fallback name is taken. -->
<robot name="collide">
  <link name="base"/>
  <link name="a"/>
  <link name="j_a"/>
  <link name="tip"/>
  <joint name="a" type="continuous">
    <parent link="base"/><child link="a"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 0 1"/>
  </joint>
  <joint name="j_a" type="continuous">
    <parent link="a"/><child link="j_a"/>
    <origin xyz="0 0 0.2"/><axis xyz="0 1 0"/>
  </joint>
  <joint name="tip" type="fixed">
    <parent link="j_a"/><child link="tip"/>
    <origin xyz="0.3 0 0"/>
  </joint>
</robot>
