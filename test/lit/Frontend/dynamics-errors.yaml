# Errors in YAML dynamics solvers are located in the query file.
# RUN: ilk-translate --import-kindsl %src/examples/branched/branched.kindsl --query %s --split-input-file --verify-diagnostics

robot: branched
solvers:
  - name: tau
    kind: ID
    # Gravity is a list of three numbers.
    # expected-error @+1 {{'gravity' must be a list of three numbers [gx, gy, gz] (m/s^2, base link coordinates)}}
    gravity: [0, -9.81]

// -----
robot: branched
solvers:
  - name: tau
    kind: bias
    # expected-error @+1 {{'gravity' needs finite numbers of at most 1e12 in magnitude}}
    gravity: [0, 0, down]

// -----
robot: branched
solvers:
  - name: tau
    kind: massMatrix
    # Dynamics solvers take no frames.
    # expected-error @+1 {{unknown key 'frames' in a dynamics solver}}
    frames: {target: l_tool, reference: fr_base}
