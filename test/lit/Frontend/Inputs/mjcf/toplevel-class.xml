<!-- The top-level default's class renames MuJoCo's main class; an unnamed
     body is body<id> unless a named body took that. -->
<mujoco model="toplevel">
  <default class="robot">
    <joint axis="1 0 0"/>
    <default class="wrist"><joint axis="0 1 0"/></default>
  </default>
  <worldbody>
    <body name="body2"><joint name="a"/></body>
    <body><joint name="b"/></body>
    <body childclass="robot"><joint name="c" class="wrist"/><joint name="d"/></body>
  </worldbody>
</mujoco>
