#!/usr/bin/env python3
"""Checks the C99 back end's package of a model against the Eigen back end's.

    check-c99.py --work DIR --model MODEL [--query QUERY] [--opt O0|O2]
                 --runtime-include DIR --eigen-include DIR [--samples N]
                 [--ik-targets N] [--misra] [--strict] [--cc CC]

1. ilkc writes the Eigen package (DIR/eigen) and the module (DIR/m.ilk);
   ilk-translate --emit-c99 writes the C99 package of the same module
   (DIR/c99). A URDF without --query gets one: the pose, Jacobian, twist
   and acceleration of its deepest leaf wrt its root (and of a second leaf
   wrt the first), position and velocity IK of the first leaf.
2. --strict: the generated source (with the runtime headers it includes)
   compiles warning-free with gcc and clang-14, as C99 and as C11, at
   -pedantic -Wall -Wextra -Wconversion -Wshadow -Wcast-qual
   -Wstrict-prototypes -Wvla -Werror; the objects reference no heap or
   setjmp function; every loop of the generated source has a literal
   bound, and there is no while, do or goto. <robot>_batch.c (loops over
   the batch's count) compiles under the same flags with gcc and omp simd
   and with clang without, as C99, and references no heap either.
3. --misra: cppcheck's MISRA C:2012 addon reports no violation in the
   generated source and the headers it includes but the deviations of
   docs/C99.md. (The runtime's one source, the same in every package, is
   checked once: test/lit/CodeGen/c99-runtime.test.)
4. A C++ program calls every solver of joint states, vectors, rotations
   and scalars (closed-form IK) of both packages at N random inputs: every output must agree to 1e-13 relative to max(1, |x|),
   and the C calls must raise no FE_INVALID, FE_DIVBYZERO or FE_OVERFLOW.
   Every position IK solver gets --ik-targets reachable targets (the FK of
   random configurations within the limits) from random guesses: the two
   must report the same status and solutions within 1e-9; velocity IK
   solvers the same random inputs, results within 1e-9.
"""
import argparse
import os
import random
import re
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

import misra

STRICT = ['-pedantic', '-Wall', '-Wextra', '-Wconversion', '-Wshadow',
          '-Wcast-qual', '-Wstrict-prototypes', '-Wvla', '-Werror']
FORBIDDEN = {'malloc', 'calloc', 'realloc', 'free', 'aligned_alloc', 'alloca',
             'setjmp', '_setjmp', 'longjmp', 'sigsetjmp', 'siglongjmp'}


def run(cmd, **kw):
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       universal_newlines=True, **kw)
    if r.returncode != 0:
        sys.stdout.write(r.stdout)
        sys.exit('check-c99: command failed (%d): %s' % (r.returncode, ' '.join(cmd)))
    return r.stdout


def urdf_query(path):
    """A query of the deepest leaves of a URDF's tree."""
    root = ET.parse(path).getroot()
    parent, moving = {}, {}
    for j in root.findall('joint'):
        child = j.find('child').get('link')
        parent[child] = j.find('parent').get('link')
        moving[child] = j.get('type') != 'fixed'
    links = [l.get('name') for l in root.findall('link')]
    base = [l for l in links if l not in parent][0]
    children = set(parent.values())

    def joints(l):  # the moving joints from the root to l, by child link
        out = set()
        while l in parent:
            if moving[l]:
                out.add(l)
            l = parent[l]
        return out
    leaves = sorted((l for l in links if l not in children), key=lambda l: (-len(joints(l)), l))
    tip = leaves[0]
    q = lambda n: '"%s"' % n
    lines = ['Robot %s' % q(root.get('name')), 'FK fk {',
             '  pose : %s wrt %s' % (q(tip), q(base)),
             '  Jacobian : %s wrt %s' % (q(tip), q(base)),
             '  velocity : %s wrt %s' % (q(tip), q(base)),
             '  acceleration : %s wrt %s' % (q(tip), q(base))]
    # A second leaf, on the branch that differs most from the tip's.
    other = sorted(leaves[1:], key=lambda l: (-len(joints(l) ^ joints(tip)), l))
    if other and joints(other[0]) ^ joints(tip):
        lines += ['  pose : %s wrt %s' % (q(other[0]), q(tip)),
                  '  Jacobian : %s wrt %s in %s' % (q(other[0]), q(tip), q(base))]
    lines += ['}', 'IKpos ik { vect : pose frames : %s wrt %s }' % (q(tip), q(base)),
              'IKvel ikvel { vect : pose frames : %s wrt %s }' % (q(tip), q(base))]
    return '\n'.join(lines) + '\n'


def params(decl):
    """(type, name) of each parameter of a one-line declaration."""
    inner = decl[decl.index('(') + 1:decl.rindex(')')]
    out = []
    for p in inner.split(','):
        p = p.strip().replace(' = nullptr', '')
        m = re.match(r'(.*?)\s*([&*])\s*(\w+)$', p)
        if m:
            out.append((m.group(1).strip(), m.group(2), m.group(3)))
        elif p != 'void':
            t, n = p.rsplit(' ', 1)
            out.append((t, '', n))
    return out


def check_strict(work, c99, sources, extra=(), compilers=('gcc', 'clang-14'),
                 stds=('c99', 'c11')):
    objs = []
    for cc in compilers:
        for std in stds:
            for src in sources:
                obj = os.path.join(work, 'strict', cc, std, '_'.join(extra),
                                   src.replace('/', '_') + '.o')
                os.makedirs(os.path.dirname(obj), exist_ok=True)
                run([cc, '-std=' + std, '-O2'] + STRICT + list(extra) +
                    ['-I' + c99, '-c', os.path.join(c99, src), '-o', obj])
                objs.append(obj)
    for obj in objs:
        undefined = set(l.split()[-1] for l in run(['nm', '-u', obj]).splitlines() if l.strip())
        bad = undefined & FORBIDDEN
        if bad:
            sys.exit('check-c99: %s references %s' % (obj, ', '.join(sorted(bad))))
    print('strict: %s compiles with %s as %s, no heap or setjmp'
          % (', '.join(sources), ' and '.join(c.split('-')[0] for c in compilers),
             ' and '.join(s.upper() for s in stds)))


def check_loops(path):
    text = open(path).read()
    loops = 0
    for line in text.splitlines():
        s = line.strip()
        if re.match(r'(while|do)\b', s) or re.search(r'\bgoto\b', s):
            sys.exit('check-c99: %s: a loop without a literal bound: %s' % (path, s))
        if s.startswith('for'):
            if not re.match(r'for \((\w+) = 0; \1 < \d+; \1\+\+\) \{$', s):
                sys.exit('check-c99: %s: a loop without a literal bound: %s' % (path, s))
            loops += 1
    print('loops: %d in the generated source, each with a literal bound' % loops)


def check_misra(c99, robot, sources, src_root):
    out = run(['cppcheck', '--addon=misra', '--std=c99', '-q', '--max-configs=1',
               '-I' + c99] +
              [os.path.join(c99, s) for s in sources])
    deviated = misra.check(
        'check-c99', out, c99,
        lambda f: '<robot>' + f[len(robot):] if f.startswith(robot + '.') else f,
        os.path.join(src_root, 'docs', 'C99.md'))
    print('misra: no violation in %s and the runtime headers (%d documented deviations)'
          % (', '.join(sources), deviated))


HARNESS_HEAD = r'''
#include "eigen/%(robot)s.h"
#include "c99/%(robot)s.h"
#include <cfenv>
#include <cmath>
#include <cstdio>
#include <random>

static int Failed = 0, FpFlags = 0;
static std::mt19937_64 G(20261215);
static double uni(double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(G);
}
template <class E, class C> static double diff(const E &e, const C &c) {
  double w = 0;
  for (int r = 0; r < int(e.rows()); ++r)
    for (int k = 0; k < int(e.cols()); ++k) {
      const double a = e(r, k), b = c.data[r * e.cols() + k];
      const double d = std::fabs(a - b) / std::fmax(1.0, std::fmax(std::fabs(a), std::fabs(b)));
      w = d > w || d != d ? d : w;
    }
  return w;
}
static double diff(double a, double b) {
  return std::fabs(a - b) / std::fmax(1.0, std::fmax(std::fabs(a), std::fabs(b)));
}
static void c_begin() { std::feclearexcept(FE_ALL_EXCEPT); }
static void c_end() { FpFlags |= std::fetestexcept(FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW); }
static void lim(int i, double &lo, double &hi) {
  lo = -3.1; hi = 3.1;
%(limits)s}
int main() {
  const %(robot)s::mc_config mc;
'''


def harness(robot, eigen_h, c_h, defs, samples, ik_targets, ilk):
    edecl, cdecl = {}, {}
    for line in eigen_h.splitlines():
        m = re.match(r'void (\w+)\(const mc_config &', line)
        if m and m.group(1) not in edecl:
            edecl[m.group(1)] = params(line)
    for line in c_h.splitlines():
        m = re.match(r'(?:void|ilk_ik_status) %s_(\w+)\(' % robot, line)
        if m:
            cdecl[m.group(1)] = params(line)
    limits = ''
    if '_joint_lower' in defs:
        limits = ('  if (%s_joint_has_limits[i]) { lo = %s_joint_lower[i]; hi = %s_joint_upper[i]; }\n'
                  % (robot, robot, robot))
    ns = robot + '::'

    def etype(t):
        t = t.replace('const ', '')
        return t if t.startswith('ilk::') or t == 'double' else ns + t
    code = [HARNESS_HEAD % {'robot': robot, 'limits': limits}]
    dofs = '%s::dofs_count' % robot
    checked = 0
    for name, ep in edecl.items():
        cp = cdecl.get(name)
        if cp is None:
            sys.exit('check-c99: no C99 solver %s_%s' % (robot, name))
        # Inputs: const references and scalars by value.
        ins = [p for p in ep[1:] if p[0].startswith('const ') or p[1] == '']
        outs = [p for p in ep[1:] if not (p[0].startswith('const ') or p[1] == '')]
        ik_pos = any(t == 'ilk::ik_pos_cfg' for t, _, _ in [(p[0].replace('const ', ''), 0, 0) for p in ins])
        ik_vel = any('ik_vel_dbg' in p[0] for p in outs)
        # Joint states of any size (a floating base's forces), vectors,
        # rotations, poses and twists (the base's arguments) and scalars.
        plain = all(p[0] in ('const joint_state', 'const ilk::vector3_t', 'const ilk::rot_m_t',
                             'const ilk::pose_t', 'const ilk::twist_t', 'double')
                    or p[0].startswith('const ilk::joint_state_t<')
                    for p in ins) and not ik_vel
        if plain and ins:
            code.append('  { // %s\n    double W = 0;\n    for (int S = 0; S < %d; ++S) {' % (name, samples))
            cins = []
            for k, (t, _, n) in enumerate(ins):
                if t == 'double':
                    code.append('      double e%d = uni(-3.1, 3.1), c%d = e%d;' % (k, k, k))
                    cins.append('c%d' % k)
                    continue
                code.append('      %s e%d; %s c%d;' % (etype(t), k, cp[k][0].replace('const ', ''), k))
                code.append('      for (int I = 0; I < int(e%d.size()); ++I) c%d.data[I] = e%d(I / e%d.cols(), I %% e%d.cols()) = uni(-3.1, 3.1);'
                            % (k, k, k, k, k))
                cins.append('&c%d' % k)
            for k, (t, _, n) in enumerate(outs):
                code.append('      %s eo%d; %s co%d;' % (etype(t), k, cp[len(ins) + k][0], k))
            code.append('      %s::%s(mc, %s);' % (robot, name, ', '.join(
                ['e%d' % k for k in range(len(ins))] + ['eo%d' % k for k in range(len(outs))])))
            code.append('      c_begin();\n      %s_%s(%s);\n      c_end();' % (robot, name, ', '.join(
                cins + ['&co%d' % k for k in range(len(outs))])))
            for k in range(len(outs)):
                code.append('      W = std::fmax(W, diff(eo%d, co%d));' % (k, k))
            code.append('    }\n    std::printf("%s: %d inputs, max relative difference %%.3g\\n", W);\n'
                        '    if (!(W <= 1e-13)) Failed = 1;\n  }' % (name, samples))
            checked += 1
        elif ik_pos:
            m = re.search(r'func @%s\(.*?\n(.*?)\n\}' % re.escape(name), ilk, re.S)
            fk = re.search(r'ik\.pos(?:\.lin|\.ang)? @([\w.]+)', m.group(1) if m else '')
            if not fk:
                continue
            fkname = fk.group(1).replace('.', '_')
            fkp = edecl[fkname]
            fkouts = [p for p in fkp[1:] if not p[0].startswith('const ')]
            pose = [k for k, p in enumerate(fkouts) if p[0] == 'ilk::pose_t'][0]
            code.append('  { // %s\n    double W = 0; int Same = 0, Conv = 0;\n'
                        '    for (int S = 0; S < %d; ++S) {' % (name, ik_targets))
            code.append('      %s::joint_state q, g; %s_joint_state cg, cq;' % (robot, robot))
            code.append('      for (unsigned I = 0; I < %s; ++I) { double lo, hi; lim(int(I), lo, hi);'
                        ' q(I) = uni(lo, hi); cg.data[I] = g(I) = uni(lo, hi); }' % dofs)
            decls = ['      %s f%d;' % (etype(t), k) for k, (t, _, _) in enumerate(fkouts)]
            code += decls
            code.append('      %s::%s(mc, q, %s);' % (robot, fkname, ', '.join('f%d' % k for k in range(len(fkouts)))))
            code.append('      const ilk::pose_t &T = f%d;' % pose)
            code.append('      ilk_pose_t cT; ilk_vec3_t cp; ilk_rot_t cr;\n'
                        '      for (int I = 0; I < 16; ++I) cT.data[I] = T(I / 4, I % 4);\n'
                        '      for (int I = 0; I < 3; ++I) cp.data[I] = T(I, 3);\n'
                        '      for (int I = 0; I < 9; ++I) cr.data[I] = T(I / 3, I % 3);\n'
                        '      ilk::vector3_t ep = ilk::position(T); ilk::rot_m_t er = ilk::rotation(T);')
            eargs, cargs = [], []
            for t, _, n in ins[1:]:
                t = t.replace('const ', '')
                eargs.append({'ilk::vector3_t': 'ep', 'ilk::rot_m_t': 'er', 'ilk::pose_t': 'T'}.get(t, 'g'))
                cargs.append({'ilk::vector3_t': '&cp', 'ilk::rot_m_t': '&cr', 'ilk::pose_t': '&cT'}.get(t, '&cg'))
            code.append('      ilk::ik_pos_cfg cfg; ilk::ik_pos_dbg dbg; ilk_ik_pos_cfg ccfg; ilk_ik_pos_dbg cdbg;\n'
                        '      ilk_ik_pos_cfg_init(&ccfg);\n      %s::joint_state sol;' % robot)
            code.append('      %s::%s(mc, cfg, %s, sol, dbg);' % (robot, name, ', '.join(eargs)))
            code.append('      c_begin();\n      const ilk_ik_status St = %s_%s(&ccfg, %s, &cq, &cdbg);\n      c_end();'
                        % (robot, name, ', '.join(cargs)))
            code.append('      Same += int(St) == int(dbg.status) && int(cdbg.status) == int(dbg.status);\n'
                        '      Conv += St == ILK_IK_CONVERGED;\n'
                        '      for (unsigned I = 0; I < %s; ++I) W = std::fmax(W, std::fabs(sol(I) - cq.data[I]));'
                        % dofs)
            code.append('    }\n    std::printf("%s: %d targets, %%d converged, same status %%d, max solution difference %%.3g\\n", Conv, Same, W);\n'
                        '    if (!(W <= 1e-9) || Same != %d) Failed = 1;\n  }' % (name, ik_targets, ik_targets))
            checked += 1
        elif ik_vel:
            code.append('  { // %s\n    double W = 0;\n    for (int S = 0; S < %d; ++S) {' % (name, ik_targets))
            eargs, cargs = [], []
            for k, (t, _, n) in enumerate(ins):
                t = t.replace('const ', '')
                if t == 'joint_state':
                    code.append('      %s::joint_state a%d; %s_joint_state b%d;\n'
                                '      for (unsigned I = 0; I < %s; ++I) b%d.data[I] = a%d(I) = uni(-3.1, 3.1);'
                                % (robot, k, robot, k, dofs, k, k))
                else:
                    code.append('      %s a%d; %s b%d;\n      for (int I = 0; I < int(a%d.size()); ++I) b%d.data[I] = a%d(I) = uni(-1, 1);'
                                % (etype(t), k, cp[k][0].replace('const ', ''), k, k, k, k))
                eargs.append('a%d' % k)
                cargs.append('&b%d' % k)
            code.append('      %s::joint_state e; %s_joint_state c; ilk::ik_vel_dbg ed; ilk_ik_vel_dbg cd;' % (robot, robot))
            code.append('      %s::%s(mc, %s, e, &ed);' % (robot, name, ', '.join(eargs)))
            code.append('      c_begin();\n      %s_%s(%s, &c, &cd);\n      c_end();' % (robot, name, ', '.join(cargs)))
            code.append('      for (unsigned I = 0; I < %s; ++I) W = std::fmax(W, diff(e(I), c.data[I]));' % dofs)
            code.append('    }\n    std::printf("%s: %d inputs, max relative difference %%.3g\\n", W);\n'
                        '    if (!(W <= 1e-9)) Failed = 1;\n  }' % (name, ik_targets))
            checked += 1
    code.append('  if (FpFlags) { std::printf("floating-point exceptions raised: %#x\\n", FpFlags); Failed = 1; }\n'
                '  std::printf("%s\\n", Failed ? "FAILED" : "agreement: all solvers agree");\n'
                '  return Failed;\n}\n')
    return '\n'.join(code), checked


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--work', required=True)
    ap.add_argument('--model', required=True)
    ap.add_argument('--query')
    ap.add_argument('--opt', default='O2')
    ap.add_argument('--samples', type=int, default=1000)
    ap.add_argument('--ik-targets', type=int, default=1000)
    ap.add_argument('--runtime-include', required=True)
    ap.add_argument('--eigen-include', required=True)
    ap.add_argument('--src', required=True)
    ap.add_argument('--misra', action='store_true')
    ap.add_argument('--strict', action='store_true')
    ap.add_argument('--cxx', default='c++')
    ap.add_argument('--cc', default='cc')
    args = ap.parse_args()

    work = os.path.abspath(args.work)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    query = args.query
    if not query and args.model.endswith('.urdf'):
        query = os.path.join(work, 'query.dtdsl')
        with open(query, 'w') as f:
            f.write(urdf_query(args.model))
    eigen, c99, ilk = (os.path.join(work, n) for n in ('eigen', 'c99', 'm.ilk'))
    run(['ilkc', args.model] + ([query] if query else []) +
        ['-' + args.opt, '-o', eigen, '--emit-ilk', ilk])
    run(['ilk-translate', '--emit-c99', ilk, '-o', c99])
    robot = re.search(r'^const unsigned int (\w+)_dofs_count', open(
        [os.path.join(c99, f) for f in os.listdir(c99)
         if f.endswith('.c') and not f.endswith('_batch.c')][0]).read(), re.M).group(1)
    sources = [robot + '.c'] + (['ilk/ilk_ik.c'] if os.path.exists(os.path.join(c99, 'ilk', 'ilk_ik.c')) else [])
    if args.strict:
        check_strict(work, c99, sources[:1])
        # The batch entry points, whose kernels compile three times (one per
        # ISA): the same warnings with omp simd (gcc) and without (clang).
        check_strict(work, c99, [robot + '_batch.c'], ['-fopenmp-simd', '-DILK_OPENMP_SIMD'],
                     compilers=('gcc',), stds=('c99',))
        check_strict(work, c99, [robot + '_batch.c'], compilers=('clang-14',), stds=('c99',))
        check_loops(os.path.join(c99, robot + '.c'))
    if args.misra:
        check_misra(c99, robot, sources[:1], args.src)

    text, checked = harness(robot, open(os.path.join(eigen, robot + '.h')).read(),
                            open(os.path.join(c99, robot + '.h')).read(),
                            open(os.path.join(c99, 'robot-defs.h')).read(),
                            args.samples, args.ik_targets, open(ilk).read())
    if checked == 0:
        sys.exit('check-c99: no solver to compare')
    h = os.path.join(work, 'agree.cpp')
    with open(h, 'w') as f:
        f.write(text)
    objs = []
    for src in sources:
        obj = os.path.join(work, 'c_' + src.replace('/', '_') + '.o')
        run([args.cc, '-std=c99', '-O2', '-ffp-contract=off', '-I' + c99, '-c',
             os.path.join(c99, src), '-o', obj])
        objs.append(obj)
    exe = os.path.join(work, 'agree')
    # -O1: the same IEEE arithmetic as -O2 (no contraction, no fast-math) in
    # 80 % of the compile time of the Eigen reference package.
    run([args.cxx, '-std=c++14', '-O1', '-ffp-contract=off', '-I' + work,
         '-I' + args.runtime_include, '-I' + args.eigen_include, '-DEIGEN_NO_DEBUG',
         h, os.path.join(eigen, robot + '.cpp')] + objs + ['-o', exe, '-lm'])
    print(run([exe]).strip())


if __name__ == '__main__':
    main()
