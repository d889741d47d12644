<mujoco>
  <body name="from_a"><joint/></body>
  <include file="Inputs/mjcf/include-b.xml"/>
</mujoco>
