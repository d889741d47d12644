<!-- Included paths are relative to the main file's folder, as in MuJoCo. -->
<mujoco>
  <body name="from_b"><joint/></body>
  <!-- expected-error @+1 {{is included twice (MuJoCo includes a file once)}} -->
  <include file="Inputs/mjcf/include-a.xml"/>
</mujoco>
