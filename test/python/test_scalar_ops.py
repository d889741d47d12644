"""The Python back end's scalar ops against Python's math module, on NumPy
arrays and PyTorch tensors (docs/Python.md): a module written in ILK,
translated with ilk-translate --emit-python."""
import importlib
import math
import os
import subprocess
import sys

import numpy as np
import pytest
import torch

from conftest import TOOLS

MODULE = """module @scalar_ops {
  frame @base
  func @f(%x: f64) -> (ac: f64, half: f64) {
    %ac = acos %x : f64
    %h = const 0.5 : f64
    %half = acos %h : f64
    return %ac, %half
  }
}
"""


@pytest.fixture(scope='module')
def scalar_ops(tmp_path_factory):
    d = tmp_path_factory.mktemp('scalar_ops')
    src = d / 'scalar_ops.ilk'
    src.write_text(MODULE)
    subprocess.run([os.path.join(TOOLS, 'ilk-translate'), '--emit-python',
                    str(src), '-o', str(d / 'scalar_ops')], check=True)
    sys.path.insert(0, str(d))
    try:
        yield importlib.import_module('scalar_ops')
    finally:
        sys.path.remove(str(d))


# acos matches math.acos to 2 ulp on [-1, 1] and is NaN outside, for both
# array libraries.
@pytest.mark.parametrize('lib', ['numpy', 'torch'])
def test_acos(scalar_ops, lib):
    xs = [-1.0, -0.999, -0.5, -1e-9, 0.0, 0.3, 0.5, 0.7071067811865476,
          0.999999, 1.0]
    x = np.array(xs + [1.5, -2.0])
    if lib == 'torch':
        x = torch.tensor(x, dtype=torch.float64)
    with np.errstate(invalid='ignore'):
        r = scalar_ops.f(x)
    ac = np.asarray(r[0] if isinstance(r, tuple) else r.ac)
    half = np.asarray(r[1] if isinstance(r, tuple) else r.half)
    for i, v in enumerate(xs):
        want = math.acos(v)
        assert abs(ac[i] - want) <= 2 * math.ulp(want), (v, ac[i], want)
    assert np.isnan(ac[-2]) and np.isnan(ac[-1])
    assert abs(float(half.reshape(-1)[0]) - math.pi / 3) <= 2 * math.ulp(1.0)
