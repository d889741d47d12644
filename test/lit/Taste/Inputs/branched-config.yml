# Every solver of examples/branched: twists, accelerations (joint
# velocities and accelerations in), a Jacobian in a third frame, pose IK.
block_name: 'arms'
robot_name: 'branched'
solver_functions:
- function_name: 'hands'
- function_name: 'reach'
interface_type: 'protected'
