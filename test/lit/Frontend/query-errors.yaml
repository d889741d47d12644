# Errors in YAML queries are located in the query file.
# RUN: ilk-translate --import-kindsl %src/examples/branched/branched.kindsl --query %s --split-input-file --verify-diagnostics
# (The separators are YAML comments too.)

robot: branched
solvers:
  - name: f
    kind: sweeping
    outputs:
      # expected-error @+1 {{unknown key 'pose' in solver outputs; did you mean 'poses'?}}
      pose:
        - target: l_tool
          reference: fr_base

// -----
robot: branched
solvers:
  - name: ik
    kind: IK
    # expected-error @+1 {{IK level must be 'position' or 'velocity', not 'acceleration'}}
    level: acceleration
    cfgSpace: pose
    frames: {target: l_tool, reference: fr_base}

// -----
robot: branched
solvers:
  # expected-error @+2 {{solver kind must be 'sweeping', 'IK', 'ID', 'FD', 'gravity', 'bias', 'massMatrix' or 'com', not 'forward'}}
  - name: f
    kind: forward

// -----
robot: branched
solvers:
  - name: f
    kind: sweeping
    outputs:
      velocities:
        # expected-error @+1 {{velocity kind 'linear' is not supported; use 6D (angular and linear)}}
        - {target: l_tool, reference: fr_base, kind: linear, cframe: x}

// -----
robot: branched
solvers:
  - name: f
    kind: sweeping
    outputs:
      velocities:
        # expected-warning @+1 {{cframe '_unused_' is not a frame of robot 'branched'; using the coordinates of the target 'l_tool', as the original generator did}}
        - {target: l_tool, reference: fr_base, kind: 6D, cframe: _unused_}

// -----
robot: branched
solvers:
  - name: f
    kind: sweeping
    outputs:
      poses:
        # expected-error @+1 {{missing 'reference'}}
        - target: l_tool

// -----
robot: branched
solvers:
  - name: ik
    kind: IK
    level: position
    cfgSpace: pose
    frames: {target: l_tool, reference: fr_base}
    # expected-error @+1 {{IK method must be 'numeric' or 'analytic', not 'closed-form'}}
    method: closed-form

// -----
robot: branched
solvers:
  - name: f
  # expected-error @+1 {{invalid YAML: end of sequence not found}}
   kind: sweeping

// -----
# expected-error {{empty query: expected 'solvers:'}}
