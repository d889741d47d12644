<!-- A made-up arm that uses the MJCF features ILK reads: degrees (the
     default unit), a custom eulerseq, every orientation attribute, default
     classes with inheritance and childclass, several joints in one body with
     anchors, slide joints, sites and an <include>d sub-tree. Checked against
     MuJoCo itself by unittests/MjcfMujocoTest.cpp. -->
<mujoco model="features">
  <compiler eulerseq="zXy" autolimits="true"/>
  <default>
    <joint axis="0 0 1" range="-170 170"/>
    <geom type="sphere" size="0.02"/>
    <site size="0.01"/>
    <default class="pitch">
      <joint axis="0 1 0"/>
      <default class="pitch_wide">
        <joint range="-200 200"/>
      </default>
    </default>
    <default class="free_roll">
      <joint axis="1 1 0" limited="false"/>
    </default>
    <default class="tool">
      <site pos="0 0 0.05" euler="0 90 0"/>
    </default>
  </default>
  <worldbody>
    <site name="world_marker" pos="0.1 0.2 0.3" zaxis="1 1 1"/>
    <body name="base" pos="0 0 0.1" quat="1 0 0 1">
      <geom/>
      <body name="shoulder" pos="0 0 0.3" euler="10 -20 30">
        <joint name="pan"/>
        <geom/>
        <body name="upper_arm" pos="0.05 0 0.1" axisangle="1 2 3 40" childclass="pitch">
          <joint name="lift" pos="0 0 -0.05"/>
          <joint name="twist" class="free_roll" pos="0.02 0 0"/>
          <geom/>
          <body name="forearm" pos="0 0 0.4" xyaxes="0 1 0 -1 0.2 0">
            <joint name="elbow" class="pitch_wide" pos="0.01 0.02 0.03"/>
            <joint name="extend" type="slide" axis="0 0 2" range="0 0.2"/>
            <geom/>
            <include file="features-wrist.xml"/>
          </body>
        </body>
      </body>
    </body>
    <body name="camera_mount" pos="0.5 0 1" euler="90 0 0">
      <joint name="camera_pan" axis="0 1 0" limited="true" range="-90 90"/>
      <geom/>
      <site name="camera" class="tool"/>
      <body name="slider" pos="0.1 0 0">
        <!-- A slide without limits (the main class gives joints a range). -->
        <joint name="slide_free" type="slide" axis="0 1 1" limited="false"/>
        <geom/>
      </body>
    </body>
  </worldbody>
</mujoco>
