# Every solver of examples/quadruped with its floating trunk: the base's
# pose, twist and acceleration in, Jacobians of 6 + 3 and 3 columns, linear IK.
block_name: 'legs'
robot_name: 'quadruped'
solver_functions:
- function_name: 'feet'
- function_name: 'motion'
- function_name: 'body'
- function_name: 'leg_ik'
interface_type: 'unprotected'
bridge_library_name: 'liblegs.a'
