<!-- The wrist of features.xml, included into its forearm. -->
<mujoco>
  <body name="wrist" pos="0 0 0.3" quat="0 0 1 1">
    <joint name="wrist_roll" axis="0 0 -1"/>
    <joint name="wrist_pitch" class="pitch" pos="0 0 0.02"/>
    <geom/>
    <site name="tcp" class="tool" quat="0.9 0.1 0.2 0.3"/>
    <site name="tcp_default" class="tool"/>
    <body pos="0 0.1 0">
      <joint type="slide" axis="1 0 0" range="-0.05 0.05"/>
      <geom/>
    </body>
  </body>
</mujoco>
