<mujoco>
  <!-- expected-error @+1 {{attribute 'axis' of <joint> needs 3 numbers, found '1 0'}} -->
  <body name="b"><joint axis="1 0"/></body>
</mujoco>
