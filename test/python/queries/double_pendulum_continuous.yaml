# YAML: the robot's name (2dof_planar) is not a KinDSL identifier.
robot: 2dof_planar
solvers:
  - name: fk
    kind: sweeping
    outputs:
      poses:         [{target: link2, reference: base_link}]
      jacs:          [{target: link2, reference: base_link}]
      velocities:    [{target: link2, reference: base_link, cframe: base_link}]
      accelerations: [{target: link2, reference: base_link, cframe: base_link}]
