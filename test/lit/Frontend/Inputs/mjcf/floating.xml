<mujoco model="floating">
  <worldbody>
    <body name="torso" pos="0 0 1">
      <freejoint name="root"/>
      <body name="leg">
        <joint name="hip" axis="0 1 0"/>
      </body>
    </body>
  </worldbody>
</mujoco>
