# Joint limits of the UR5 (Universal Robots technical specification: every
# joint turns +-360 degrees at up to 180 degrees/s), for examples/ur5/ur5.kindsl.
# Radians and rad/s.
robot: ur5
limits:
  shoulder_pan:  { lower_pos: -6.283185307179586, upper_pos: 6.283185307179586, velocity: 3.141592653589793 }
  shoulder_lift: { lower_pos: -6.283185307179586, upper_pos: 6.283185307179586, velocity: 3.141592653589793 }
  elbow:         { lower_pos: -6.283185307179586, upper_pos: 6.283185307179586, velocity: 3.141592653589793 }
  wr1:           { lower_pos: -6.283185307179586, upper_pos: 6.283185307179586, velocity: 3.141592653589793 }
  wr2:           { lower_pos: -6.283185307179586, upper_pos: 6.283185307179586, velocity: 3.141592653589793 }
  wr3:           { lower_pos: -6.283185307179586, upper_pos: 6.283185307179586, velocity: 3.141592653589793 }
