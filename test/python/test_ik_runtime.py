"""Tests of runtime/python/_ilk_ik.py, the IK runtime of the generated Python
packages, against sources independent of it: closed forms of rotation
vectors, SplitMix64 values printed by the C++ runtime's rng.h, NumPy's
pseudo-inverse, the damping rule of docs/IK.md worked out by hand, and a
hand-written 3R arm. Run with `python3 -m pytest test/python`.
"""
import math
import os
import sys

import numpy as np
import pytest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                os.pardir, os.pardir, "runtime", "python"))
import _ilk_ik as ik  # noqa: E402

RNG_SEED = 20261223


def rodrigues(axis, angle):
    """exp([axis]x angle) for unit axis (n, 3), angles (n,)."""
    K = np.zeros((len(axis), 3, 3))
    K[:, 0, 1], K[:, 0, 2], K[:, 1, 2] = -axis[:, 2], axis[:, 1], -axis[:, 0]
    K = K - np.swapaxes(K, 1, 2)
    s, c = np.sin(angle)[:, None, None], np.cos(angle)[:, None, None]
    return np.eye(3) + s * K + (1 - c) * (K @ K)


def unit(v):
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def orientation_error(Rd, Ra):
    return ik.orientation_error(np, Rd, Ra)


# --- Rotation vectors ---------------------------------------------------------


def test_rotation_vector_matches_axis_angle():
    rng = np.random.default_rng(RNG_SEED)
    n = 2000
    axis = unit(rng.normal(size=(n, 3)))
    angle = rng.uniform(0, math.pi, n)
    angle[:5] = [1e-9, 1e-4, math.pi - 1e-9, math.pi - 1e-5, 2.0]
    R = rodrigues(axis, angle)
    Ra = rodrigues(unit(rng.normal(size=(n, 3))), rng.uniform(0, 3, n))
    # Rd = R Ra: the error that takes Ra to Rd is R.
    e = orientation_error(R @ Ra, Ra)
    np.testing.assert_allclose(e, axis * angle[:, None], rtol=0, atol=1e-9)
    # Away from pi the closed form is well conditioned: much tighter.
    away = angle < 3.0
    np.testing.assert_allclose(e[away], (axis * angle[:, None])[away],
                               rtol=0, atol=1e-13)


def test_rotation_vector_exact_at_pi():
    rng = np.random.default_rng(RNG_SEED + 1)
    axis = unit(rng.normal(size=(500, 3)))
    axis[:3] = np.eye(3)
    # R = 2 a a^T - I: a half turn about a, built without trigonometry.
    R = 2 * axis[:, :, None] * axis[:, None, :] - np.eye(3)
    e = orientation_error(R, np.broadcast_to(np.eye(3), R.shape).copy())
    np.testing.assert_allclose(np.linalg.norm(e, axis=1), math.pi,
                               rtol=0, atol=1e-12)
    # +-a both are the half turn; either way parallel to a.
    np.testing.assert_allclose(np.abs(np.sum(e * axis, axis=1)), math.pi,
                               rtol=0, atol=1e-12)
    e0 = orientation_error(np.diag([1.0, -1.0, -1.0]), np.eye(3))
    np.testing.assert_allclose(e0, [math.pi, 0, 0], rtol=0, atol=1e-15)
    assert np.all(orientation_error(np.eye(3), np.eye(3)) == 0)


# --- SplitMix64 ---------------------------------------------------------------

# Printed by a program on ilk/runtime/rng.h: Rng(seed).next() four times, and
# Rng(1 ^ 0x5DEECE66D).uniform(-2, 3) four times (ik_pos_solve's generator
# with the default seed).
SPLITMIX = {
    1: [10451216379200822465, 13757245211066428519, 17911839290282890590,
        8196980753821780235],
    0: [16294208416658607535, 7960286522194355700, 487617019471545679,
        17909611376780542444],
    2**64 - 1: [16490336266968443936, 16834447057089888969,
                4048727598324417001, 7862637804313477842],
    1 ^ 0x5DEECE66D: [2356989601475004189, 5331918293865671749,
                      2010107843054164608, 3788180132225485895],
}
UNIFORM_M2_3 = [-1.3611366883887648, -0.55478065056890902, -1.4551591774076309,
                -0.97321171771867609]


def test_splitmix64_matches_cpp():
    for seed, values in SPLITMIX.items():
        assert ik.splitmix64(seed, 4) == values
    state = np.full(3, 1 ^ 0x5DEECE66D, dtype=np.uint64)
    got = [-2.0 + (3.0 - -2.0) * ik._splitmix_uniform(state) for _ in range(4)]
    for g, want in zip(got, UNIFORM_M2_3):
        assert np.all(g == want)


# --- A 3R arm (base yaw, shoulder and elbow pitch) --------------------------

A_LEN, B_LEN, H = 1.0, 0.8, 0.3


def _cat(xp, arrays, axis):
    return np.concatenate(arrays, axis) if xp is np else xp.cat(arrays, axis)


def _cross(xp, a, b):
    return np.cross(a, b) if xp is np else xp.cross(a, b, dim=1)


def arm_fk(xp):
    """fk(q) -> (T, J) of the 3R arm, in namespace xp."""
    def fk(q):
        q0, q1, q2 = q[:, 0], q[:, 1], q[:, 2]
        c0, s0 = xp.cos(q0), xp.sin(q0)
        c1, s1 = xp.cos(q1), xp.sin(q1)
        c12, s12 = xp.cos(q1 + q2), xp.sin(q1 + q2)
        r = A_LEN * c1 + B_LEN * c12
        p = xp.stack([r * c0, r * s0, H + A_LEN * s1 + B_LEN * s12], 1)
        zero, one = 0 * q0, 0 * q0 + 1
        # R = Rz(q0) Ry(-(q1 + q2))
        R = xp.stack([xp.stack([c0 * c12, -s0, -c0 * s12], 1),
                      xp.stack([s0 * c12, c0, -s0 * s12], 1),
                      xp.stack([s12, zero, c12], 1)], 1)
        bottom = xp.stack([zero, zero, zero, one], 1)[:, None, :]
        pose = _cat(xp, [_cat(xp, [R, p[:, :, None]], 2), bottom], 1)
        w0 = xp.stack([zero, zero, one], 1)
        w1 = xp.stack([s0, -c0, zero], 1)  # both pitch axes
        o1 = xp.stack([zero, zero, zero + H], 1)
        o2 = o1 + A_LEN * xp.stack([c1 * c0, c1 * s0, s1], 1)
        lin = [_cross(xp, w0, p), _cross(xp, w1, p - o1),
               _cross(xp, w1, p - o2)]
        J = _cat(xp, [xp.stack([w0, w1, w1], 2), xp.stack(lin, 2)], 1)
        return pose, J
    return fk


FK = arm_fk(np)
LO, HI = [-2.5, -1.0, 0.2], [2.5, 2.0, 2.6]


def test_arm_fixture_jacobian():
    q = np.random.default_rng(RNG_SEED).uniform(LO, HI, (20, 3))
    T, J = FK(q)
    h = 1e-6
    for i in range(3):
        dq = np.zeros(3)
        dq[i] = h
        Tp, _ = FK(q + dq)
        Tm, _ = FK(q - dq)
        dT = (Tp - Tm) / (2 * h)
        np.testing.assert_allclose(J[:, 3:, i], dT[:, :3, 3], atol=1e-8)
        W = dT[:, :3, :3] @ np.swapaxes(T[:, :3, :3], 1, 2)
        w = np.stack([W[:, 2, 1], W[:, 0, 2], W[:, 1, 0]], 1)
        np.testing.assert_allclose(J[:, :3, i], w, atol=1e-8)


def targets(n, seed):
    """Reachable targets (the FK of configurations within the limits)."""
    q = np.random.default_rng(seed).uniform(LO, HI, (n, 3))
    T, _ = FK(q)
    return T[:, :3, 3].copy(), T[:, :3, :3].copy()


def solve(space, p, R, guess, cfg=None, lo=LO, hi=HI, xp=np, fk=None):
    return ik.ik_pos(xp, fk or arm_fk(xp), space, p, R, guess, [0, 1, 2],
                     lo, hi, cfg or ik.IKPosConfig())


def errors(q, p, R):
    T, _ = FK(q)
    pe = np.linalg.norm(T[:, :3, 3] - p, axis=1)
    oe = np.linalg.norm(orientation_error(R, T[:, :3, :3]), axis=1)
    return pe, oe


# --- Position IK ----------------------------------------------------------------


@pytest.mark.parametrize("space", ["linear", "pose"])
def test_pos_converges_within_limits(space):
    p, R = targets(300, RNG_SEED + 2)
    guess = np.broadcast_to(0.5 * (np.array(LO) + np.array(HI)), (300, 3))
    q, d = solve(space, p, R, guess)
    assert np.all(d.status == ik.CONVERGED)
    assert np.all((q >= LO) & (q <= HI))
    pe, oe = errors(q, p, R)
    assert np.all(pe <= 1e-6)
    if space == "pose":
        assert np.all(oe <= 1e-6)
    np.testing.assert_allclose(d.pos_error, pe, rtol=0, atol=1e-12)
    np.testing.assert_allclose(d.or_error, oe if space == "pose" else 0,
                               rtol=0, atol=1e-12)
    T, _ = FK(q)
    assert np.array_equal(d.actual_pos, T[:, :3, 3])
    assert np.array_equal(d.actual_or, T[:, :3, :3])
    assert d.status.dtype == np.int64 and d.iter_count.shape == (300,)


def test_pos_numpy_and_torch_agree():
    torch = pytest.importorskip("torch")
    p, R = targets(200, RNG_SEED + 3)
    guess = np.zeros((200, 3)) + [0.0, 0.5, 1.0]
    qn, dn = solve("pose", p, R, guess)
    qt, dt = solve("pose", torch.from_numpy(p), torch.from_numpy(R),
                   torch.from_numpy(guess), xp=torch)
    assert isinstance(qt, torch.Tensor) and qt.dtype == torch.float64
    assert np.array_equal(dn.status, dt.status.numpy())
    assert np.all(dn.status == ik.CONVERGED)
    # The two namespaces' sin, cos and atan2 differ in the last bits.
    np.testing.assert_allclose(qt.numpy(), qn, rtol=0, atol=1e-12)
    np.testing.assert_allclose(dt.actual_or.numpy(), dn.actual_or, atol=1e-12)


def test_pos_deterministic_and_batch_independent():
    p, R = targets(40, RNG_SEED + 4)
    guess = np.random.default_rng(1).uniform(-3, 3, (40, 3))
    cfg = ik.IKPosConfig(max_iter=60, stall_iter=2, seed=99)
    q1, d1 = solve("pose", p, R, guess, cfg)
    q2, d2 = solve("pose", p, R, guess, cfg)
    assert np.array_equal(q1, q2)
    for f in ("status", "iter_count", "restarts", "pos_error", "or_error",
              "actual_or"):
        assert np.array_equal(getattr(d1, f), getattr(d2, f))
    assert d1.restarts.max() > 0
    # Each target of a batch is solved as if alone.
    for i in range(0, 40, 7):
        qi, di = solve("pose", p[i:i + 1], R[i:i + 1], guess[i:i + 1], cfg)
        assert np.array_equal(qi[0], q1[i])
        assert di.status[0] == d1.status[i]
        assert di.iter_count[0] == d1.iter_count[i]


def test_one_configuration_keeps_no_row_stride():
    # A (1, 3) batch's columns get unit strides: NumPy keeps a stride of 24
    # bytes on a one-element column, and its SIMD sin, cos and arctan2 fall
    # back to libm (other roundings) when such a column's span reaches the
    # output's memory, which made a target solved alone differ from the same
    # target in a batch on some machines.
    import _ilk  # noqa: E402
    q = np.arange(3.0).reshape(1, 3)
    cols = ik._Ops(np, q).columns(q)
    assert [cols[:, j].strides for j in range(3)] == [(8,)] * 3
    assert np.array_equal(cols, q)
    elems = _ilk.elements(np, q, 1)
    assert [e.strides for e in elems] == [(8,)] * 3
    assert [e[0] for e in elems] == [0.0, 1.0, 2.0]


def test_pos_torch_deterministic():
    torch = pytest.importorskip("torch")
    p, R = targets(30, RNG_SEED + 5)
    args = (torch.from_numpy(p), torch.from_numpy(R),
            torch.zeros((30, 3), dtype=torch.float64))
    cfg = ik.IKPosConfig(max_iter=80, stall_iter=2)
    q1, d1 = solve("pose", *args, cfg=cfg, xp=torch)
    q2, d2 = solve("pose", *args, cfg=cfg, xp=torch)
    assert torch.equal(q1, q2) and torch.equal(d1.status, d2.status)


def test_restarts_draw_the_cpp_sequence():
    # stall_iter = 1 with a damping that takes no real step (the step is
    # about 1e-11) restarts after the first iteration: the third FK call
    # is at the first draw of Rng(seed ^ 0x5DEECE66D).uniform per coordinate
    # (here one unbounded coordinate: one turn around its guess).
    calls = []

    def fk(q):
        calls.append(np.array(q))
        return FK(q)

    lo, hi = [-2.0, -math.inf, 0.2], [3.0, math.inf, 2.6]
    p = np.array([[5.0, 0.0, 0.0]] * 4)  # out of reach: never converges
    guess = np.array([[0.0, 0.25, 1.0]] * 4)
    ik.ik_pos(np, fk, "linear", p, None, guess, [0, 1, 2], lo, hi,
              ik.IKPosConfig(stall_iter=1, ls_damping=5e11, max_iter=1,
                             seed=1))
    u = [(x >> 11) / 2.0**53 for x in SPLITMIX[1 ^ 0x5DEECE66D][:3]]
    want = [-2.0 + (3.0 - -2.0) * u[0],
            (0.25 - math.pi) + ((0.25 + math.pi) - (0.25 - math.pi)) * u[1],
            0.2 + (2.6 - 0.2) * u[2]]
    assert np.array_equal(calls[2], np.array([want] * 4))
    assert want[0] == UNIFORM_M2_3[0]


# Printed by a program running ik.h's ik_pos_solve on the same arm (the same
# formulas in C++): (case, target, status, iterations, restarts, q). The
# trajectories, restarts and active sets must be the C++ ones; q agrees to
# the last bits up to the namespaces' sin and cos (with NumPy's libm paths,
# NPY_DISABLE_CPU_FEATURES=AVX512_SKX, to the bit).
CPP_3R = [
    (0, 0, 0, 3, 0, [0.30000003532405461, 0.39999905064549107, 1.1000013807062765]),
    (0, 1, 0, 18, 2, [-1.9999999730697087, 1.5000000587481324, 2.2000003796875744]),
    (0, 2, 0, 29, 3, [2.3999999941235641, -0.80000022814061533, 0.500000416339203]),
    (0, 3, 0, 5, 0, [0.9999999999975504, 1.8999999920572199, 0.30000001277084798]),
    (0, 4, 0, 17, 1, [-1.1999999999983171, -7.37307539309018e-11, 2.500000000071219]),
    (0, 5, 0, 14, 1, [-7.0698156396265411e-10, -0.9000000018553509, 1.7000000025879889]),
    (1, 0, 0, 7, 0, [0.29999998215190077, 0.39999983172117765, 1.1000002899121186]),
    (1, 1, 0, 6, 0, [-2.0000000001435567, 1.499999999881114, 2.2000000001496369]),
    (1, 2, 0, 10, 0, [2.4000000000000035, -0.80000000016111539, 0.50000000035928416]),
    (1, 3, 0, 11, 0, [0.99999999997242828, 1.8999999049146128, 0.30000021336231003]),
    (1, 4, 0, 10, 0, [-1.1999999926942266, 6.8571900146611022e-09, 2.5000000047955622]),
    (1, 5, 0, 6, 0, [0, -0.90000000001949776, 1.7000000000290536]),
    (2, 0, 0, 5, 0, [0.29999999999999999, 0.39999999983767842, 1.1000000002354742]),
    (2, 1, 1, 80, 12, [-0.5, 1, 1.5]),
    (2, 2, 1, 80, 15, [0.5, 0, 0.5]),
    (2, 3, 1, 80, 13, [0.5, 1, 1.4134961399676533]),
    (2, 4, 1, 80, 10, [-0.5, 0.74256281029609827, 1.5]),
    (2, 5, 1, 80, 16, [1.3032731211713649e-05, 0, 0.58297534437711729]),
    (3, 0, 0, 3, 0, [0.30000003532405461, 0.39999905064549107, 1.1000013807062765]),
    (3, 1, 0, 6, 0, [4.283185307675212, 1.4999999998655489, 2.2000000039372392]),
    (3, 2, 0, 9, 0, [-3.8831853071795868, -0.80000000000558802, 0.50000000000935318]),
    (3, 3, 0, 5, 0, [0.9999999999975504, 1.8999999920572199, 0.30000001277084798]),
    (3, 4, 0, 6, 0, [5.0831853071786535, -2.5014049699552025e-11, 2.500000000022673]),
    (3, 5, 0, 14, 0, [5.3131233295894224e-16, -0.89999999999824365, 1.7000000000165438]),
    (4, 0, 0, 5, 0, [0.30000000003076355, 0.39999962747828927, 1.1000005345055734]),
    (4, 1, 1, 60, 3, [-0.5, 1, 1.5]),
    (4, 2, 1, 60, 3, [0.5, 0, 0.5]),
    (4, 3, 1, 60, 3, [0.5, 1, 1.4138581820531091]),
    (4, 4, 1, 60, 3, [-0.5, 0.74467770784380694, 1.5]),
    (4, 5, 1, 60, 3, [5.3162726807613604e-23, 0, 0.58134407776715002]),
]
CPP_3R_TARGETS = [[0.3, 0.4, 1.1], [-2.0, 1.5, 2.2], [2.4, -0.8, 0.5],
                  [1.0, 1.9, 0.3], [-1.2, 0.0, 2.5], [0.0, -0.9, 1.7]]
CPP_3R_GUESSES = [[0.0, 0.5, 1.4], [2.0, -0.5, 2.0], [-3.0, 3.0, 0.0]]
CPP_3R_CASES = [
    # space, lo, hi, IKPosConfig fields (the rest default)
    ("pose", [-2.5, -1.0, 0.2], [2.5, 2.0, 2.6], {}),
    ("linear", [-2.5, -1.0, 0.2], [2.5, 2.0, 2.6], {}),
    ("pose", [-0.5, 0.0, 0.5], [0.5, 1.0, 1.5],  # the limits bite
     dict(max_iter=80, stall_iter=2, max_step=0.4, seed=7)),
    ("pose", [-math.inf, -1.0, -math.inf], [math.inf, 2.0, math.inf],
     dict(max_iter=300, stall_iter=1, seed=12345)),
    ("pose", [-0.5, 0.0, 0.5], [0.5, 1.0, 1.5],
     dict(max_iter=60, stall_iter=2, max_step=0.4, seed=7, max_restarts=3,
          ls_damping=0.1)),
]


@pytest.mark.parametrize("xp_name", ["numpy", "torch"])
def test_pos_matches_cpp_runtime(xp_name):
    if xp_name == "torch":
        xp = pytest.importorskip("torch")
        conv = xp.from_numpy
    else:
        xp, conv = np, np.asarray
    T, _ = FK(np.array(CPP_3R_TARGETS))
    for c, (space, lo, hi, fields) in enumerate(CPP_3R_CASES):
        guess = np.array([CPP_3R_GUESSES[(c + k) % 3] for k in range(6)])
        cfg = ik.IKPosConfig(**fields)
        q, d = solve(space, conv(T[:, :3, 3].copy()), conv(T[:, :3, :3].copy()),
                     conv(guess), cfg, lo, hi, xp=xp)
        q = np.asarray(q)
        got = [(int(d.status[k]), int(d.iter_count[k]), int(d.restarts[k]))
               for k in range(6)]
        want = [r[2:5] for r in CPP_3R if r[0] == c]
        assert got == want, (c, space)
        # Where a budget ended, the best configuration can lie in a flat
        # valley that amplifies the last bits of sin and cos.
        tol = [1e-12 if r[2] == ik.CONVERGED else 1e-6
               for r in CPP_3R if r[0] == c]
        err = np.abs(q - [r[5] for r in CPP_3R if r[0] == c]).max(axis=1)
        assert np.all(err <= tol), (c, err)


def test_pos_solves_only_its_coordinates():
    # The arm as coordinates 3, 1, 4 of a 5-coordinate state: the others keep
    # the guess, and the solve is the 3-coordinate one to the bit.
    coords = [3, 1, 4]

    def fk5(q):
        return FK(np.stack([q[:, 3], q[:, 1], q[:, 4]], 1))

    p, R = targets(20, RNG_SEED + 9)
    g3 = np.random.default_rng(3).uniform(LO, HI, (20, 3))
    g5 = np.zeros((20, 5)) + [7.0, 0, -9.0, 0, 0]
    g5[:, coords] = g3
    cfg = ik.IKPosConfig(max_iter=100)
    q3, d3 = solve("pose", p, R, g3, cfg)
    q5, d5 = ik.ik_pos(np, fk5, "pose", p, R, g5, coords, LO, HI, cfg)
    assert np.array_equal(q5[:, coords], q3)
    assert np.all(q5[:, 0] == 7.0) and np.all(q5[:, 2] == -9.0)
    assert np.array_equal(d5.status, d3.status)


def test_pos_limits_respected_and_guess_clamped():
    p, R = targets(200, RNG_SEED + 6)  # many unreachable within these limits
    lo, hi = [-0.5, 0.0, 0.5], [0.5, 1.0, 1.5]
    guess = np.random.default_rng(2).uniform(-4, 4, (200, 3))
    q, d = solve("pose", p, R, guess, ik.IKPosConfig(max_iter=100), lo, hi)
    assert np.all((q >= lo) & (q <= hi))
    assert set(np.unique(d.status)) <= {ik.CONVERGED, ik.ITERATION_BUDGET,
                                        ik.SINGULAR}
    assert np.any(d.status != ik.CONVERGED) and np.any(d.status == 0)
    q0, d0 = solve("pose", p, R, guess, ik.IKPosConfig(max_iter=0), lo, hi)
    assert np.array_equal(q0, np.clip(guess, lo, hi))
    assert np.all(d0.iter_count == 0)


def test_pos_statuses():
    p, R = targets(12, RNG_SEED + 7)
    guess = np.zeros((12, 3)) + 0.5
    p[0, 1] = np.nan
    p[1, 0] = np.inf
    R[2] *= 1.001  # not orthonormal
    R[3] = np.diag([1.0, 1.0, -1.0])  # determinant -1
    R[4, 0, 0] = np.nan
    guess[5, 2] = np.nan
    guess[6, 0] = 7.0  # outside the limits: clamped, still valid
    q, d = solve("pose", p, R, guess)
    assert list(d.status[:6]) == [ik.INVALID_INPUT] * 6
    assert np.all(d.status[6:] == ik.CONVERGED)
    assert np.all(np.isfinite(q)) and np.all((q >= LO) & (q <= HI))
    assert q[5, 2] == LO[2]  # NaN -> 0 -> clamped into [0.2, 2.6]
    assert np.all(d.iter_count[:6] == 0)
    # Only the requested part is checked.
    ql, dl = solve("linear", p[2:5], R[2:5], guess[2:5])
    assert np.all(dl.status == ik.CONVERGED)
    qa, da = solve("angular", p[:2], R[:2], guess[:2])
    assert np.all(da.status != ik.INVALID_INPUT)
    # Settings and limits invalidate every target.
    p, R = targets(3, RNG_SEED + 8)
    for bad in (dict(eps_pos_err_norm=-1.0), dict(eps_or_err_norm=math.nan),
                dict(max_iter=-1), dict(max_restarts=-1), dict(max_step=0.0),
                dict(ls_damping=-1e-3), dict(max_time=-1.0),
                # Settings that could never converge (issue 30, item 14).
                dict(stall_iter=0), dict(stall_iter=-2),
                dict(ls_damping=math.inf), dict(ls_damping=1e12)):
        _, d = solve("pose", p, R, guess[:3], ik.IKPosConfig(**bad))
        assert np.all(d.status == ik.INVALID_INPUT), bad
    _, d = solve("pose", p, R, guess[:3], None, [0, 1, 2], [1, 0.5, 3])
    assert np.all(d.status == ik.INVALID_INPUT)
    # A roll the arm cannot make: its two pitch axes are one, so the
    # orientation rows have rank 2 wherever the budget ends.
    roll = rodrigues(np.array([[1.0, 0, 0]] * 2), np.array([0.5, 2.0]))
    q, d = solve("angular", None, roll, guess[:2], ik.IKPosConfig(max_iter=50))
    assert np.all(d.status == ik.SINGULAR) and np.all(d.or_error > 0.1)
    q, d = solve("linear", p, None, guess[:3], ik.IKPosConfig(max_iter=1))
    assert np.all(d.status == ik.ITERATION_BUDGET)
    # Singular: the squared singular values of the task rows at the returned
    # configuration span more than 1e12; with the elbow straight to within
    # q2 their ratio is 4.25 q2^2.
    for q2, status in ((1e-6, ik.SINGULAR), (1e-5, ik.ITERATION_BUDGET)):
        _, d = solve("linear", np.array([[3.0, 0, 0.3]]), None,
                     np.array([[0.3, 0.4, q2]]), ik.IKPosConfig(max_iter=0),
                     [-3] * 3, [3] * 3)
        assert d.status[0] == status
    # A time budget that has run out before the first iteration.
    q, d = solve("pose", p, R, guess[:3], ik.IKPosConfig(max_time=1e-12))
    assert np.all(d.status == ik.TIME_BUDGET) and np.all(d.iter_count == 0)
    assert [ik.status_name(s) for s in range(6)] == [
        "converged", "iteration budget", "time budget", "singular",
        "invalid input", "?"]


def test_pos_bad_arguments_raise():
    p, R = targets(2, RNG_SEED)
    with pytest.raises(ValueError):
        solve("twist", p, R, np.zeros((2, 3)))
    with pytest.raises(ValueError):
        solve("pose", p[:1], R, np.zeros((2, 3)))
    with pytest.raises(ValueError):
        solve("pose", p, R, np.zeros((2, 3)), None, [0, 0], [1, 1])
    assert "max_iter=500" in repr(ik.IKPosConfig())


# --- Velocity IK ----------------------------------------------------------------


@pytest.mark.parametrize("space,rows", [("linear", slice(3, 6)),
                                        ("angular", slice(0, 3)),
                                        ("pose", slice(0, 6))])
@pytest.mark.parametrize("K", [2, 3, 6, 7])
def test_vel_matches_pinv_away_from_singularities(space, rows, K):
    rng = np.random.default_rng(RNG_SEED + K)
    J = rng.normal(size=(400, 6, K))
    v = rng.normal(size=(400, 6))
    n = K + 2
    coords = sorted(rng.choice(n, K, replace=False).tolist())
    qd, d = ik.ik_vel(np, J, space, v, coords, n, want_dbg=True)
    A = J[:, rows, :]
    s = np.linalg.svd(A, compute_uv=False)
    ok = s[:, -1] > 0.05
    assert ok.sum() > 200
    want = np.einsum("bij,bj->bi", np.linalg.pinv(A), v[:, rows])
    np.testing.assert_allclose(qd[ok][:, coords], want[ok], rtol=0, atol=1e-10)
    others = [i for i in range(n) if i not in coords]
    assert np.all(qd[:, others] == 0)
    np.testing.assert_allclose(d.singular_values[ok], s[ok], rtol=1e-12)
    assert np.all(d.damping[ok] == 0) and np.all(d.rank[ok] == s.shape[1])
    np.testing.assert_allclose(d.manipulability[ok], np.prod(s[ok], axis=1),
                               rtol=1e-10)


def test_vel_damping_rule_at_a_singularity():
    eps, lmax = 1e-2, 5e-2
    rng = np.random.default_rng(RNG_SEED)
    U, _ = np.linalg.qr(rng.normal(size=(6, 6)))
    V, _ = np.linalg.qr(rng.normal(size=(6, 6)))
    for sv in ([2.0, 1.0, 0.5, 0.2, 0.004, 0.0],
               [1.5, 1.0, 0.7, 0.3, 0.02, 1e-3]):
        s = np.array(sv)
        J = (U * s) @ V.T
        v = rng.normal(size=6)
        lam2 = np.where(s < eps, (1 - (s / eps)**2) * lmax**2, 0.0)
        want = V @ (s / (s**2 + lam2) * (U.T @ v))
        qd, d = ik.ik_vel(np, J[None], "pose", v[None], list(range(6)), 6,
                          want_dbg=True)
        np.testing.assert_allclose(qd[0], want, rtol=0, atol=1e-9)
        # From the eigenvalues of JᵀJ: a zero singular value comes out as
        # about sqrt(1e-16) times the largest.
        np.testing.assert_allclose(d.singular_values[0], s, rtol=1e-10,
                                   atol=1e-7)
        smin = s.min()
        want_damp = math.sqrt(1 - (smin / eps)**2) * lmax if smin < eps else 0
        np.testing.assert_allclose(d.damping[0], want_damp, rtol=1e-9)
        assert d.rank[0] == np.sum(s > 1e-6 * s.max())
        np.testing.assert_allclose(d.manipulability[0], np.prod(s),
                                   atol=1e-9)
    # Bounded even where the pseudo-inverse is not.
    J = np.zeros((1, 6, 3))
    J[0, 3, 0] = 1e-9
    qd, d = ik.ik_vel(np, J, "linear", np.ones((1, 6)), [0, 1, 2], 3,
                      want_dbg=True)
    np.testing.assert_allclose(qd[0, 0], 1e-9 / (1e-18 + lmax**2 *
                                                 (1 - (1e-9 / eps)**2)),
                               rtol=1e-12)
    assert d.damping[0] == pytest.approx(lmax)


def test_vel_non_finite_and_torch():
    rng = np.random.default_rng(RNG_SEED)
    J = rng.normal(size=(5, 6, 6))
    v = rng.normal(size=(5, 6))
    J[1, 4, 2] = np.nan
    v[2, 3] = np.inf
    v[3, 0] = np.nan  # not read by a linear solve
    qd, d = ik.ik_vel(np, J, "linear", v, list(range(6)), 6, want_dbg=True)
    assert np.all(qd[1:3] == 0) and np.all(d.singular_values[1:3] == 0)
    assert np.all(d.rank[1:3] == 0) and np.all(d.manipulability[1:3] == 0)
    assert np.all(qd[[0, 3, 4]] != 0)
    qd2, none = ik.ik_vel(np, J, "linear", v, list(range(6)), 6)
    assert none is None and np.array_equal(qd, qd2)
    torch = pytest.importorskip("torch")
    qt, dt = ik.ik_vel(torch, torch.from_numpy(J), "linear",
                       torch.from_numpy(v), list(range(6)), 6, want_dbg=True)
    # No transcendental functions: the same bits.
    assert np.array_equal(qt.numpy(), qd)
    assert np.array_equal(dt.singular_values.numpy(), d.singular_values)
    with pytest.raises(ValueError):
        ik.ik_vel(np, J[:, :, :5], "linear", v, list(range(6)), 6)
