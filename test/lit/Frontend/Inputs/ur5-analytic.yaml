robot: ur5
solvers:
  - name: ik
    kind: IK
    level: position
    cfgSpace: pose
    frames: {target: fr_wrist_3, reference: fr_base}
    method: analytic
