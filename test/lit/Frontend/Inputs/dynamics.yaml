robot: ur5
solvers:
  - name: tau
    kind: ID
  - name: fwd
    kind: FD
    gravity: [0, 0, -1.62]
