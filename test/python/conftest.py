"""Fixtures of the Python tests (docs/Python.md): the robots, their
generated Python packages (``ilkc --target python``) and their compiled
modules (``ilkc --python``), all built once per session inside pytest's
temporary directory (``--basetemp``, in the build tree under ctest).

Environment: ILK_TOOLS_DIR (ilkc), ILK_RUNTIME_CMAKE_DIR (the runtime's CMake
package), ILK_SHARED_DATA (../shared/data; robots missing there are skipped).
"""
import importlib
import os
import subprocess
import sys

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
TOOLS = os.environ.get('ILK_TOOLS_DIR', os.path.join(ROOT, 'build', 'bin'))
RUNTIME = os.environ.get('ILK_RUNTIME_CMAKE_DIR',
                         os.path.join(ROOT, 'runtime', 'cmake'))
DATA = os.environ.get('ILK_SHARED_DATA',
                      os.path.join(os.path.dirname(ROOT), 'shared', 'data'))
sys.path.insert(0, os.path.join(ROOT, 'runtime', 'python'))

#: name -> (model, query, extra ilkc arguments); names are the packages'
#: --namespace, so two robots called ur5 do not meet.
ROBOTS = {
    'ur5': ('examples/ur5/ur5.kindsl', 'examples/ur5/ur5.dtdsl',
            ['--joint-limits', 'examples/ur5/ur5-joint-limits.yaml']),
    'fancy': ('@robcogen/fancy.kindsl', 'test/lit/CodeGen/Inputs/fancy.dtdsl',
              []),
    'branched': ('examples/branched/branched.kindsl',
                 'examples/branched/branched.dtdsl', []),
}
for _urdf, _name in (('panda', 'panda'), ('iiwa14_no_collision', 'iiwa14'),
                     ('solo12', 'solo12'), ('talos_reduced', 'talos'),
                     ('kinova', 'kinova'), ('baxter', 'baxter'),
                     ('ur5_robot', 'ur5_urdf'),
                     ('double_pendulum_continuous', 'pendulum')):
    _q = 'test/python/queries/' + _urdf
    ROBOTS[_name] = ('@robots/%s.urdf' % _urdf,
                     _q + ('.yaml' if os.path.exists(
                         os.path.join(ROOT, _q + '.yaml')) else '.dtdsl'), [])


#: The robots whose C++ package is compiled (--python) and compared with
#: the generated code. Each costs ~12 s of CPU; the other shared robots are
#: checked against PyKDL and finite differences (test_forward_vs_kdl).
CPP_ROBOTS = ['ur5', 'fancy', 'branched', 'panda', 'iiwa14', 'solo12']


def model_path(spec):
    """A model or query path: '@dir/file' is in ../shared/data."""
    if spec.startswith('@'):
        return os.path.join(DATA, spec[1:])
    return os.path.join(ROOT, spec)


def available(name):
    return os.path.exists(model_path(ROBOTS[name][0]))


def run(cmd, **kw):
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       universal_newlines=True, **kw)
    if r.returncode != 0:
        raise RuntimeError('%s failed:\n%s' % (' '.join(cmd), r.stdout))
    return r.stdout


class Packages:
    """The generated packages of every available robot: ``py(name)`` the
    Python package, ``cpp(name)`` the compiled module of the C++ one."""

    def __init__(self, base):
        self.base = base
        self.names = [n for n in ROBOTS if available(n)]
        py_dir = os.path.join(base, 'py')
        cpp_dir = os.path.join(base, 'cpp')
        os.makedirs(py_dir)
        os.makedirs(cpp_dir)
        ilkc = os.path.join(TOOLS, 'ilkc')
        top = ['cmake_minimum_required(VERSION 3.16)',
               'project(ilk_python_tests CXX)']
        for n in self.names:
            model, query, extra = ROBOTS[n]
            args = [ilkc, model_path(model), model_path(query),
                    '--namespace', n] + [
                        a if a.startswith('-') else model_path(a)
                        for a in extra]
            run(args + ['--target', 'python', '-o', os.path.join(py_dir, n)])
            if n in CPP_ROBOTS:
                run(args + ['--python', '-o', os.path.join(cpp_dir, n)])
                top.append('add_subdirectory(%s)' % n)
        with open(os.path.join(cpp_dir, 'CMakeLists.txt'), 'w') as f:
            f.write('\n'.join(top) + '\n')
        # One build of every package's module. -O1 and one ISA: these
        # builds check numbers, bench/ measures speed.
        build = os.path.join(cpp_dir, 'build')
        run(['cmake', '-S', cpp_dir, '-B', build, '-DCMAKE_BUILD_TYPE=None',
             '-DCMAKE_CXX_FLAGS=-O1 -DILK_BATCH_NO_DISPATCH',
             '-DPython3_EXECUTABLE=' + sys.executable,
             '-Dilk-runtime_DIR=' + RUNTIME])
        run(['cmake', '--build', build, '-j', str(os.cpu_count() or 2)] +
            ['--target'] + ['%s_cpp' % n for n in self.names
                            if n in CPP_ROBOTS])
        self.build = build
        sys.path.insert(0, py_dir)
        for n in self.names:
            sys.path.insert(0, os.path.join(build, n))
        self.cpp_source = cpp_dir

    def py(self, name):
        if name not in self.names:
            pytest.skip('%s is not in %s' % (name, DATA))
        return importlib.import_module(name)

    def cpp(self, name):
        assert name in CPP_ROBOTS, name
        if name not in self.names:
            pytest.skip('%s is not in %s' % (name, DATA))
        return importlib.import_module(name + '_cpp')


@pytest.fixture(scope='session')
def packages(tmp_path_factory):
    return Packages(str(tmp_path_factory.mktemp('packages')))
