# Outputs listed Jacobians first, then velocities, then poses: ILK keeps this order.
robot: ur5
solvers:
  - name: fk1
    kind: sweeping
    outputs:
      jacs:          [{target: wrist_3, reference: base}]
      velocities:    [{target: wrist_1, reference: shoulder, kind: 6D, cframe: base}]
      poses:         [{target: wrist_3, reference: base}]
