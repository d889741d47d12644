#!/usr/bin/env python3
"""Mutation campaign over ILK's translation chains.

Mutates seed models and modules (numbers, names, axes, lines, bytes) and runs
each mutant through up to four chains (--chains, default all), checking what
must hold for any input:

  models:  KinDSL -> ILK, KinDSL -> URDF -> KinDSL; the pose of the default
           query's frames must agree (1e-9) across the three models at random
           joint positions (matched by joint name);
  modules: ILK -> verify -> ilk-run --check-pipeline=O2 -> --emit-eigen, and
           every --compile-every'th package compiled with -fsyntax-only;
  dconv:   dproto models and ASN.1 modules (test/lit/DConv/Inputs/*.dproto,
           test/lit/Taste/Inputs/project-asn, ../shared/data/dconv/*/{dproto,
           asn}, ../shared/data/taste, and the ilk-taste.dproto models that
           ilkc --taste writes for the examples) mutated as above and with
           consistent renames of dprotos, algebraics, elements, ASN.1 types
           and fields to C keywords and to the names the generator writes
           (src, dst, conv_X_to_Y, tmp1_x, asn1Scc...), conversions with
           hostile function names, INTEGER for REAL, sizes, DDR kinds and
           ASN.1 types whose C names clash with nested ones; each mutant
           goes through ilk-dconv --check, --list, --emit-dataview and
           --from A --to B for pairs of its dprotos (those --list names and
           random ones; sometimes --lang c++ or --statements); every
           --c-compile-every'th C99 conversion (and data view) that
           ilk-dconv writes is compiled with gcc -std=c99 -fsyntax-only -Wall
           -Wextra -pedantic -Werror against the data view --emit-dataview
           writes from the same ASN.1 and ILK's runtime/c99 headers;
  taste:   the TASTE configs (test/lit/Taste/Inputs/*.yml, ../shared/data/
           taste/config.yml) mutated as above and in their keys, values,
           block names (C keywords, and names that make the block's
           identifiers those of the package, its runtime or its data view),
           extra documents, deep nesting, anchors and aliases; ilkc MODEL
           QUERY --target c99 --taste CONFIG -o WORK/t/tN for the config's
           robot among examples/ (else the UR5), every --taste-asn1-every'th
           mutant also with --taste-asn1 on a mutated copy of test/lit/Taste/
           Inputs/project-asn; every --c-compile-every'th generated block's
           bridge and user-code skeleton compiled as above with -I for the
           package, taste/ and taste/dataview (the block's Makefile's). A
           bridge that only fails in the config's model_constants (C pasted
           as written) is counted, not a finding.

Every tool must end within the time limit, exit 0 or 1, and give errors that
name a location or the tool; "this is a bug in ILK" is a finding. For dconv
and taste also: an exit 1 says why, writes no output, and no run changes a
byte of its input files; generated C that does not compile is a finding, and
so are two runs on the same inputs that give different bytes (checked on the
compiled ones). Findings go to WORK/findings/ with the command that failed
(dconv and taste: with the mutant's files in WORK/findings/NAME/), and a
summary by kind to WORK/findings/summary.txt.

  scripts/mutate.py [--bin build/release/bin] [--work build/mutate]
                    [--count 1000] [--seed 1] [--compile-every 25]
                    [--chains models,modules,dconv,taste]
                    [--dconv-count N] [--taste-count N]
                    [--c-compile-every 1] [--c-flags FLAGS] [--taste-asn1-every 4]
                    [--keep] [--log]
"""
import argparse
import glob
import hashlib
import os
import random
import re
import shutil
import subprocess
import sys

try:
    import yaml
except ImportError:  # the model_constants check is then skipped
    yaml = None

LOCATED = re.compile(r'^(\S.*?:\d+:\d+: |[\w-]+: )(error|warning|note): ')
CARET = re.compile(r'^\s*\^[~^ ]*$')
TRICKY_NAMES = ['a??/', 'b??=', 'x: y', 'q #c', 'sin_q', 'dofs_count',
                'joint_state', 'ik_J', 'class', 'mc', 'n' * 300, 'fr_x',
                'j_a', 'a', '-', 'l2']
TRICKY_NUMBERS = ['0', '-0', '0.0', '1e308', '-1e308', '1e-320', '1e400',
                  '1e12', '1e13', '3.141592653589793', 'PI', '-PI/2.0',
                  '1e-5', '0.99999999999', '1', '-1', '2']
ALL_CHAINS = ('models', 'modules', 'dconv', 'taste')

C_KEYWORDS = ['auto', 'break', 'case', 'char', 'const', 'continue', 'default',
              'do', 'double', 'else', 'enum', 'extern', 'float', 'for', 'goto',
              'if', 'inline', 'int', 'long', 'register', 'restrict', 'return',
              'short', 'signed', 'sizeof', 'static', 'struct', 'switch',
              'typedef', 'union', 'unsigned', 'void', 'volatile', 'while',
              '_Bool', '_Complex', '_Alignas', '_Atomic', '_Generic',
              '_Noreturn', '_Static_assert', '_Thread_local', 'bool', 'true',
              'false', 'class', 'namespace', 'new', 'delete', 'template',
              'this', 'operator', 'typename', 'virtual', 'nullptr', 'and',
              'not', 'asm', 'alignof', 'private', 'friend']
C_NAMES = ['main', 'NULL', 'errno', 'stdin', 'printf', 'memcpy', 'sqrt', 'sin',
           'abs', 'exit', 'assert', 'EOF', 'NAN', 'INFINITY', 'size_t',
           'int32_t', 'uint8_t', 'M_PI', '__func__', '__LINE__', '_X', '__x',
           'offsetof', 'signal', 'time']
DCONV_GENERATED = ['src', 'dst', 'conv_QUAT_to_ROT', 'conv_a_to_b', 'conv_',
                   'tmp1_x', 'tmp1_QUAT', 'tmp2_ROT', 'tmp0_', 'std1_in',
                   'std2_out', 'std_in', 'n2', 'rc', 'i', 'ilk_dconv_quat2rot',
                   'ilk_dconv_rot2quat', 'ilk_rot_t', 'ilk_pose_t',
                   'ilk_vec3_t', 'asn1SccT_Double', 'asn1SccBase_Pose',
                   'asn1SccWrappers_Vector3d', 'asn1SccSint', 'asn1SccUint',
                   'asn1Real', 'flag', 'byte', 'arr', 'nCount', 'exist', 'data',
                   'kind', 'u', 'quat2rot', 'rot2quat', 'rpy2rot', 'rot2rpy',
                   'a-b', 'a--b', 'x-', 'n' * 300, 'Q', 'A1']
DPROTO_WORDS = ['ASN1', 'Eigen', 'c99', 'ilk', 'ROS', 'SMDSD', 'Scalar',
                'Vector', 'Matrix', 'semantic', 'coord', 'algebraic', 'ddr',
                'dr', 'composes', 'usingddr', 'mid', 'alias', 'conversion',
                'dproto', 'geometry', 'units', 'view', 'load', 'fproto',
                'Position', 'Orientation', 'Pose', 'cartesian', 'quaternion',
                'rot_matrix', 'rpy', 'homogeneous_transformation', 'x', 'y',
                'z', 'w', 're', 'im', 'roll', 'pitch', 'yaw']
ASN_WORDS = ['REAL', 'INTEGER', 'BOOLEAN', 'SEQUENCE', 'OF', 'SIZE', 'CHOICE',
             'ENUMERATED', 'OPTIONAL', 'OCTET', 'STRING', 'DEFINITIONS',
             'BEGIN', 'END', 'IMPORTS', 'EXPORTS', 'FROM', 'SET', 'DEFAULT',
             'MIN', 'MAX', 'T-Double', 'T-Int32', 'T-UInt32', 'Base-Types',
             'Wrappers-Vector3d', 'Wrappers-Quaterniond', 'Base-Pose', 'Int',
             'Struct', 'A-B']
DCONV_NUMBERS = ['0', '1', '2', '3', '4', '6', '9', '-1', '65536', '65537',
                 '4294967296', '99999999999999999999', '1e308', '0x10', '00']
# Structured rewrites: (pattern, replacements); one match is replaced.
DPROTO_REWRITES = [
    (r'\b(double|float)\s*\[\d+\](\s*\[\d+\])?',
     ['double[4]', 'float[4]', 'double[3][3]', 'double[9]', 'double[0]',
      'double[1]', 'double[65537]', 'int[4]', 'char[9]', 'long double[4]',
      'double[3][3][3]', 'double[]', 'double[4294967297]', 'double[-1]',
      'float[3][3]', 'double[6][6]', 'double[36]']),
    (r'\bilk\s*\{[^}]*\}',
     ['ilk{pose}', 'ilk{rot}', 'ilk{vec3}', 'ilk{twist}', 'ilk{ilk_pose_t}',
      'ilk{pose_t}', 'ilk{quat}', 'ilk{ilk_twist_t}', 'ilk{}']),
    (r'\bMatrix\s*\{[^}]*\}',
     ['Matrix{%s,%s}' % (a, b) for a in ('0', '1', '3', '4', '6', '256')
      for b in ('1', '3', '4', '6', '65537')]),
    (r'\bVector\s*\{[^}]*\}',
     ['Vector{%s}' % n for n in ('0', '1', '3', '4', '6', '9', '36', '65536',
                                 '65537', '-1', '1e3', 'x')]),
    (r'\bScalar\s*\{[^}]*\}',
     ['Scalar{x,y,z}', 'Scalar{x,x,z}', 'Scalar{w,x,y,z}', 'Scalar{int,y,z}',
      'Scalar{}', 'Scalar{roll,pitch,yaw}', 'Scalar{x,y,z,w,v}',
      'Scalar{x,y,z,w}', 'Scalar{sizeof,x,y,z}', 'Scalar{0,1,2}']),
    (r'\bASN1\s*\{[^}]*\}',
     ['ASN1{Base-Types.Base-Pose}', 'ASN1{Wrappers-Vector3d}', 'ASN1{X.Y}',
      'ASN1{TASTE-BasicTypes.T-Int32}', 'ASN1{TASTE-ExtendedTypes.T-Double}',
      'ASN1{ILK-Types.ILK-Jacobian}', 'ASN1{ILK-Types.ILK-JointVector}',
      'ASN1{Base-Types.Base-Time}', 'ASN1{Base-Types.Wrappers-Quaterniond}',
      'ASN1{Base-Types.Wrappers-Quaterniond.im}', 'ASN1{}', 'ASN1{.}']),
    (r'\bEigen\s*\{[^}]*\}',
     ['Eigen{Matrix<3,3>}', 'Eigen{Vector4d}', 'Eigen{Matrix<float,3,1>}',
      'Eigen{Matrix<0,0>}', 'Eigen{Matrix<-1,3>}', 'Eigen{Quaterniond}',
      'Eigen{Eigen::Matrix4f}']),
    (r'\b(quat2rot|rot2quat|rpy2rot|rot2rpy)\b',
     ['quat2rot', 'rot2quat', 'rpy2rot', 'rot2rpy', 'my_conv', 'int', 'src',
      'conv_a_to_b', 'tmp1_x', 'std2_in', 'ilk_dconv_quat2rot', 'main']),
    (r'\bcoord\s*=\s*\w+',
     ['coord = %s' % c for c in ('quaternion', 'rot_matrix', 'rpy',
                                 'cartesian', 'homogeneous_transformation',
                                 'int', 'spatial', 'joint')]),
    (r'\bsemantic\s*=\s*\w+',
     ['semantic = %s' % c for c in ('Position', 'Orientation', 'Pose', 'Twist',
                                    'Joints', 'int', 'PairPose')]),
    (r'\b(im|position|orientation|data)\.\d+',
     ['im.0', 'im.2', 'im.3', 'im', 'im.0.0', 're.0', 'position.data.arr',
      'position.3', 'orientation.im.9', 'data.0', 'im.-1', 'im.65536']),
    (r'\{\d+,\s*\d+\}',
     ['{0,0}', '{3,3}', '{2,1}', '{0}', '{0,0,0}', '{9,0}', '{65536,0}']),
    (r'\busingddr\s*=\s*\{[^}]*\}',
     ['usingddr = { mid = "%s" }' % m for m in (
         'T', 'struct T', 'ns::T', 'int', 'struct int', 'src', 'a b', '',
         'struct', 'asn1SccBase_Pose', 'ilk_pose_t', 'std::vector<int>')]),
]
ASN_REWRITES = [
    (r'\bREAL\b(\s*\([^)]*\))?',
     ['INTEGER', 'BOOLEAN', 'INTEGER (0 .. 255)', 'T-Int32', 'REAL',
      'OCTET STRING (SIZE(8))', 'ENUMERATED { a, b }',
      'SEQUENCE { a REAL }', 'CHOICE { a REAL, b INTEGER }', 'NULL',
      'REAL (0 .. 1)', 'REAL (1e400 .. -1e400)']),
    (r'\bINTEGER\b(\s*\([^)]*\))?',
     ['REAL', 'BOOLEAN', 'INTEGER (-9223372036854775809 .. 1)',
      'INTEGER (5 .. 1)', 'INTEGER (0 .. 4294967295)', 'SEQUENCE { a INTEGER }',
      'OCTET STRING (SIZE(4))', 'CHOICE { a INTEGER }', 'ENUMERATED { a, b }',
      'SEQUENCE (SIZE(2)) OF INTEGER', 'INTEGER (0 .. 1)']),
    # Any type assignment's type (the basic types the bridge uses, too).
    (r'(?m)^([ \t]*[A-Z][\w-]*[ \t]*::=)[^\n]*$',
     [r'\1 SEQUENCE { a INTEGER }', r'\1 REAL', r'\1 INTEGER', r'\1 BOOLEAN',
      r'\1 ENUMERATED { a, b }', r'\1 OCTET STRING (SIZE(4))',
      r'\1 SEQUENCE (SIZE(2)) OF REAL', r'\1 CHOICE { a INTEGER }',
      r'\1 SEQUENCE (SIZE(1 .. 3)) OF REAL', r'\1 SEQUENCE { data SEQUENCE '
      r'(SIZE(1 .. 3)) OF REAL }', r'\1 SEQUENCE { }', r'\1 NULL']),
    (r'\bT-Double\b',
     ['T-Int32', 'T-Boolean', 'REAL', 'INTEGER', 'T-UInt32', 'T-Double',
      'T-Undefined']),
    (r'\bSIZE\s*\([^)]*\)',
     ['SIZE(3)', 'SIZE(1 .. 3)', 'SIZE(0)', 'SIZE(0 .. 0)', 'SIZE(1 .. 70000)',
      'SIZE(3 .. 1)', 'SIZE(4294967296)', 'SIZE(1 .. ilk-max-joints)',
      'SIZE(n)', 'SIZE(-1)', 'SIZE(2 .. 3)', 'SIZE(1 .. 100000000)',
      'SIZE(2)']),
    (r'(\n[ \t]+[a-z][\w-]*[ \t]+[A-Za-z][\w-]*)([ \t]*,)',
     [r'\1 OPTIONAL\2', r'\1 DEFAULT 0\2', r'\1\2 int REAL,',
      r'\1\2 exist REAL,', r'\1\2 struct REAL,']),
    (r'\bSEQUENCE\b(?!\s*(\(|OF))',
     ['CHOICE', 'SET', 'SEQUENCE']),
]
YAML_KEYS = ['block_name', 'robot_name', 'solver_filename', 'solver_functions',
             'function_name', 'interface_type', 'bridge_library_name',
             'model_constants', 'output_directory', 'solver_library_name',
             'solver_library_location', 'block_nam', 'Block_name', 'x',
             'functions', '"block_name"', "'robot_name'", '? block_name']
YAML_VALUES = ["''", '""', '~', 'null', 'true', 'yes', 'no', '0x10', '1e3',
               '[a, b]', '{a: b}', '[]', '{}', '!!binary aGVsbG8=', '!!int 3',
               '!!str fk1', '!custom x', '&a x', '*a', '"\\0"', '"\\x00"',
               '"\\u00e9t\\u00e9"', '\u00e9t\u00e9', '"a\\nb"', "'a''b'",
               '"a\\tb"', '|\n  int x;', '>\n  folded', 'fk1 # c', "'fk1 '",
               'FK1', 'fk1', 'fk2', 'ik1', 'ik2', 'nonsporadic', 'protected',
               'unprotected', 'sporadic', 'cyclic', 'libx.a', 'lib.a',
               'lib$(X).a', 'lib x.a', 'libint.a', "'lib../a.a'", 'libur5.a',
               'libkinsolverbridge.so', 'ur5', 'UR5', 'kinsolver',
               "'/etc/passwd'", "'../../x'", "'%s'" % ('n' * 5000)]
ASN_TYPE_NAMES = ['Int', 'Struct', 'Sizeof', 'Src', 'Dst', 'Sint', 'Uint',
                  'Flag', 'Byte', 'Real', 'Int-', 'A--B', 'T-Double',
                  'Base-Pose-position', 'Wrappers-Vector3d-data',
                  'Wrappers-Quaterniond-im', 'ILK-JointVector-elem', 'Base-Pose',
                  'Conv-A-to-B', 'Tmp1-x', 'N' * 300, 'ILK-Types', 'TASTE-BasicTypes']
ASN_FIELD_NAMES = ['int', 'struct', 'sizeof', 'src', 'dst', 'exist', 'kind', 'u',
                   'arr', 'nCount', 'data', 're', 'im', 'position', 'orientation',
                   'flag', 'byte', 'asn1Real', 'class', 'new', 'x-y', 'a--b',
                   'angular', 'linear', 'status', 'n' * 300]
ASN_SNIPPETS = [
    'S-X ::= SEQUENCE { exist REAL, f REAL OPTIONAL }\n',
    'E-X ::= ENUMERATED { int, struct, red }\nE-Y ::= ENUMERATED { red, green }\n',
    'C-X ::= CHOICE { int REAL, kind INTEGER, u BOOLEAN }\n',
    'C-Y ::= CHOICE { a REAL }\nC-Y-selection ::= INTEGER\nC-Y-NONE ::= REAL\n',
    'S-Y ::= SEQUENCE { nCount INTEGER, arr REAL }\n',
    'L-X ::= SEQUENCE (SIZE(1..3)) OF SEQUENCE (SIZE(2)) OF REAL\n',
    'L-Y ::= SEQUENCE (SIZE(1..3)) OF SEQUENCE { a REAL, b SEQUENCE (SIZE(2)) OF REAL }\n'
    'L-Y-elem ::= REAL\nL-Y-elem-b ::= REAL\n',
    'O-X ::= OCTET STRING (SIZE(1..4))\nO-Y ::= OCTET STRING (SIZE(0))\n',
    'n-x INTEGER ::= 3\nV-X ::= SEQUENCE (SIZE(1..n-x)) OF REAL\n',
    'n-y INTEGER ::= -1\nV-Y ::= SEQUENCE (SIZE(n-y)) OF REAL\n',
    'P-X{INTEGER: m} ::= SEQUENCE (SIZE(1..m)) OF REAL\nQ-X ::= P-X{4}\n',
    'R-X ::= R-X\n', 'R-Y ::= SEQUENCE { a R-Y }\n',
    'R-Z ::= SEQUENCE { a SEQUENCE (SIZE(1..2)) OF R-Z }\n',
    'B-X ::= BOOLEAN\nB-Y ::= SEQUENCE { b B-X, e ENUMERATED { b-x, b-y } }\n',
    'M-X ::= SEQUENCE { a REAL, a REAL }\n',
    'D-X ::= SEQUENCE { x REAL (0 .. 1) DEFAULT 0.5 }\n',
    'I-X ::= INTEGER (-9223372036854775808 .. 9223372036854775807)\n',
    'I-Y ::= INTEGER (0 .. 18446744073709551615)\n',
    'F-X ::= REAL (-1.7976931348623157E308 .. 1.7976931348623157E308)\n',
    'E-Z ::= ENUMERATED { a(1), b(1) }\n',
    'E-W ::= ENUMERATED { asn1SccX, main, NULL }\n']
MODEL_CONSTANTS = ['// nothing', '/* */', '*/', '}', '#if 0', '#endif',
                   '\\', '??/', '"', "'", '#include "kinsolver-bridge.h"',
                   ';', 'int x = 0; (void)x;', '/* unterminated']


def sha(path):
    with open(path, 'rb') as f:
        return hashlib.sha256(f.read()).hexdigest()


def files_under(paths):
    out = []
    for p in paths:
        if os.path.isdir(p):
            for root, _, names in os.walk(p):
                out += [os.path.join(root, n) for n in sorted(names)]
        elif os.path.exists(p):
            out.append(p)
    return out


def dproto_blocks(text):
    """(name, start, end) of every `dproto NAME ... { ... }` block."""
    out = []
    for m in re.finditer(r'(?m)^\s*dproto\s+([A-Za-z_][\w-]*)', text):
        i = text.find('{', m.end())
        if i < 0:
            continue
        depth = 0
        for j in range(i, len(text)):
            if text[j] == '{':
                depth += 1
            elif text[j] == '}':
                depth -= 1
                if depth == 0:
                    out.append((m.group(1), m.start(), j + 1))
                    break
    return out


class Campaign:
    def __init__(self, args):
        self.args = args
        self.bin = os.path.abspath(args.bin)
        self.work = os.path.abspath(args.work)
        self.rng = random.Random(args.seed)
        self.chain = 'models'
        self.counts = {
            'models': {'mutants': 0, 'accepted': 0, 'rejected': 0,
                       'compared': 0, 'findings': 0},
            'modules': {'mutants': 0, 'accepted': 0, 'rejected': 0,
                        'pipeline_checked': 0, 'compiled': 0, 'findings': 0},
            'dconv': {'mutants': 0, 'accepted': 0, 'rejected': 0, 'runs': 0,
                      'conversions': 0, 'converted': 0, 'refused': 0,
                      'dataviews': 0, 'dataviews_compiled': 0, 'compiled': 0,
                      'compile_skipped': 0,
                      'findings': 0},
            'taste': {'mutants': 0, 'with_asn1': 0, 'accepted': 0,
                      'rejected': 0, 'compiled': 0, 'compile_user_code': 0,
                      'findings': 0}}
        self.kinds = {}
        self.successes = {'dconv': 0, 'taste': 0}
        self.mutant_files = []
        os.makedirs(os.path.join(self.work, 'findings'), exist_ok=True)

    def bump(self, key, n=1, chain=None):
        self.counts[chain or self.chain][key] += n

    # -- running tools ----------------------------------------------------
    def run(self, tool, argv, name, inputs=(), outputs=(), strict=False):
        """Runs a tool; None when it broke an invariant (a finding).

        inputs: files and directories whose bytes must not change; outputs:
        what must not exist after an exit 1; strict: an exit 1 must say
        why, in a located error."""
        cmd = [os.path.join(self.bin, tool)] + argv
        before = {p: sha(p) for p in files_under(inputs)}
        try:
            r = subprocess.run(cmd, stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, timeout=self.args.timeout)
        except subprocess.TimeoutExpired:
            self.finding(name, cmd, 'timeout after %d s' % self.args.timeout,
                         kind='%s: timeout' % tool)
            return None
        if self.chain == 'dconv':
            self.bump('runs')
        err = r.stderr.decode('utf-8', 'replace')
        if self.args.log:
            with open(os.path.join(self.work, 'log.txt'), 'a') as f:
                f.write('%s %d %s\n  %s\n' % (name, r.returncode, ' '.join(argv)[:300],
                                               self.gist(err) if r.returncode else ''))
        for p, h in before.items():
            if not os.path.exists(p) or sha(p) != h:
                self.finding(name, cmd, 'input file %s changed or removed' % p,
                             kind='%s: input file changed' % tool)
                return None
        if r.returncode not in (0, 1):
            self.finding(name, cmd, 'exit status %d\n%s' % (r.returncode, err),
                         kind='%s: exit status %d' % (tool, r.returncode))
            return None
        if 'bug in ILK' in err:
            self.finding(name, cmd, 'internal error\n' + err,
                         kind='%s: internal error: %s' % (tool, self.gist(err)))
            return None
        lines = err.splitlines()
        skip = 0
        for i, line in enumerate(lines):
            if skip:
                skip -= 1
                continue
            if LOCATED.match(line):
                # The source line and the caret under a located diagnostic.
                if i + 2 < len(lines) and CARET.match(lines[i + 2]):
                    skip = 2
                continue
            if ('error:' in line or 'warning:' in line) and not LOCATED.match(line):
                if line.startswith(('error: unexpected', 'error: expected')):
                    continue  # --verify-diagnostics output
                self.finding(name, cmd, 'unlocated diagnostic: ' + line,
                             kind='%s: unlocated diagnostic' % tool)
                return None
        if strict and r.returncode == 1:
            if not any(LOCATED.match(l) and ': error: ' in l for l in lines):
                self.finding(name, cmd, 'exit 1 without an error\n' + err,
                             kind='%s: exit 1 without an error' % tool)
                return None
            for p in outputs:
                if os.path.exists(p):
                    self.finding(name, cmd, 'exit 1 but %s was written\n%s' % (p, err),
                                 kind='%s: output written on failure' % tool)
                    return None
        return r

    @staticmethod
    def gist(text):
        """A message without its numbers, names and paths (a finding's kind)."""
        for line in text.splitlines():
            if 'error' in line or 'bug' in line or 'assert' in line.lower():
                line = re.sub(r'^\S*:\d+:\d+: ', '', line)
                line = re.sub(r"'[^']*'|\u2018[^\u2019]*\u2019", "'_'", line)
                return re.sub(r'\d+', 'N', line)[:160]
        return text.splitlines()[0][:160] if text.strip() else ''

    def finding(self, name, cmd, what, kind=None):
        self.counts[self.chain]['findings'] += 1
        kind = kind or what.splitlines()[0][:120]
        self.kinds.setdefault(kind, []).append(name)
        path = os.path.join(self.work, 'findings', '%s.txt' % name)
        n = 1
        while os.path.exists(path):
            n += 1
            path = os.path.join(self.work, 'findings', '%s.%d.txt' % (name, n))
        with open(path, 'w') as f:
            f.write(' '.join(cmd) + '\n' + what + '\n')
        # The mutant's own files, to reproduce it.
        if self.mutant_files:
            keep = os.path.join(self.work, 'findings', name)
            for p in self.mutant_files:
                if os.path.isfile(p):
                    rel = os.path.relpath(p, os.path.join(self.work, self.chain[0], name))
                    dst = os.path.join(keep, rel if not rel.startswith('..') else os.path.basename(p))
                    os.makedirs(os.path.dirname(dst), exist_ok=True)
                    shutil.copy(p, dst)
        print('FINDING %s: %s' % (name, what.splitlines()[0]), flush=True)

    # -- mutations --------------------------------------------------------
    def mutate(self, text, rng=None, names=None, numbers=None, rewrites=None):
        r = rng or self.rng
        lines = text.split('\n')
        for _ in range(1 if r.random() < 0.7 else r.randint(2, 3)):
            op = r.random()
            numbers_found = [m for m in re.finditer(r'-?\d+(\.\d+)?(e-?\d+)?', text)]
            names_found = [m for m in re.finditer(r'[A-Za-z_][A-Za-z0-9_]*', text)]
            if op < 0.35 and numbers_found:
                m = r.choice(numbers_found)
                text = text[:m.start()] + r.choice((numbers or TRICKY_NUMBERS) + [
                    repr(r.uniform(-5, 5))]) + text[m.end():]
            elif op < 0.55 and names_found:
                m = r.choice(names_found)
                text = text[:m.start()] + r.choice((names or TRICKY_NAMES) + [
                    names_found[r.randrange(len(names_found))].group(0)]) + text[m.end():]
            elif op < 0.65:
                if rewrites is None:
                    # An axis just off a coordinate axis, or a random one.
                    text = re.sub(r'axis \[[^\]]*\]', lambda _: 'axis [%s]' % ', '.join(
                        r.choice([['0', '1', '1e-5'], ['1', '0', '0'], [
                            repr(r.uniform(-1, 1)) for _ in range(3)]])), text, count=1)
                else:
                    text = self.rewrite(text, r, rewrites)
            elif op < 0.8 and len(lines) > 2:
                lines = text.split('\n')
                i = r.randrange(len(lines))
                if r.random() < 0.5:
                    del lines[i]
                else:
                    lines.insert(i, lines[r.randrange(len(lines))])
                text = '\n'.join(lines)
            else:
                b = bytearray(text.encode('utf-8', 'replace'))
                if b:
                    b[r.randrange(len(b))] = r.choice(b'{}()[],;:=@%<>"\'\\#?/ \n\t\x00\xff')
                text = b.decode('utf-8', 'replace')
        return text

    @staticmethod
    def rewrite(text, r, rewrites):
        """Replaces one match of one of the rewrites that match."""
        hits = [(m, repl) for pat, repl in rewrites for m in re.finditer(pat, text)]
        if not hits:
            return text
        m, repl = r.choice(hits)
        new = r.choice(repl)
        if re.search(r'\\\d', new):
            new = m.expand(new)
        return text[:m.start()] + new + text[m.end():]

    # -- chain 1: models --------------------------------------------------
    def model_chain(self, seed_text, name):
        self.chain = 'models'
        self.mutant_files = []
        self.bump('mutants')
        d = os.path.join(self.work, 'm')
        os.makedirs(d, exist_ok=True)
        src = os.path.join(d, name + '.kindsl')
        with open(src, 'w') as f:
            f.write(seed_text)
        ilk = os.path.join(d, name + '.ilk')
        r = self.run('ilk-translate', ['--import-kindsl', src, '-o', ilk], name)
        if r is None:
            return
        if r.returncode != 0:
            self.bump('rejected')
            return
        self.bump('accepted')
        urdf = os.path.join(d, name + '.urdf')
        back = os.path.join(d, name + '.back.kindsl')
        for argv, what in ((['--emit-urdf', src, '-o', urdf], 'URDF export'),
                           (['--emit-kindsl', urdf, '-o', back], 'KinDSL export')):
            r = self.run('ilk-translate', argv, name)
            if r is None:
                return
            if r.returncode != 0:
                self.finding(name, argv, what + ' of an accepted model failed\n' +
                             r.stderr.decode('utf-8', 'replace'))
                return
        text = open(ilk).read()
        m = re.search(r'pose<@("[^"]*"|[\w.-]+) wrt @("[^"]*"|[\w.-]+)>', text)
        if not m:
            return
        tip, base = (x.strip('"') for x in m.groups())
        robot = re.search(r'module @("[^"]*"|[\w.-]+)', text).group(1)
        bare = lambda n: n[3:] if n.startswith('fr_') else n
        back_text = open(back).read()
        ktip = 'urdf_' + bare(tip) if re.search(r'\burdf_%s\s*\{' % re.escape(bare(tip)), back_text) else tip
        kbase = 'urdf_' + bare(base) if re.search(r'\burdf_%s\s*\{' % re.escape(bare(base)), back_text) else base
        variants = [('kindsl', src, tip, base), ('urdf', urdf, bare(tip), bare(base)),
                    ('back', back, ktip, kbase)]
        results = []
        q_named = None
        for kind, path, t, b in variants:
            query = os.path.join(d, name + '.%s.dtdsl' % kind)
            with open(query, 'w') as f:
                f.write('Robot %s\nFK fk {\n  pose : %s wrt %s\n}\n' % (robot, t, b))
            out = os.path.join(d, name + '.%s.ilk' % kind)
            flag = '--import-urdf' if kind == 'urdf' else '--import-kindsl'
            r = self.run('ilk-translate', [flag, path, '--query', query, '-o', out], name)
            if r is None:
                return
            if r.returncode != 0:
                self.finding(name, [flag, path], 'exported model does not import\n' +
                             r.stderr.decode('utf-8', 'replace'))
                return
            mod = open(out).read()
            coords = {j: int(c) for j, c in re.findall(
                r'joint @("[^"]*"|[\w.-]+) \w+ coord (\d+)', mod)}
            coords = {k.strip('"'): v for k, v in coords.items()}
            if q_named is None:
                q_named = {j: self.rng.uniform(-1.5, 1.5) for j in coords}
            q = [0.0] * (max(coords.values()) + 1 if coords else 0)
            for j, c in coords.items():
                q[c] = q_named.get(j, q_named.get(j.replace('-', '_'), 0.0))
            r = self.run('ilk-run', [out, '--function', 'fk', '--q',
                                     ','.join(repr(v) for v in q)], name)
            if r is None or r.returncode != 0:
                return
            nums = [float(x) for x in re.findall(
                r'-?\d+(?:\.\d+)?(?:e[-+]?\d+)?|nan|-?inf',
                r.stdout.decode().split('\n', 1)[1])]
            results.append(nums)
        self.bump('compared')
        for kind, nums in zip(('urdf', 'back'), results[1:]):
            worst = max((abs(a - b) for a, b in zip(results[0], nums)), default=0)
            if len(nums) != len(results[0]) or not worst <= 1e-9:
                self.finding(name, ['round trip', kind],
                             'pose differs by %r after the %s round trip' % (worst, kind))

    # -- chain 2: modules -------------------------------------------------
    def module_chain(self, seed_text, name, compile_it):
        self.chain = 'modules'
        self.mutant_files = []
        self.bump('mutants')
        d = os.path.join(self.work, 'i')
        os.makedirs(d, exist_ok=True)
        src = os.path.join(d, name + '.ilk')
        with open(src, 'w') as f:
            f.write(seed_text)
        r = self.run('ilk-opt', [src, '-o', os.path.join(d, name + '.v.ilk')], name)
        if r is None:
            return
        if r.returncode != 0:
            self.bump('rejected')
            return
        self.bump('accepted')
        r = self.run('ilk-run', [src, '--check-pipeline=O2', '--samples', '8'], name)
        if r is None:
            return
        self.bump('pipeline_checked')
        if r.returncode != 0:
            err = r.stderr.decode('utf-8', 'replace')
            if 'changed by the pipeline' in err:
                self.finding(name, ['check-pipeline', src], err)
                return
        opt = os.path.join(d, name + '.O2.ilk')
        r = self.run('ilk-opt', [src, '-O2', '-o', opt], name)
        if r is None or r.returncode != 0:
            return
        pkg = os.path.join(d, name + '.pkg')
        r = self.run('ilk-translate', ['--emit-eigen', opt, '-o', pkg], name)
        if r is None or r.returncode != 0 or not compile_it:
            return
        cpp = [p for p in glob.glob(os.path.join(pkg, '*.cpp'))]
        if not cpp:
            return
        self.bump('compiled')
        inc = ['-I' + pkg, '-I' + os.path.join(self.args.src, 'runtime', 'include'),
               '-I/usr/include/eigen3']
        c = subprocess.run(['c++', '-std=c++14', '-Wall', '-Wextra', '-pedantic',
                            '-Werror', '-fsyntax-only'] + inc + cpp,
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
        if c.returncode != 0:
            self.finding(name, ['c++', cpp[0]], 'generated code does not compile\n' +
                         c.stdout.decode('utf-8', 'replace')[:4000])

    # -- compiling generated C --------------------------------------------
    def compile_c(self, name, files, inc, kind, extra=()):
        """gcc -fsyntax-only at strict warnings; the output, or None."""
        cmd = ['gcc', '-std=c99', '-fsyntax-only', '-Wall', '-Wextra', '-pedantic',
               '-Werror'] + self.args.c_flags.split() + list(extra) + ['-I' + i for i in inc] + list(files)
        try:
            c = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                               timeout=max(60, self.args.timeout))
        except subprocess.TimeoutExpired:
            return cmd, 'gcc timed out'
        if c.returncode == 0:
            return cmd, None
        return cmd, c.stdout.decode('utf-8', 'replace')

    def compile_finding(self, name, cmd, out, what, kind):
        first = next((l for l in out.splitlines() if 'error' in l), out.splitlines()[0]
                     if out.strip() else '')
        self.finding(name, cmd, what + '\n' + out[:6000],
                     kind='%s: %s' % (kind, self.gist(first) if first else '?'))

    # -- chain 3: dconv ---------------------------------------------------
    def dconv_mutate(self, files, r):
        """Mutates the mutant's files ({path: text}) in place."""
        dprotos = [p for p in files if p.endswith('.dproto')]
        asns = [p for p in files if p.endswith('.asn')]
        for _ in range(1 if r.random() < 0.65 else r.randint(2, 3)):
            op = r.random()
            if op < 0.25:
                self.dconv_rename(files, r)
            elif op < 0.37 and dprotos:
                self.dconv_add(files, r.choice(dprotos), r)
            elif op < 0.47 and asns:
                self.asn_add(files, r.choice(asns), asns, r)
            elif op < 0.65:
                p = r.choice(dprotos + asns)
                files[p] = self.rewrite(files[p], r, DPROTO_REWRITES if p in dprotos
                                        else ASN_REWRITES)
            else:
                if dprotos and (not asns or r.random() < 0.6):
                    p, names, rw = r.choice(dprotos), DPROTO_WORDS, DPROTO_REWRITES
                else:
                    p, names, rw = r.choice(asns), ASN_WORDS, ASN_REWRITES
                files[p] = self.mutate(files[p], r, C_KEYWORDS + C_NAMES + DCONV_GENERATED +
                                       names, DCONV_NUMBERS, rw)

    def dconv_rename(self, files, r):
        """Renames one defined name consistently in every file."""
        text = '\n'.join(files.values())
        dps = re.findall(r'(?m)^\s*dproto\s+([A-Za-z_][\w-]*)', text)
        defined = (dps +
                   re.findall(r'\balgebraic\s+([A-Za-z_][\w-]*)\s*::', text) +
                   re.findall(r'\bddr\s+([A-Za-z_][\w-]*)\s*::', text) +
                   re.findall(r'(?m)^\s*([A-Z][\w-]*)\s*::=', text) +
                   re.findall(r'(?m)^\s*([A-Z][\w-]*)\s+DEFINITIONS', text) +
                   re.findall(r'[{,]\s*([a-z][\w-]*)\s+[A-Z]', text) +
                   re.findall(r'\bScalar\s*\{\s*([A-Za-z_]\w*)', text))
        if not defined:
            return
        old = r.choice(defined)
        types = set(re.findall(r'(?m)^\s*([A-Z][\w-]*)\s*(?:::=|DEFINITIONS)', text))
        fields = set(re.findall(r'[{,]\s*([a-z][\w-]*)\s+[A-Z]', text))
        if old in types and r.random() < 0.8:
            return self.rename(files, old, r.choice(ASN_TYPE_NAMES + [
                old + '-x', old.upper(), old.replace('-', '--'), r.choice(sorted(types))]))
        if old in fields and r.random() < 0.8:
            return self.rename(files, old, r.choice(ASN_FIELD_NAMES + sorted(fields)))
        choices = C_KEYWORDS + C_NAMES + DCONV_GENERATED + [
            'conv_%s_to_%s' % (r.choice(dps or ['a']), r.choice(dps or ['b'])),
            'tmp1_%s' % r.choice(dps or ['x']), 'tmp%d_%s' % (r.randint(0, 3), old),
            'std1_%s' % old, r.choice(defined), old + '-x', old.upper(), old + '_',
            'asn1Scc' + old.replace('-', '_'), old.replace('-', '_'),
            old.replace('_', '-'), 'Int', 'Struct', 'Double-Q', 'A-int']
        self.rename(files, old, r.choice(choices))

    @staticmethod
    def rename(files, old, new):
        pat = re.compile(r'(?<![\w-])%s(?![\w]|-(?!>))' % re.escape(old))
        for p in files:
            files[p] = pat.sub(lambda _: new, files[p])

    def dconv_add(self, files, p, r):
        """Adds a conversion, an alias or a copy of a dproto to a model."""
        text = files[p]
        blocks = dproto_blocks(text)
        names = [b[0] for b in blocks] or ['a']
        op = r.random()
        if op < 0.45:
            fn = r.choice(C_KEYWORDS + C_NAMES + DCONV_GENERATED + names + [
                'my_conv', 'f', 'conv_%s_to_%s' % (r.choice(names), r.choice(names)),
                'tmp1_%s' % r.choice(names), 'std1_x', 'quat2rot', 'rot2quat',
                'rpy2rot', 'rot2rpy', 'asn1SccT_Double', 'ilk_dconv_rot2rpy'])
            text += '\nconversion %s -> %s = %s\n' % (r.choice(names), r.choice(names), fn)
        elif op < 0.6:
            algs = re.findall(r'\balgebraic\s+([A-Za-z_][\w-]*)\s*::\s*(\w+)\s*\{([^}]*)\}', text)
            if len(algs) >= 2:
                (a, _, ea), (b, _, eb) = r.sample(algs, 2)
                ea = [e.strip() for e in ea.split(',')]
                eb = [e.strip() for e in eb.split(',')]
                r.shuffle(eb)
                text += '\nalias %s <-> %s { %s }\n' % (a, b, ', '.join(
                    '%s = %s' % (x, y) for x, y in zip(ea, eb)))
        elif blocks:
            name, s, e = r.choice(blocks)
            block = text[s:e]
            new = r.choice([name + '2', name + '_copy', name.upper(), 'int', 'src',
                            'conv_' + name, 'tmp1_' + name, name])
            block = re.sub(r'dproto\s+%s' % re.escape(name), 'dproto ' + new, block, count=1)
            if r.random() < 0.7:
                block = self.rewrite(block, r, DPROTO_REWRITES)
            text = text[:e] + '\n' + block + '\n' + text[e:]
        files[p] = text

    def asn_add(self, files, p, asns, r):
        """Adds a type whose C name clashes, or copies one into another module."""
        text = files[p]
        seqs = re.findall(r'(?m)^\s*([A-Z][\w-]*)\s*::=\s*SEQUENCE\s*\{\s*([a-z][\w-]*)', text)
        types = re.findall(r'(?m)^\s*([A-Z][\w-]*)\s*::=([^\n]*)', text)
        op = r.random()
        if op < 0.3:
            new = r.choice(ASN_SNIPPETS)
        elif op < 0.6 and seqs:
            t, f = r.choice(seqs)
            new = '%s-%s ::= %s\n' % (t, f, r.choice(['REAL', 'INTEGER', 'BOOLEAN',
                                                     'SEQUENCE { a REAL }']))
            if r.random() < 0.3:
                new = '%s-%s-elem ::= REAL\n' % (t, f)
        elif types:
            t, body = r.choice(types)
            new = '%s ::=%s\n' % (r.choice([t, t.replace('-', '_'), t + '-elem', t.upper()]), body)
            p = r.choice(asns)
            text = files[p]
        else:
            return
        i = text.rfind('END')
        if i < 0:
            return
        files[p] = text[:i] + new + text[i:]

    def dconv_chain(self, seed, name, rng):
        self.chain = 'dconv'
        self.bump('mutants')
        d = os.path.join(self.work, 'd', name)
        shutil.rmtree(d, ignore_errors=True)
        os.makedirs(os.path.join(d, 'out'))
        files = {}
        if seed['dproto']:
            files['model.dproto'] = open(seed['dproto'], errors='replace').read()
        for a in seed['asn']:
            files['asn/' + os.path.basename(a)] = open(a, errors='replace').read()
        self.dconv_mutate(files, rng)
        self.mutant_files = []
        for rel, text in files.items():
            path = os.path.join(d, rel)
            os.makedirs(os.path.dirname(path), exist_ok=True)
            with open(path, 'w', encoding='utf-8', errors='replace') as f:
                f.write(text)
            self.mutant_files.append(path)
        inputs = list(self.mutant_files)
        base = []
        if seed['dproto']:
            base += ['--dproto', os.path.join(d, 'model.dproto')]
        if seed['asn']:
            # A directory, or its files one by one.
            if rng.random() < 0.5:
                base += ['--asn1', os.path.join(d, 'asn')]
            else:
                for rel in sorted(files):
                    if rel.startswith('asn/'):
                        base += ['--asn1', os.path.join(d, rel)]
        r = self.run('ilk-dconv', base + ['--check'], name, inputs, strict=True)
        if r is None:
            return self.dconv_done(d, name)
        ok = r.returncode == 0
        self.bump('accepted' if ok else 'rejected')
        if seed['asn'] and not seed['dproto']:
            self.run('ilk-dconv', ['--print-asn1'] + base, name, inputs, strict=True)
        # --list, in C99 or C++.
        lang = ['--lang', 'c++'] if rng.random() < 0.2 else []
        pairs = []
        if seed['dproto']:
            r = self.run('ilk-dconv', base + ['--list'] + lang, name, inputs, strict=True)
            if r is None:
                return self.dconv_done(d, name)
            if ok and r.returncode != 0:
                self.finding(name, [self.bin + '/ilk-dconv'] + base + ['--list'] + lang,
                             '--check accepts what --list refuses\n' +
                             r.stderr.decode('utf-8', 'replace'),
                             kind='ilk-dconv: --list refuses a checked model')
            if r.returncode == 0:
                cur = None
                for line in r.stdout.decode('utf-8', 'replace').splitlines():
                    m = re.match(r'^(\S+): ', line)
                    if m:
                        cur = m.group(1)
                    m = re.match(r'^\s+converts to: (.*)$', line)
                    if m and cur and m.group(1) != '(none)':
                        pairs += [(cur, t) for t in m.group(1).split()]
        # --emit-dataview: the header the conversions include.
        dv_dir = os.path.join(d, 'out', 'dv')
        dv = os.path.join(dv_dir, 'dataview-uniq.h')
        have_dv = False
        if seed['asn']:
            os.makedirs(dv_dir)
            r = self.run('ilk-dconv', base + ['--emit-dataview', '-o', dv], name,
                         inputs, outputs=[dv], strict=True)
            if r is None:
                return self.dconv_done(d, name)
            if r.returncode == 0:
                have_dv = True
                self.bump('dataviews')
                if (not seed['dproto'] or rng.random() < 0.3) and \
                        self.successes['dconv'] % self.args.c_compile_every == 0:
                    self.dconv_compile(name, [], dv_dir, dataview_only=True)
        # Conversions: pairs --list names, and random pairs of the text's dprotos.
        text = files.get('model.dproto', '')
        names = re.findall(r'(?m)^\s*dproto\s+([A-Za-z_][\w-]*)', text)
        picks = rng.sample(pairs, min(len(pairs), 3))
        if names:
            picks.append((rng.choice(names), rng.choice(names)))
            if rng.random() < 0.1:
                picks.append((rng.choice(names), 'no_such_dproto'))
        for k, (a, b) in enumerate(picks):
            out = os.path.join(d, 'out', 'conv%d.c' % k)
            argv = base + ['--from', a, '--to', b]
            clang = 'c99'
            extra = rng.random()
            plain = True
            if extra < 0.15:
                argv += ['--lang', 'c++']
                clang = 'c++'
            elif extra < 0.25:
                argv += ['--statements'] + rng.choice([
                    [], ['--src-expr', '*p', '--dst-expr', 'q[1]'],
                    ['--src-expr', rng.choice(['a->b', 'x y', ')', '/*', '"', 'int',
                                               'src', 'dst', '', 'a;b', 'f()', '#x']),
                     '--dst-expr', rng.choice(['lhs', 'dst', 'src', '(', '0', 'tmp1_x'])]])
                plain = False
            elif extra < 0.3:
                argv += rng.choice([['--include', rng.choice(['a.h', '<a.h>', 'a\nb.h',
                                                             '', '../x.h', 'a b.h'])],
                                    ['--dataview-header', rng.choice(['x.h', '', 'a"b.h',
                                                                     '<stdio.h>', 'a\\b.h'])]])
                plain = False
            r = self.run('ilk-dconv', argv + ['-o', out], name, inputs, outputs=[out],
                         strict=True)
            self.bump('conversions')
            if r is None:
                continue
            if r.returncode != 0:
                self.bump('refused')
                continue
            self.bump('converted')
            if not os.path.isfile(out):
                self.finding(name, [self.bin + '/ilk-dconv'] + argv + ['-o', out],
                             'exit 0 but no output', kind='ilk-dconv: exit 0 without output')
                continue
            if clang != 'c99' or not plain:
                continue
            self.successes['dconv'] += 1
            if self.successes['dconv'] % self.args.c_compile_every != 0:
                continue
            again = out + '.again'
            r2 = self.run('ilk-dconv', argv + ['-o', again], name, inputs, strict=True)
            if r2 is not None and (r2.returncode != 0 or sha(again) != sha(out)):
                self.finding(name, [self.bin + '/ilk-dconv'] + argv,
                             'a second run gives other bytes or fails',
                             kind='ilk-dconv: nondeterministic output')
            self.dconv_compile(name, [out], dv_dir if have_dv else None, model=text)
        self.dconv_done(d, name)

    def dconv_compile(self, name, files, dv_dir, dataview_only=False, model=''):
        """Compiles a generated conversion, or the data view alone."""
        d = os.path.dirname(dv_dir) if dv_dir else None
        if dataview_only:
            tu = os.path.join(dv_dir, 'dv-check.c')
            with open(tu, 'w') as f:
                f.write('#include "dataview-uniq.h"\nint dv_check_unused;\n')
            cmd, out = self.compile_c(name, [tu], [dv_dir], 'data view')
            self.bump('dataviews_compiled')
            if out:
                self.compile_finding(name, cmd, out, 'the data view that '
                                     'ilk-dconv --emit-dataview wrote does not compile',
                                     'gcc: data view does not compile')
            return
        code = open(files[0], errors='replace').read()
        if '"dataview-uniq.h"' in code and not dv_dir:
            self.bump('compile_skipped')
            return
        header = ''
        if dv_dir:
            header = open(os.path.join(dv_dir, 'dataview-uniq.h'), errors='replace').read()
        header += open(os.path.join(self.args.src, 'runtime', 'c99', 'ilk',
                                    'ilk_types.h'), errors='replace').read()
        # The parameter types must be declared somewhere: a composite's C type
        # (its name or usingddr mid) comes from the user (--include).
        sig = re.search(r'^void conv_\w*\(([^)]*)\);', code, re.M)
        if not sig:
            self.bump('compile_skipped')
            return
        for t in re.findall(r'(?:const\s+)?((?:struct\s+)?[A-Za-z_]\w*)\s*\*?\s*(?:src|dst)\b',
                            sig.group(1)):
            if t in ('double', 'float'):
                continue
            if t.startswith('struct '):
                if not re.search(r'\b%s\s*\{' % re.escape(t), header):
                    self.bump('compile_skipped')
                    return
            elif not re.search(r'\b%s\s*;' % re.escape(t), header):
                self.bump('compile_skipped')
                return
        # The user's conversion functions, declared without a prototype.
        ilk_fns = ('quat2rot', 'rot2quat', 'rpy2rot', 'rot2rpy')
        user = sorted(set(f for f in re.findall(
            r'\bconversion\s+[\w-]+\s*->\s*[\w-]+\s*=\s*([A-Za-z_]\w*)', model)
            if f not in ilk_fns and re.search(r'\b%s\(' % re.escape(f), code)))
        extra = []
        if user:
            pre = os.path.join(d or os.path.dirname(files[0]), 'user-functions.h')
            with open(pre, 'w') as f:
                f.write('#pragma GCC diagnostic push\n'
                        '#pragma GCC diagnostic ignored "-Wstrict-prototypes"\n' +
                        ''.join('void %s();\n' % u for u in user) +
                        '#pragma GCC diagnostic pop\n')
            extra = ['-include', pre]
        inc = ([dv_dir] if dv_dir else []) + [os.path.join(self.args.src, 'runtime', 'c99')]
        cmd, out = self.compile_c(name, files, inc, 'conversion', extra)
        self.bump('compiled')
        if out:
            self.compile_finding(name, cmd, out, 'the C99 conversion that ilk-dconv '
                                 'wrote does not compile' +
                                 (' (user functions declared: %s)' % ', '.join(user)
                                  if user else ''), 'gcc: conversion does not compile')

    def dconv_done(self, d, name):
        if not self.args.keep and not os.path.isdir(os.path.join(self.work, 'findings', name)):
            shutil.rmtree(d, ignore_errors=True)

    # -- chain 4: taste ---------------------------------------------------
    def taste_mutate(self, text, r):
        for _ in range(1 if r.random() < 0.7 else 2):
            op = r.random()
            lines = text.split('\n')
            keyed = [i for i, l in enumerate(lines)
                     if re.match(r'^\s*(-\s*)?[\w"\']+\s*:', l)]
            if op < 0.3 and keyed:
                # A hostile value, most often the block's name.
                i = r.choice(keyed)
                if r.random() < 0.5:
                    i = next((k for k in keyed if lines[k].startswith('block_name')), i)
                m = re.match(r'^(\s*(?:-\s*)?[\w"\']+\s*:)', lines[i])
                if lines[i].startswith('block_name') and r.random() < 0.8:
                    v = r.choice(self.block_names)
                    v = r.choice([v, "'%s'" % v, '"%s"' % v])
                elif lines[i].lstrip('- ').startswith('model_constants'):
                    v = '|\n      ' + r.choice(MODEL_CONSTANTS)
                else:
                    v = r.choice(YAML_VALUES + self.block_names[:40])
                lines[i] = m.group(1) + ' ' + v
                text = '\n'.join(lines)
            elif op < 0.4 and keyed:
                # Another key: a duplicate, a typo or an unknown one.
                i = r.choice(keyed)
                lines[i] = re.sub(r'^(\s*(?:-\s*)?)[\w"\']+', lambda m: m.group(1) + r.choice(
                    YAML_KEYS), lines[i], count=1)
                text = '\n'.join(lines)
            elif op < 0.47:
                # More documents, directives, markers.
                text = r.choice([
                    text + '\n---\n' + text, text + '\n---\n', '---\n' + text,
                    '%YAML 1.2\n---\n' + text, text + '\n...\n', text + '\n...\n---\nx: 1\n',
                    '%TAG ! tag:x,2000:\n---\n' + text, '--- !!map\n' + text,
                    '\ufeff' + text, text.replace('\n', '\r\n'), text.replace('\n', '\r'),
                    text.replace("'", '"'), text.replace('\n', '\n\t', 1)])
            elif op < 0.55:
                # Deep nesting.
                n = r.choice([10, 100, 1000, 5000, 20000, 100000])
                key = r.choice(['solver_functions', 'block_name', 'model_constants',
                                'x', 'function_name'])
                nest = r.choice([('[' * n, ']' * n), ('{a: ' * n, '}' * n),
                                 ('[{a: ' * (n // 2), '}]' * (n // 2))])
                body = nest[0] + r.choice(['fk1', '', '1']) + nest[1]
                if r.random() < 0.3:
                    body = ''.join('\n' + '  ' * k + '- ' for k in range(min(n, 3000))) + 'fk1'
                text = self.yaml_set(text, key, body, r)
            elif op < 0.65:
                # Anchors and aliases.
                choice = r.random()
                if choice < 0.3:
                    levels = r.randint(3, 9)
                    bomb = '\nl0: &l0 [fk1, fk1, fk1, fk1, fk1, fk1, fk1, fk1, fk1, fk1]\n'
                    for k in range(1, levels):
                        bomb += 'l%d: &l%d [%s]\n' % (k, k, ', '.join(['*l%d' % (k - 1)] * 10))
                    text = bomb + text
                    text = self.yaml_set(text, r.choice(['solver_functions', 'block_name',
                                                         'model_constants']),
                                         '*l%d' % (levels - 1), r)
                elif choice < 0.6:
                    text = re.sub(r'(?m)^(block_name:\s*)', r'\1&b ', text, count=1)
                    text = self.yaml_set(text, r.choice(['robot_name', 'solver_filename',
                                                         'interface_type',
                                                         'bridge_library_name']), '*b', r)
                elif choice < 0.8:
                    text = re.sub(r'(?m)^(solver_functions:)', r'\1 &s', text, count=1)
                    text += '\n' + r.choice(['x: *s', 'solver_functions: *s',
                                             'block_name: *s', '<<: *s', 'y: *nope'])
                else:
                    text = re.sub(r"(?m)^(- function_name:\s*)(\S+)", r'\1&f \2', text,
                                  count=1)
                    text = re.sub(r'(?m)^(solver_functions:)', r'\1\n- function_name: *f',
                                  text, count=1)
            elif op < 0.72:
                # The solver list.
                fns = ['fk1', 'fk2', 'ik1', 'ik2', 'fk1', 'FK1', 'nope', 'ur5_fk1',
                       'hands', 'feet', '']
                items = ''.join("\n- function_name: '%s'" % r.choice(fns)
                                for _ in range(r.randint(0, 6)))
                if r.random() < 0.2:
                    items = r.choice(['[]', '{}', "\n- 'fk1'", '\n- function_name: [fk1]',
                                      '\n- {function_name: fk1, x: 1}', '\n- ~',
                                      "\n  - function_name: 'fk1'"])
                text = self.yaml_set(text, 'solver_functions', items, r)
            else:
                text = self.mutate(text, r, C_KEYWORDS + self.block_names[:60] +
                                   YAML_KEYS, DCONV_NUMBERS, [
                                       (r"'[^'\n]*'", YAML_VALUES),
                                       (r':\s', [': &a ', ': !!str ', ':\t', ':  ']),
                                       (r'\n-\s', ['\n  - ', '\n-\t', '\n- - ', '\n? '])])
        return text

    @staticmethod
    def yaml_set(text, key, value, r):
        """Sets (or adds) a top-level key to a value text."""
        pat = re.compile(r'(?ms)^%s:.*?(?=^\S|\Z)' % re.escape(key))
        line = '%s: %s\n' % (key, value)
        if pat.search(text) and r.random() < 0.85:
            return pat.sub(lambda _: line, text, count=1)
        return text + '\n' + line

    def taste_chain(self, seed, name, rng):
        self.chain = 'taste'
        self.bump('mutants')
        d = os.path.join(self.work, 't', name)
        shutil.rmtree(d, ignore_errors=True)
        os.makedirs(d)
        seed_text = open(seed['config'], errors='replace').read()
        text = self.taste_mutate(seed_text, rng) if rng.random() < 0.93 else seed_text
        config = os.path.join(d, 'config.yml')
        with open(config, 'w', encoding='utf-8', errors='replace') as f:
            f.write(text)
        self.mutant_files = [config]
        argv = [seed['model'], seed['query'], '--target', 'c99', '--taste', config]
        use_asn = self.args.taste_asn1_every > 0 and \
            self.counts['taste']['mutants'] % self.args.taste_asn1_every == 0
        if use_asn:
            self.bump('with_asn1')
            files = {os.path.basename(a): open(a, errors='replace').read()
                     for a in self.project_asn}
            if rng.random() < 0.8:
                keyed = {'asn/' + k: v for k, v in files.items()}
                self.dconv_mutate(keyed, rng)
                files = {k[4:]: v for k, v in keyed.items()}
            adir = os.path.join(d, 'asn')
            os.makedirs(adir)
            for k, v in files.items():
                with open(os.path.join(adir, k), 'w', encoding='utf-8', errors='replace') as f:
                    f.write(v)
                self.mutant_files.append(os.path.join(adir, k))
            argv += rng.choice([['--taste-asn1', adir],
                                ['--taste-asn1=' + adir],
                                sum((['--taste-asn1', os.path.join(adir, k)]
                                     for k in sorted(files)), [])])
        pkg = os.path.join(d, 'pkg')
        inputs = [seed['model'], seed['query']] + self.mutant_files
        r = self.run('ilkc', argv + ['-o', pkg], name, inputs, outputs=[pkg], strict=True)
        if r is None:
            return self.taste_done(d, name)
        if r.returncode != 0:
            self.bump('rejected')
            return self.taste_done(d, name)
        self.bump('accepted')
        self.successes['taste'] += 1
        if self.successes['taste'] % self.args.c_compile_every == 0:
            self.taste_compile(name, argv, pkg, text, d, inputs)
        self.taste_done(d, name)

    def taste_compile(self, name, argv, pkg, text, d, inputs):
        taste = os.path.join(pkg, 'taste')
        bridges = glob.glob(os.path.join(taste, '*-bridge.c'))
        if len(bridges) != 1:
            self.finding(name, [self.bin + '/ilkc'] + argv + ['-o', pkg],
                         'ilkc --taste succeeded but wrote %d bridges' % len(bridges),
                         kind='ilkc: no bridge written')
            return
        bridge = bridges[0]
        block = os.path.basename(bridge)[:-len('-bridge.c')]
        skeleton = os.path.join(taste, block + '.c')
        inc = [taste, pkg, os.path.join(taste, 'dataview')]
        self.bump('compiled')
        for f in (bridge, skeleton):
            if not os.path.isfile(f):
                self.finding(name, [self.bin + '/ilkc'] + argv, 'no %s' % f,
                             kind='ilkc: missing block file')
                continue
            cmd, out = self.compile_c(name, [f], inc, 'bridge')
            if not out:
                continue
            if f == bridge and self.user_code_only(text, argv, d, inputs):
                self.bump('compile_user_code')
                if self.args.log:
                    with open(os.path.join(self.work, 'log.txt'), 'a') as log:
                        log.write('%s user code: %s\n' % (name, self.gist(out)))
                continue
            self.compile_finding(name, cmd, out, 'the %s that ilkc --taste wrote does '
                                 'not compile' % os.path.basename(f),
                                 'gcc: taste %s does not compile' %
                                 ('bridge' if f == bridge else 'skeleton'))
        # The same inputs, the same bytes.
        again = os.path.join(d, 'again')
        r = self.run('ilkc', argv + ['-o', again], name, inputs, strict=True)
        if r is not None and r.returncode == 0:
            a = {os.path.relpath(p, pkg): sha(p) for p in files_under([pkg])}
            b = {os.path.relpath(p, again): sha(p) for p in files_under([again])}
            if a != b:
                diff = sorted(k for k in set(a) | set(b) if a.get(k) != b.get(k))
                self.finding(name, [self.bin + '/ilkc'] + argv,
                             'a second run writes other bytes: %s' % ', '.join(diff[:10]),
                             kind='ilkc: nondeterministic output')

    def user_code_only(self, text, argv, d, inputs):
        """Whether the bridge compiles with the config's model_constants gone."""
        if yaml is None or 'model_constants' not in text:
            return False
        try:
            doc = yaml.safe_load(text)
        except Exception:
            return False
        if not isinstance(doc, dict) or 'model_constants' not in doc:
            return False
        doc['model_constants'] = '// none\n'
        plain = os.path.join(d, 'plain.yml')
        with open(plain, 'w') as f:
            yaml.safe_dump(doc, f, sort_keys=False)
        pkg = os.path.join(d, 'plain')
        argv = [plain if a == argv[argv.index('--taste') + 1] else a for a in argv]
        r = subprocess.run([os.path.join(self.bin, 'ilkc')] + argv + ['-o', pkg],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           timeout=self.args.timeout)
        if r.returncode != 0:
            return False
        taste = os.path.join(pkg, 'taste')
        bridges = glob.glob(os.path.join(taste, '*-bridge.c'))
        if len(bridges) != 1:
            return False
        _, out = self.compile_c('', bridges, [taste, pkg, os.path.join(taste, 'dataview')],
                                'bridge')
        return out is None

    def taste_done(self, d, name):
        if not self.args.keep and not os.path.isdir(os.path.join(self.work, 'findings', name)):
            shutil.rmtree(d, ignore_errors=True)
        else:
            # Keep the mutant's inputs, not the packages.
            for sub in ('pkg', 'again', 'plain'):
                shutil.rmtree(os.path.join(d, sub), ignore_errors=True)

    # -- seeds --------------------------------------------------------------
    def taste_seeds(self, root, shared):
        configs = sorted(glob.glob(os.path.join(root, 'test', 'lit', 'Taste', 'Inputs', '*.yml')) +
                         glob.glob(os.path.join(shared, 'taste', 'config.yml')))
        seeds = []
        for c in configs:
            robot = re.search(r"(?m)^robot_name:\s*'?(\w+)", open(c).read())
            robot = robot.group(1) if robot else 'ur5'
            model = os.path.join(root, 'examples', robot, robot + '.kindsl')
            if not os.path.isfile(model):
                robot = 'ur5'
                model = os.path.join(root, 'examples', 'ur5', 'ur5.kindsl')
            seeds.append({'config': c, 'model': model,
                          'query': os.path.join(root, 'examples', robot, robot + '.dtdsl')})
        return seeds

    def dconv_seeds(self, root, shared, taste_seeds):
        seeds = []
        for p in sorted(glob.glob(os.path.join(root, 'test', 'lit', 'DConv', 'Inputs', '*.dproto'))):
            seeds.append({'dproto': p, 'asn': []})
        for p in sorted(glob.glob(os.path.join(shared, 'dconv', '*', 'dproto', '*.dproto')) +
                        glob.glob(os.path.join(shared, 'taste', 'dproto', '*.dproto'))):
            asn = sorted(glob.glob(os.path.join(os.path.dirname(os.path.dirname(p)), 'asn', '*.asn')))
            seeds.append({'dproto': p, 'asn': asn})
        asn_dirs = [self.project_asn] + [
            sorted(glob.glob(os.path.join(x, '*.asn'))) for x in sorted(
                glob.glob(os.path.join(shared, 'dconv', '*', 'asn')) +
                glob.glob(os.path.join(shared, 'taste', 'asn')))]
        for a in asn_dirs:
            if a:
                seeds.append({'dproto': None, 'asn': a})
        # The models ilkc --taste writes: the stand-in data view, and the
        # project's (--taste-asn1).
        gen = os.path.join(self.work, 'seeds')
        for s in taste_seeds:
            for with_asn in (False, True):
                tag = os.path.basename(s['config'])[:-4] + ('-asn' if with_asn else '')
                out = os.path.join(gen, 'taste-' + tag)
                shutil.rmtree(out, ignore_errors=True)
                cmd = [os.path.join(self.bin, 'ilkc'), s['model'], s['query'], '--target',
                       'c99', '--taste', s['config'], '-o', out]
                if with_asn:
                    cmd += ['--taste-asn1', os.path.join(root, 'test', 'lit', 'Taste',
                                                         'Inputs', 'project-asn')]
                if subprocess.call(cmd, stdout=subprocess.DEVNULL,
                                   stderr=subprocess.DEVNULL) != 0:
                    continue
                t = os.path.join(out, 'taste')
                asn = [os.path.join(t, 'ILK-Types.asn')] + (
                    list(self.project_asn) if with_asn else
                    sorted(glob.glob(os.path.join(t, 'dataview', '*.asn'))))
                seeds.append({'dproto': os.path.join(t, 'ilk-taste.dproto'), 'asn': asn})
        return seeds

    def harvest_block_names(self, taste_seeds):
        """Block names that make the block's names those of the package."""
        names = set(C_KEYWORDS + C_NAMES + ['ur5', 'UR5', 'Ur5', 'kinsolver', 'KINSOLVER',
                                            'ILK', 'ilk', 'solver', 'solver_fk1', 'fk1',
                                            'load_model_constants', 'dataview', 'taste',
                                            'test', 'Makefile', 'CMakeLists', 'linkings',
                                            'user_init_pre', 'a', 'A', 'x' * 300, 'ILK_Types',
                                            'T_Double', 'Base_Pose', 'asn1', 'lib', 'main_'])
        plain = set()
        for s in taste_seeds:
            pkg = os.path.join(self.work, 'seeds', 'taste-' + os.path.basename(s['config'])[:-4])
            if not os.path.isdir(pkg):
                continue
            block = re.search(r"(?m)^block_name:\s*'?(\w+)", open(s['config']).read())
            block = block.group(1) if block else 'kinsolver'
            idents = set()
            for f in files_under([pkg]):
                if f.endswith(('.c', '.h')):
                    idents |= set(re.findall(r'\b[A-Za-z_]\w*\b', open(f, errors='replace').read()))
            suffixes = set()
            for i in idents:
                for b in (block, block.upper()):
                    if i.startswith(b) and len(i) > len(b):
                        suffixes.add(i[len(b):])
            for i in idents:
                if block in i or block.upper() in i:
                    continue
                plain.add(i)
                for suf in suffixes:
                    if i.endswith(suf) and len(i) > len(suf):
                        names.add(i[:-len(suf)])
                        names.add(i[:-len(suf)].lower())
        # Half of the picks are block names B whose B_<suffix> is a name of
        # the package (the collisions the checks are for), half any of them.
        r = random.Random(self.args.seed)
        names, plain = sorted(names), sorted(plain - names)
        r.shuffle(names)
        r.shuffle(plain)
        out = []
        for k in range(max(len(names), len(plain))):
            out += names[k:k + 1] + plain[k:k + 1]
        return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--bin', default='build/release/bin')
    ap.add_argument('--src', default=os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    ap.add_argument('--work', default='build/mutate')
    ap.add_argument('--count', type=int, default=1000, help='mutants per chain')
    ap.add_argument('--dconv-count', type=int, default=None,
                    help='mutants of the dconv chain (default --count)')
    ap.add_argument('--taste-count', type=int, default=None,
                    help='mutants of the taste chain (default --count)')
    ap.add_argument('--seed', type=int, default=1)
    ap.add_argument('--timeout', type=int, default=20)
    ap.add_argument('--compile-every', type=int, default=25,
                    help='compile every Nth Eigen package of the modules chain')
    ap.add_argument('--c-compile-every', type=int, default=1,
                    help='compile every Nth C99 output of the dconv and taste chains')
    ap.add_argument('--c-flags', default='',
                    help='more gcc flags for the dconv and taste compiles (e.g. the '
                    'C99 back end\'s -Wconversion -Wshadow -Wcast-qual)')
    ap.add_argument('--taste-asn1-every', type=int, default=4,
                    help='every Nth taste mutant also gets --taste-asn1 (0: never)')
    ap.add_argument('--chains', default=','.join(ALL_CHAINS),
                    help='comma-separated chains to run: %s' % ','.join(ALL_CHAINS))
    ap.add_argument('--log', action='store_true',
                    help='log every run and its first error to WORK/log.txt')
    ap.add_argument('--keep', action='store_true',
                    help='keep every dconv and taste mutant (default: only findings)')
    args = ap.parse_args()
    chains = [x for x in args.chains.split(',') if x]
    bad = [x for x in chains if x not in ALL_CHAINS]
    if bad:
        ap.error('unknown chain %s (chains: %s)' % (', '.join(bad), ', '.join(ALL_CHAINS)))
    args.c_compile_every = max(1, args.c_compile_every)
    c = Campaign(args)
    root = args.src
    shared = os.path.join(root, '..', 'shared', 'data')
    if 'models' in chains or 'modules' in chains:
        kindsl = sorted(glob.glob(os.path.join(root, 'examples', '*', '*.kindsl')) +
                        glob.glob(os.path.join(shared, 'kin-gen', 'models', 'ur5', '*.kindsl')) +
                        glob.glob(os.path.join(shared, 'kin-gen', 'models', 'cmm', '*.kindsl')) +
                        glob.glob(os.path.join(shared, 'robcogen', '*.kindsl')) +
                        glob.glob(os.path.join(root, 'test', 'lit', 'Frontend', 'Inputs', '*.kindsl')))
        ilk = sorted(glob.glob(os.path.join(root, 'examples', '*', '*.ilk')) +
                     glob.glob(os.path.join(root, 'test', 'lit', '*', 'Inputs', '*.ilk')))
        # Modules of the example robots, as the front end writes them.
        gen = os.path.join(c.work, 'seeds')
        os.makedirs(gen, exist_ok=True)
        for k in kindsl[:4]:
            out = os.path.join(gen, os.path.basename(k) + '.ilk')
            if subprocess.call([os.path.join(c.bin, 'ilk-translate'), '--import-kindsl', k,
                                '-o', out], stderr=subprocess.DEVNULL) == 0:
                ilk.append(out)
        seeds_k = [open(p, errors='replace').read() for p in kindsl]
        seeds_i = [open(p, errors='replace').read() for p in ilk]
        for i in range(args.count):
            if 'models' in chains:
                c.model_chain(c.mutate(c.rng.choice(seeds_k)), 'm%05d' % i)
            if 'modules' in chains:
                c.module_chain(c.mutate(c.rng.choice(seeds_i)), 'i%05d' % i,
                               i % args.compile_every == 0)
            if (i + 1) % 100 == 0:
                print('%d: %s' % (i + 1, {k: c.counts[k] for k in chains if k in
                                          ('models', 'modules')}), flush=True)
    c.project_asn = sorted(glob.glob(os.path.join(root, 'test', 'lit', 'Taste', 'Inputs',
                                                  'project-asn', '*.asn')))
    os.makedirs(os.path.join(c.work, 'seeds'), exist_ok=True)
    taste_seeds = c.taste_seeds(root, shared)
    if 'dconv' in chains:
        seeds_d = c.dconv_seeds(root, shared, taste_seeds)
        print('dconv: %d seeds' % len(seeds_d), flush=True)
        rng = random.Random('%d-dconv' % args.seed)
        n = args.count if args.dconv_count is None else args.dconv_count
        for i in range(n):
            c.dconv_chain(rng.choice(seeds_d), 'd%05d' % i, rng)
            if (i + 1) % 100 == 0:
                print('%d: dconv %s' % (i + 1, c.counts['dconv']), flush=True)
    if 'taste' in chains:
        if 'dconv' not in chains:
            c.dconv_seeds(root, shared, taste_seeds)  # the seed packages
        c.block_names = c.harvest_block_names(taste_seeds)
        print('taste: %d seeds, %d block names' % (len(taste_seeds), len(c.block_names)),
              flush=True)
        rng = random.Random('%d-taste' % args.seed)
        n = args.count if args.taste_count is None else args.taste_count
        for i in range(n):
            c.taste_chain(rng.choice(taste_seeds), 't%05d' % i, rng)
            if (i + 1) % 100 == 0:
                print('%d: taste %s' % (i + 1, c.counts['taste']), flush=True)
    total = sum(c.counts[k]['findings'] for k in chains)
    lines = ['%-8s %s' % (k, ' '.join('%s=%d' % kv for kv in c.counts[k].items()))
             for k in chains]
    lines.append('findings: %d' % total)
    for kind, names in sorted(c.kinds.items(), key=lambda kv: -len(kv[1])):
        lines.append('  %4d  %s  (%s%s)' % (len(names), kind, ', '.join(names[:5]),
                                           ', ...' if len(names) > 5 else ''))
    with open(os.path.join(c.work, 'findings', 'summary.txt'), 'w') as f:
        f.write('\n'.join(lines) + '\n')
    print('done:\n' + '\n'.join(lines))
    return 1 if total else 0


if __name__ == '__main__':
    sys.exit(main())
