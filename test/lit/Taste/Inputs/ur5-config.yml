# The seed's sample config.yml (reference §7.4) extended to every solver of
# examples/ur5/ur5.dtdsl.
block_name: 'kinsolver'
robot_name: 'ur5'
solver_filename: 'ur5'
solver_functions:
- function_name: 'fk1'
- function_name: 'fk2'
- function_name: 'ik1'
- function_name: 'ik2'
output_directory: '/tmp/kin-gen/taste/'
interface_type: 'nonsporadic'
solver_library_name: 'libur5kingen.so'
solver_library_location: '/usr/local/lib/'
bridge_library_name: 'libkinsolverbridge.a'
model_constants: |
      // initialize model constants
