"""ILK's inverse-kinematics runtime for the generated Python packages.

A batched port of ``runtime/include/ilk/runtime/ik.h`` (docs/IK.md): velocity
IK (damped least squares on the requested Jacobian rows) and position IK
(Levenberg-Marquardt with joint limits, deterministic restarts, statuses).
Each target of a batch gets exactly what the C++ ``ik_vel_solve`` /
``ik_pos_solve`` computes for it alone: the same decisions, and the same
arithmetic in the same order (explicit sums over the small dimensions,
vectorized over the targets, instead of BLAS or LAPACK reductions whose order
and fused multiply-adds differ), so that with the same forward kinematics
the results agree to the last bit.

Every function takes ``xp``, the array namespace (``numpy`` or ``torch``),
and float64 arrays of it whose leading dimensions are the batch. There is no
Python loop over targets: position IK loops over iterations, on the targets
still running. The restart generator's state is kept in NumPy uint64 arrays
(torch has no uint64) whatever ``xp`` is. torch is never imported here: it
arrives as ``xp``.

This file is copied verbatim into every generated package as ``_ilk_ik.py``.
"""

import contextlib
import math
import time

import numpy as np

# The statuses, in the order of ilk::ik_status.
(CONVERGED, ITERATION_BUDGET, TIME_BUDGET, SINGULAR,
 INVALID_INPUT) = 0, 1, 2, 3, 4

# The damping at which a solve gives up and restarts (ik.h's MaxDamping): an
# initial ls_damping at or above it could never take a step.
MAX_DAMPING = 1e12

_STATUS_NAMES = ("converged", "iteration budget", "time budget", "singular",
                 "invalid input")

# ik_vel_solve's damping rule: singular values below _EPS are damped, by at
# most _LAMBDA_MAX.
_EPS = 1e-2
_LAMBDA_MAX = 5e-2
_TURN = 3.14159265358979323846  # unbounded joints restart within +-_TURN
_U64 = np.uint64
_MASK64 = (1 << 64) - 1


def status_name(s):
    """The name of an ik status, as ilk::ik_status_name ("converged", ...)."""
    s = int(s)
    return _STATUS_NAMES[s] if 0 <= s < len(_STATUS_NAMES) else "?"


class IKPosConfig:
    """Settings of ik_pos, the fields and defaults of ilk::ik_pos_cfg.

    eps_pos_err_norm, eps_or_err_norm: tolerances (m, rad); max_iter:
    iterations over all restarts; ls_damping: initial Levenberg-Marquardt
    damping; max_step: largest change of a coordinate per iteration;
    max_restarts: random restarts after stalls; stall_iter: iterations
    without a 0.1 % decrease that make a stall; max_time: seconds for the
    whole batch call, 0 = none (a time budget makes results machine
    dependent); seed: of the restarts (uint64); dt: kept for code written
    for the original kul::ik_pos_cfg, no effect.
    """

    _FIELDS = (("eps_pos_err_norm", 1e-6), ("eps_or_err_norm", 1e-6),
               ("max_iter", 500), ("ls_damping", 1e-3), ("max_step", 1.0),
               ("max_restarts", 50), ("stall_iter", 4), ("max_time", 0.0),
               ("seed", 1), ("dt", 0.004))

    def __init__(self, eps_pos_err_norm=1e-6, eps_or_err_norm=1e-6,
                 max_iter=500, ls_damping=1e-3, max_step=1.0, max_restarts=50,
                 stall_iter=4, max_time=0.0, seed=1, dt=0.004):
        self.eps_pos_err_norm = eps_pos_err_norm
        self.eps_or_err_norm = eps_or_err_norm
        self.max_iter = max_iter
        self.ls_damping = ls_damping
        self.max_step = max_step
        self.max_restarts = max_restarts
        self.stall_iter = stall_iter
        self.max_time = max_time
        self.seed = seed
        self.dt = dt

    def __repr__(self):
        args = ", ".join("%s=%r" % (f, getattr(self, f))
                         for f, _ in self._FIELDS)
        return "IKPosConfig(%s)" % args


class IKPosDebug:
    """Per-target results of ik_pos (ilk::ik_pos_dbg), arrays of xp:
    status (...,) int64 (CONVERGED ...), iter_count (...,) int64, restarts
    (...,) int64, pos_error (...,) m and or_error (...,) rad of the returned
    configuration (0 for a part not asked for), actual_pos (..., 3) and
    actual_or (..., 3, 3), the pose it reaches."""

    def __init__(self, status, iter_count, restarts, pos_error, or_error,
                 actual_pos, actual_or):
        self.status = status
        self.iter_count = iter_count
        self.restarts = restarts
        self.pos_error = pos_error
        self.or_error = or_error
        self.actual_pos = actual_pos
        self.actual_or = actual_or

    def __repr__(self):
        return ("IKPosDebug(status=%r, iter_count=%r, restarts=%r, "
                "pos_error=%r, or_error=%r, actual_pos=%r, actual_or=%r)" %
                (self.status, self.iter_count, self.restarts, self.pos_error,
                 self.or_error, self.actual_pos, self.actual_or))


class IKVelDebug:
    """Per-target diagnostics of ik_vel (ilk::ik_vel_dbg), arrays of xp:
    singular_values (..., S) of the requested Jacobian rows, largest first
    (S = min(rows, K)); rank (...,) int64, the singular values above 1e-6
    times the largest; manipulability (...,), their product; damping (...,),
    the largest lambda used (0 when the solve was undamped). All zero for a
    target with non-finite input."""

    def __init__(self, singular_values, rank, manipulability, damping):
        self.singular_values = singular_values
        self.rank = rank
        self.manipulability = manipulability
        self.damping = damping

    def __repr__(self):
        return ("IKVelDebug(singular_values=%r, rank=%r, manipulability=%r, "
                "damping=%r)" % (self.singular_values, self.rank,
                                 self.manipulability, self.damping))


# --- The array namespace -----------------------------------------------------


class _Ops:
    """The operations whose spelling differs between NumPy and torch."""

    def __init__(self, xp, like=None):
        self.xp = xp
        self.torch = getattr(xp, "__name__", "") == "torch"
        if self.torch:
            self.f64, self.i64 = xp.float64, xp.int64
            self.device = getattr(like, "device", None)
            if self.device is None:
                self.device = xp.device("cpu")
        else:
            self.f64, self.i64 = np.float64, np.int64
            self.device = None

    def asf(self, a, name):
        """a as a float64 array of xp (no copy when it already is one)."""
        if a is None:
            raise ValueError("ilk ik: %s is required" % name)
        if self.torch:
            if isinstance(a, self.xp.Tensor):
                return a.detach().to(dtype=self.f64)
            return self.xp.as_tensor(np.asarray(a, dtype=np.float64),
                                     device=self.device)
        a = np.asarray(a)
        if a.dtype.kind not in "biuf":
            raise ValueError("ilk ik: %s must be a real array, not %s" %
                             (name, a.dtype))
        return a.astype(np.float64, copy=False)

    def zeros(self, shape, dtype=None):
        dtype = self.f64 if dtype is None else dtype
        if self.torch:
            return self.xp.zeros(shape, dtype=dtype, device=self.device)
        return np.zeros(shape, dtype=dtype)

    def full(self, shape, value, dtype=None):
        dtype = self.f64 if dtype is None else dtype
        if self.torch:
            return self.xp.full(shape, value, dtype=dtype, device=self.device)
        return np.full(shape, value, dtype=dtype)

    def vec(self, values):
        """A 1-D float64 array of Python floats."""
        if self.torch:
            return self.xp.tensor(values, dtype=self.f64, device=self.device)
        return np.array(values, dtype=np.float64)

    def full_like(self, a, value, dtype=None):
        """An array of a's shape (and of its dtype unless given) filled with
        value: the exact constant, where 0 * a would turn NaN lanes NaN."""
        dtype = a.dtype if dtype is None else dtype
        return self.full(tuple(a.shape), value, dtype)

    def bools(self, shape, value):
        return self.full(shape, value, self.xp.bool if self.torch else bool)

    def to_i64(self, mask):
        return mask.to(self.i64) if self.torch else mask.astype(np.int64)

    def copy(self, a):
        return a.clone() if self.torch else a.copy()

    def where(self, c, a, b):
        return self.xp.where(c, a, b)

    def isfinite(self, a):
        return self.xp.isfinite(a)

    def atan2(self, y, x):
        if self.torch:
            return self.xp.atan2(y, x)
        # NumPy's SIMD arctan2 falls back to libm, which rounds differently,
        # when a strided operand's span reaches the output's memory (seen
        # with numpy 1.24 on AVX-512): copies with fresh unit strides always
        # take the SIMD path (ascontiguousarray keeps the stride of a
        # one-element column).
        return np.arctan2(np.array(y, order='C', copy=True),
                          np.array(x, order='C', copy=True))

    def columns(self, q):
        """q (b, n) laid out column by column, so that the q[:, i] a
        forward function reads are contiguous: NumPy's SIMD sin and cos of
        strided columns round differently depending on the addresses, which
        would make two identical solves differ in the last bits. A fresh
        copy: asfortranarray returns a (1, n) array as it is, whose columns
        keep a stride of n elements (see _ilk.elements)."""
        if self.torch:
            return q.t().contiguous().t()
        return np.array(q, order='F', copy=True)

    def all_rows(self, a):
        """Per leading index, whether every entry is true."""
        b = a.shape[0]
        rest = int(np.prod(a.shape[1:], dtype=np.int64))
        if rest == 0:
            return self.bools((b,), True)
        a = a.reshape(b, rest)
        return a.all(dim=1) if self.torch else a.all(axis=1)

    def max_rows(self, a):
        """Per row of a (b, k), the largest entry (0 when k = 0)."""
        if a.shape[1] == 0:
            return self.zeros((a.shape[0],))
        return self.xp.amax(a, dim=1) if self.torch else a.max(axis=1)

    def stack(self, arrays, axis):
        if self.torch:
            return self.xp.stack(arrays, dim=axis)
        return np.stack(arrays, axis=axis)

    def cat(self, arrays, axis):
        if self.torch:
            return self.xp.cat(arrays, dim=axis)
        return np.concatenate(arrays, axis=axis)

    def any(self, mask):
        return bool(mask.any())

    def nonzero(self, mask):
        """The indices where the 1-D mask is true, as an index array of xp."""
        if self.torch:
            return self.xp.nonzero(mask).reshape(-1)
        return np.nonzero(mask)[0]

    def to_numpy(self, a):
        return a.detach().cpu().numpy() if self.torch else a

    def from_numpy(self, a):
        if self.torch:
            return self.xp.from_numpy(np.ascontiguousarray(a)).to(self.device)
        return a

    @contextlib.contextmanager
    def quiet(self):
        """A context in which NaN and overflow stay silent (masked lanes may
        compute 0/0 or sqrt(-1), whose results are never used) and torch
        records no graph (the solvers are not differentiable)."""
        with np.errstate(all="ignore"):
            if self.torch:
                with self.xp.no_grad():
                    yield
            else:
                yield


def _seqsum(terms):
    """terms[0] + terms[1] + ... from +0, left to right: the C++ loops'
    `Sum = 0; Sum += ...`, to the bit (the +0 start turns a -0 into +0)."""
    s = 0.0 + terms[0]
    for t in terms[1:]:
        s = s + t
    return s


def _max(a, b, o):
    """std::max(a, b): (a < b) ? b : a."""
    return o.where(a < b, b, a)


def _min(a, b, o):
    """std::min(a, b): (b < a) ? b : a."""
    return o.where(b < a, b, a)


def _sqrt(a):
    """The correctly rounded square root, of a NumPy array or a tensor."""
    if isinstance(a, (np.ndarray, np.generic)):
        return np.sqrt(a)
    return a.sqrt()


def _norm3(v):
    """|v| of v (b, 3), summed left to right as rots.h's norm3."""
    x, y, z = v[:, 0], v[:, 1], v[:, 2]
    return _sqrt((x * x + y * y) + z * z)


# --- Small dense linear algebra, vectorized over the batch -------------------


def _gram(A):
    """AᵀA of A (b, R, K), each entry summed over the rows in order."""
    P = A[:, :, :, None] * A[:, :, None, :]  # (b, R, K, K)
    return _seqsum([P[:, r] for r in range(A.shape[1])])


def _normal_matrix(A):
    """detail::normalMatrix: A Aᵀ when A (b, R, K) is at least as wide as
    tall, else AᵀA; returns (M, wide)."""
    R, K = A.shape[1], A.shape[2]
    if K >= R:
        P = A[:, :, None, :] * A[:, None, :, :]  # (b, R, R, K)
        return _seqsum([P[..., l] for l in range(K)]), True
    return _gram(A), False


def _cholesky(H, o):
    """detail::choleskyFactor on every matrix of H (b, N, N): L (its lower
    triangle) and whether each factorization succeeded. Lanes that fail go
    on with meaningless numbers; the caller discards them."""
    L = o.copy(H)
    b, N = H.shape[0], H.shape[1]
    ok = o.bools((b,), True)
    for j in range(N):
        d = L[:, j, j]
        for k in range(j):
            d = d - L[:, j, k] * L[:, j, k]
        ok = ok & (d > 0) & o.isfinite(d)
        d = _sqrt(d)
        L[:, j, j] = d
        if j + 1 < N:
            s = L[:, j + 1:, j]
            for k in range(j):
                s = s - L[:, j + 1:, k] * L[:, j, k][:, None]
            L[:, j + 1:, j] = s / d[:, None]
    return L, ok


def _chol_solve(L, B, o):
    """detail::choleskySolve: L Lᵀ x = B for B (b, N) or (b, N, M) (M
    right-hand sides at once, each solved as the C++ solves one)."""
    N = L.shape[1]
    if N == 0:
        return B
    ex = (slice(None),) + (None,) * (B.ndim - 2)
    x = [B[:, i] for i in range(N)]
    for i in range(N):
        s = x[i]
        for k in range(i):
            s = s - L[:, i, k][ex] * x[k]
        x[i] = s / L[:, i, i][ex]
    for i in range(N - 1, -1, -1):
        s = x[i]
        for k in range(i + 1, N):
            s = s - L[:, k, i][ex] * x[k]
        x[i] = s / L[:, i, i][ex]
    return o.stack(x, 1)


def _symmetric_eigen(A, o, vectors):
    """detail::symmetricEigen (cyclic Jacobi, at most 60 sweeps) on every
    matrix of A (b, N, N): eigenvalues ascending (b, N) and, if vectors,
    the eigenvectors as columns (b, N, N). Each lane stops sweeping when its
    own off-diagonal norm is small, as the C++ loop breaks."""
    A = o.copy(A)
    b, N = A.shape[0], A.shape[1]
    V = None
    if vectors:
        V = o.zeros((b, N, N))
        for i in range(N):
            V[:, i, i] = 1.0
    active = o.bools((b,), True)
    for _ in range(60):
        diag = _seqsum([A[:, p, p] * A[:, p, p] for p in range(N)])
        offs = [A[:, p, q] * A[:, p, q] for p in range(N)
                for q in range(p + 1, N)]
        off = _seqsum(offs) if offs else o.full_like(diag, 0.0)
        active = active & (off > 1e-34 * diag)
        if not o.any(active):
            break
        for p in range(N):
            for q in range(p + 1, N):
                apq = A[:, p, q]
                m = active & (apq != 0)
                # Lanes with apq = 0 compute nonsense here, never used.
                theta = (A[:, q, q] - A[:, p, p]) / (2 * apq)
                at = abs(theta)
                one = o.full_like(theta, 1.0)
                sign = o.where(theta >= 0, one, -one)
                # Beyond 1e150 theta^2 overflows and t is 0.
                t = o.where(at <= 1e150,
                            sign / (at + _sqrt(theta * theta + 1)),
                            o.full_like(theta, 0.0))
                c = 1 / _sqrt(t * t + 1)
                s = t * c
                mc, cc, sc = m[:, None], c[:, None], s[:, None]
                kp, kq = A[:, :, p], A[:, :, q]  # columns p, q
                np_ = cc * kp - sc * kq
                nq_ = sc * kp + cc * kq
                A[:, :, p] = o.where(mc, np_, kp)
                A[:, :, q] = o.where(mc, nq_, kq)
                pk, qk = A[:, p, :], A[:, q, :]  # rows p, q
                np_ = cc * pk - sc * qk
                nq_ = sc * pk + cc * qk
                A[:, p, :] = o.where(mc, np_, pk)
                A[:, q, :] = o.where(mc, nq_, qk)
                zero = o.full_like(apq, 0.0)
                A[:, p, q] = o.where(m, zero, A[:, p, q])
                A[:, q, p] = o.where(m, zero, A[:, q, p])
                if vectors:
                    vp, vq = V[:, :, p], V[:, :, q]
                    np_ = cc * vp - sc * vq
                    nq_ = sc * vp + cc * vq
                    V[:, :, p] = o.where(mc, np_, vp)
                    V[:, :, q] = o.where(mc, nq_, vq)
    ev = [A[:, i, i] for i in range(N)]
    # Selection sort, strict <, eigenvectors along: the C++ order of ties.
    cols = [V[:, :, i] for i in range(N)] if vectors else None
    for i in range(N):
        mi = o.full((b,), i, o.i64)
        mv = ev[i]
        for j in range(i + 1, N):
            lt = ev[j] < mv
            mi = o.where(lt, o.full_like(mi, j), mi)
            mv = o.where(lt, ev[j], mv)
        old = ev[i]
        oldc = cols[i] if vectors else None
        for j in range(i + 1, N):
            sel = mi == j
            ev[j] = o.where(sel, old, ev[j])
            if vectors:
                cols[i] = o.where(sel[:, None], cols[j], cols[i])
                cols[j] = o.where(sel[:, None], oldc, cols[j])
        ev[i] = mv
    evs = o.stack(ev, 1)
    return evs, (o.stack(cols, 2) if vectors else None)


# --- Rotations (rots.h) ------------------------------------------------------


def _rotation_vector(M, o):
    """rotation_vector of every rotation M (b, 3, 3): through its quaternion
    as Eigen's Quaternion(R) computes it, exact at pi."""
    def m(i, j):
        return M[:, i, j]

    trace = (m(0, 0) + m(1, 1)) + m(2, 2)
    # trace > 0
    t = _sqrt(trace + 1.0)
    qa = [None] * 4
    qa[3] = 0.5 * t
    t = 0.5 / t
    qa[0] = (m(2, 1) - m(1, 2)) * t
    qa[1] = (m(0, 2) - m(2, 0)) * t
    qa[2] = (m(1, 0) - m(0, 1)) * t
    # otherwise: the largest diagonal entry i
    zero = o.full_like(trace, 0, o.i64)
    big = o.where(m(1, 1) > m(0, 0), zero + 1, zero)
    mii = o.where(big == 1, m(1, 1), m(0, 0))
    big = o.where(m(2, 2) > mii, zero + 2, big)
    other = ~(trace > 0)
    q = list(qa)
    for i in range(3):
        j, k = (i + 1) % 3, (i + 2) % 3
        t = _sqrt(((m(i, i) - m(j, j)) - m(k, k)) + 1.0)
        qi = [None] * 4
        qi[i] = 0.5 * t
        t = 0.5 / t
        qi[3] = (m(k, j) - m(j, k)) * t
        qi[j] = (m(j, i) + m(i, j)) * t
        qi[k] = (m(k, i) + m(i, k)) * t
        sel = other & (big == i)
        q = [o.where(sel, qi[c], q[c]) for c in range(4)]
    neg = q[3] < 0
    q = [o.where(neg, -x, x) for x in q]
    s = _sqrt((q[0] * q[0] + q[1] * q[1]) + q[2] * q[2])
    f = (2.0 * o.atan2(s, q[3])) / s
    small = s < 1e-300
    zero = o.full_like(s, 0.0)
    out = [o.where(small, zero, q[c] * f) for c in range(3)]
    return o.stack(out, 1)


def _orientation_error(Rd, Ra, o):
    """orientation_error: rotvec(Rd Raᵀ), the products summed in order."""
    P = [Rd[:, :, None, c] * Ra[:, None, :, c] for c in range(3)]
    return _rotation_vector((P[0] + P[1]) + P[2], o)


def orientation_error(xp, R_desired, R_actual):
    """log(R_desired R_actualᵀ) as a rotation vector (..., 3), angle in
    [0, pi], exact at pi: the orientation error position IK drives to zero
    (ilk::orientation_error), for rotations (..., 3, 3) of namespace xp."""
    o = _Ops(xp, R_actual)
    Rd, Ra = o.asf(R_desired, "R_desired"), o.asf(R_actual, "R_actual")
    lead = tuple(Ra.shape[:-2])
    Rd = _shape(Rd, (3, 3), lead, "R_desired")
    Ra = _shape(Ra, (3, 3), lead, "R_actual")
    with o.quiet():
        return _orientation_error(Rd, Ra, o).reshape(lead + (3,))


def _is_rotation(R, o):
    """detail::isRotation of every R (b, 3, 3)."""
    fin = o.all_rows(o.isfinite(R))
    R = o.where(fin[:, None, None], R, o.full_like(R, 0.0))
    worst = o.full_like(R[:, 0, 0], 0.0)
    for i in range(3):
        for j in range(3):
            d = (R[:, 0, i] * R[:, 0, j] + R[:, 1, i] * R[:, 1, j]) + \
                R[:, 2, i] * R[:, 2, j]
            worst = _max(worst, abs(d - (1.0 if i == j else 0.0)), o)

    def r(i, j):
        return R[:, i, j]

    det = (r(0, 0) * (r(1, 1) * r(2, 2) - r(1, 2) * r(2, 1)) -
           r(0, 1) * (r(1, 0) * r(2, 2) - r(1, 2) * r(2, 0))) + \
        r(0, 2) * (r(1, 0) * r(2, 1) - r(1, 1) * r(2, 0))
    return fin & (worst < 1e-6) & (det > 0)


# --- Argument checks ---------------------------------------------------------


def _space(space):
    """(rows of the twist asked for as (first, count), want_pos, want_or)."""
    if space == "linear":
        return 3, 3, True, False
    if space == "angular":
        return 0, 3, False, True
    if space == "pose":
        return 0, 6, True, True
    raise ValueError("ilk ik: space must be 'linear', 'angular' or 'pose', "
                     "not %r" % (space,))


def _coords(coords, n):
    coords = [int(c) for c in coords]
    for c in coords:
        if not 0 <= c < n:
            raise ValueError("ilk ik: coordinate %d is not one of the %d "
                             "joint coordinates" % (c, n))
    if len(set(coords)) != len(coords):
        raise ValueError("ilk ik: coordinates %r repeat" % (coords,))
    return coords


def _shape(a, tail, lead, name):
    """a reshaped to (b,) + tail after checking it has shape lead + tail."""
    want = tuple(lead) + tuple(tail)
    if tuple(a.shape) != want:
        raise ValueError("ilk ik: %s has shape %s, expected %s" %
                         (name, tuple(a.shape), want))
    b = int(np.prod(lead, dtype=np.int64))
    return a.reshape((b,) + tuple(tail))


# --- Velocity IK -------------------------------------------------------------


def ik_vel(xp, J, space, v, coords, n, want_dbg=False):
    """Joint rates realizing the requested part of a twist (ik_vel_solve).

    J: (..., 6, K) geometric Jacobian [angular; linear] of the coordinates
    ``coords`` (K ints into the n joint coordinates); space: 'linear',
    'angular' or 'pose'; v: (..., 6) desired twist [angular; linear] (only
    the requested half is read); n: the number of joint coordinates.

    qd = A⁺ b on the requested rows A of J, with each singular direction
    damped below 1e-2 (docs/IK.md); solved by Cholesky when a bound shows no
    direction needs damping, else through the Jacobi eigen-decomposition of
    the normal matrix. A target with NaN or infinite input gets zeros.
    Returns (qd, dbg): qd (..., n) (0 for coordinates not in coords), dbg an
    IKVelDebug if want_dbg, else None.
    """
    o = _Ops(xp, J)
    with o.quiet():
        return _ik_vel(o, J, space, v, coords, n, want_dbg)


def _ik_vel(o, J, space, v, coords, n, want_dbg):
    r0, rows, _, _ = _space(space)
    J = o.asf(J, "J")
    v = o.asf(v, "v")
    n = int(n)
    coords = _coords(coords, n)
    K = len(coords)
    if J.ndim < 2:
        raise ValueError("ilk ik: J must have shape (..., 6, %d)" % K)
    lead = tuple(J.shape[:-2])
    J = _shape(J, (6, K), lead, "J")
    v = _shape(v, (6,), lead, "v")
    b = J.shape[0]
    S = min(rows, K)
    qd = o.zeros((b, n))
    sv = o.zeros((b, S))
    rank = o.zeros((b,), o.i64)
    manip = o.zeros((b,))
    damp = o.zeros((b,))
    if K > 0 and b > 0:
        A = J[:, r0:r0 + rows, :]
        B = v[:, r0:r0 + rows]
        fin = o.all_rows(o.isfinite(A)) & o.all_rows(o.isfinite(B))
        # Non-finite lanes compute on zeros and get zeros below.
        A = o.where(fin[:, None, None], A, o.full_like(A, 0.0))
        B = o.where(fin[:, None], B, o.full_like(B, 0.0))
        M, wide = _normal_matrix(A)
        if wide:
            rhs = B
        else:
            rhs = _seqsum([A[:, l, :] * B[:, l, None] for l in range(rows)])
        L, ok = _cholesky(M, o)
        # The rows of M^-1 bound its largest eigenvalue 1/s_min^2.
        eye = o.zeros((b, S, S))
        for i in range(S):
            eye[:, i, i] = 1.0
        Minv = _chol_solve(L, eye, o)  # column i: M^-1 e_i
        bound = o.full_like(manip, 0.0)
        for i in range(S):
            sm = _seqsum([abs(Minv[:, l, i]) for l in range(S)])
            bound = _max(bound, sm, o)
        undamped = ok & o.isfinite(bound) & (bound * _EPS * _EPS <= 1)
        Y = _chol_solve(L, rhs, o)
        damped = fin & ~undamped
        Y = o.where(undamped[:, None], Y, o.full_like(Y, 0.0))
        need = o.copy(damped) if not want_dbg else fin
        if o.any(need):
            idx = o.nonzero(need)
            Ev, U = _symmetric_eigen(M[idx], o, vectors=True)
            rs = rhs[idx]
            zero = o.full_like(Ev, 0.0)
            s2 = _max(Ev, zero, o)
            l2 = o.where(s2 < _EPS * _EPS,
                         (1 - s2 / (_EPS * _EPS)) * _LAMBDA_MAX * _LAMBDA_MAX,
                         zero)
            W = 1 / (s2 + l2)
            utb = o.stack([W[:, i] * _seqsum([U[:, l, i] * rs[:, l]
                                              for l in range(S)])
                           for i in range(S)], 1)
            Yd = o.stack([_seqsum([U[:, i, l] * utb[:, l] for l in range(S)])
                          for i in range(S)], 1)
            dn = damped[idx]
            Y[idx] = o.where(dn[:, None], Yd, Y[idx])
            if want_dbg:
                # Eigenvalues ascending: singular values descending.
                zero = zero[:, 0]
                smax = _sqrt(_max(Ev[:, S - 1], zero, o))
                m_ = o.full_like(zero, 1.0)
                rk = o.full_like(zero, 0, o.i64)
                md = zero
                svs = []
                for i in range(S):
                    si = _sqrt(_max(Ev[:, S - 1 - i], zero, o))
                    svs.append(si)
                    m_ = m_ * si
                    rk = rk + o.to_i64(si > 1e-6 * smax)
                    dd = _sqrt(1 - (si / _EPS) * (si / _EPS)) * _LAMBDA_MAX
                    md = o.where(si < _EPS, _max(md, dd, o), md)
                sv[idx] = o.stack(svs, 1)
                manip[idx] = m_
                rank[idx] = rk
                damp[idx] = o.where(dn, md, zero)
        if wide:
            X = o.stack([_seqsum([A[:, l, c] * Y[:, l] for l in range(rows)])
                         for c in range(K)], 1)
        else:
            X = Y
        qd[:, coords] = o.where(fin[:, None], X, o.full_like(X, 0.0))
    qd = qd.reshape(lead + (n,))
    if not want_dbg:
        return qd, None
    return qd, IKVelDebug(sv.reshape(lead + (S,)), rank.reshape(lead),
                          manip.reshape(lead), damp.reshape(lead))


# --- Position IK -------------------------------------------------------------


class _Task:
    """The task rows of one space (detail::taskRows)."""

    def __init__(self, space, o):
        self.o = o
        _, _, self.want_pos, self.want_or = _space(space)

    def jac_rows(self, J):
        """The rows A of J (b, 6, K) the task asks for."""
        if self.want_pos and self.want_or:
            return J
        return J[:, 3:6, :] if self.want_pos else J[:, 0:3, :]

    def error(self, T, pd, Rd):
        """(E (b, rows), pos_err (b,), or_err (b,)): E = [rotvec(Rd Rᵀ);
        pd - p], the requested parts, errors 0 for a part not asked for."""
        o = self.o
        parts = []
        perr = oerr = o.full_like(T[:, 0, 0], 0.0)
        if self.want_or:
            eo = _orientation_error(Rd, T[:, 0:3, 0:3], o)
            oerr = _norm3(eo)
            parts.append(eo)
        if self.want_pos:
            ep = pd - T[:, 0:3, 3]
            perr = _norm3(ep)
            parts.append(ep)
        E = parts[0] if len(parts) == 1 else o.cat(parts, 1)
        return E, perr, oerr


def _cost(E):
    """½|e|², summed in order."""
    return 0.5 * _seqsum([E[:, i] * E[:, i] for i in range(E.shape[1])])


def _lm_step(o, A, E, lam, X, lo, hi):
    """Δq of (AᵀA + λ(diag(AᵀA) + 1e-6 I)) Δq = Aᵀe at coordinates X (b, K)
    solved again without the coordinates that a bound blocks (the two
    passes of ik_pos_solve); 0 where the matrix is not positive definite."""

    def solve(A, E, lam, free):
        Af = A if free is None else \
            o.where(free[:, None, :], A, o.full_like(A, 0.0))
        H = _gram(Af)
        G = _seqsum([Af[:, r, :] * E[:, r, None] for r in range(Af.shape[1])])
        K = H.shape[1]
        for c in range(K):
            H[:, c, c] = H[:, c, c] + lam * (H[:, c, c] + 1e-6)
        L, ok = _cholesky(H, o)
        dq = _chol_solve(L, G, o)
        return o.where(ok[:, None], dq, o.full_like(dq, 0.0))

    def blocked(dq, X, free):
        out = ((X <= lo) & (dq < 0)) | ((X >= hi) & (dq > 0))
        return out if free is None else out & free

    dq = solve(A, E, lam, None)
    blk = blocked(dq, X, None)
    again = o.all_rows(~blk)
    if not o.any(~again):
        return dq
    idx = o.nonzero(~again)
    free = ~blk[idx]
    dq[idx] = solve(A[idx], E[idx], lam[idx], free)
    return dq


def _clamp(o, q, coords, lo, hi):
    """q with its coordinates coords clamped: std::min(std::max(x, lo), hi)
    (NaN limits leave x alone, as in C++)."""
    if not coords:
        return q
    x = q[:, coords]
    x = o.where(x < lo, lo, x)
    x = o.where(hi < x, hi, x)
    q = o.copy(q)
    q[:, coords] = x
    return q


def _splitmix_uniform(state):
    """Advances every SplitMix64 state (uint64 array, in place) once:
    Rng::uniform's fraction double(next() >> 11) / 2^53 for each."""
    state += _U64(0x9E3779B97F4A7C15)
    z = state.copy()
    z = (z ^ (z >> _U64(30))) * _U64(0xBF58476D1CE4E5B9)
    z = (z ^ (z >> _U64(27))) * _U64(0x94D049BB133111EB)
    z = z ^ (z >> _U64(31))
    return (z >> _U64(11)).astype(np.float64) / 9007199254740992.0


def splitmix64(seed, count):
    """The first count outputs of ilk::Rng(seed).next(), as Python ints
    (for tests and tools; the solver draws through Rng::uniform)."""
    state = int(seed) & _MASK64
    out = []
    for _ in range(count):
        state = (state + 0x9E3779B97F4A7C15) & _MASK64
        z = state
        z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & _MASK64
        z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & _MASK64
        out.append(z ^ (z >> 31))
    return out


def _cfg_valid(cfg):
    """ik_pos_solve's checks of the settings (NaN fails every one)."""
    try:
        return bool(cfg.eps_pos_err_norm >= 0 and cfg.eps_or_err_norm >= 0 and
                    cfg.max_iter >= 0 and cfg.max_restarts >= 0 and
                    cfg.max_step > 0 and 0 <= cfg.ls_damping < MAX_DAMPING
                    and cfg.stall_iter >= 1 and cfg.max_time >= 0)
    except TypeError:
        raise ValueError("ilk ik: the IKPosConfig fields must be numbers: %r"
                         % (cfg,))


def ik_pos(xp, fk, space, p_des, R_des, q_guess, coords, lo, hi, cfg):
    """Joint positions reaching a pose, a position or an orientation
    (ik_pos_solve), for every target of a batch.

    fk(q): q (b', n) -> (T (b', 4, 4) pose of the target frame in the
    reference frame, J (b', 6, K) its geometric Jacobian [angular; linear]
    for coords); called on subsets of the targets. space: 'linear' (reads
    p_des (..., 3) only; R_des may be None), 'angular' (R_des (..., 3, 3)
    only) or 'pose' (both). q_guess (..., n). coords: K coordinate indices;
    lo, hi: K limits each (+-inf where unbounded). cfg: an IKPosConfig
    (None: the defaults).

    Per target as in C++: Levenberg-Marquardt on [rotvec(R_d Rᵀ); p_d - p]
    with an active set at the limits, at most cfg.max_step per coordinate,
    every iterate within the limits, restarts from SplitMix64 draws (each
    target's own generator seeded by cfg.seed) after cfg.stall_iter
    iterations without progress, the best configuration seen returned when a
    budget ends. cfg.max_time > 0 bounds the whole call: targets still
    running when it has elapsed get TIME_BUDGET. Returns (q (..., n),
    IKPosDebug); q is finite and within the limits whatever the status (a NaN
    guess entry becomes 0, a guess outside the limits is clamped).
    """
    start = time.perf_counter()
    o = _Ops(xp, q_guess)
    cfg = IKPosConfig() if cfg is None else cfg
    with o.quiet():
        return _ik_pos(o, fk, space, p_des, R_des, q_guess, coords, lo, hi,
                       cfg, start)


def _ik_pos(o, fk, space, p_des, R_des, q_guess, coords, lo, hi, cfg, start):
    task = _Task(space, o)
    qg = o.asf(q_guess, "q_guess")
    if qg.ndim < 1:
        raise ValueError("ilk ik: q_guess must have shape (..., n)")
    n = qg.shape[-1]
    lead = tuple(qg.shape[:-1])
    coords = _coords(coords, n)
    K = len(coords)
    lo = [float(x) for x in lo]
    hi = [float(x) for x in hi]
    if len(lo) != K or len(hi) != K:
        raise ValueError("ilk ik: %d coordinates but %d lower and %d upper "
                         "limits" % (K, len(lo), len(hi)))
    qg = _shape(qg, (n,), lead, "q_guess")
    B = qg.shape[0]
    pd = _shape(o.asf(p_des, "p_des"), (3,), lead, "p_des") \
        if task.want_pos else o.zeros((B, 3))
    Rd = _shape(o.asf(R_des, "R_des"), (3, 3), lead, "R_des") \
        if task.want_or else o.zeros((B, 3, 3))
    lo_t, hi_t = o.vec(lo), o.vec(hi)
    boolt = o.xp.bool if o.torch else bool

    def call_fk(q):
        out = fk(o.columns(q))
        if not isinstance(out, (tuple, list)) or len(out) != 2:
            raise ValueError("ilk ik: fk(q) must return (T, J)")
        b = q.shape[0]
        T = _shape(o.asf(out[0], "T"), (4, 4), (b,), "fk's pose")
        J = _shape(o.asf(out[1], "J"), (6, K), (b,), "fk's Jacobian")
        return T, J

    def finite_cost(T, E):
        c = _cost(E)
        return o.where(o.all_rows(o.isfinite(T)), c, o.full_like(c, math.inf))

    # Every target's input checks, the guess made finite and clamped.
    valid = o.all_rows(o.isfinite(qg))
    if not _cfg_valid(cfg) or any(l > h for l, h in zip(lo, hi)):
        valid = o.bools((B,), False)
    if task.want_pos:
        valid = valid & o.all_rows(o.isfinite(pd))
    if task.want_or:
        valid = valid & _is_rotation(Rd, o)
    q = o.where(o.isfinite(qg), qg, o.full_like(qg, 0.0))
    q = _clamp(o, q, coords, lo_t, hi_t)
    if B == 0:  # fk need not take empty batches
        empty = o.zeros((0,), o.i64)
        return q.reshape(lead + (n,)), IKPosDebug(
            empty.reshape(lead), o.copy(empty).reshape(lead),
            o.copy(empty).reshape(lead), o.zeros(lead), o.zeros(lead),
            o.zeros(lead + (3,)), o.zeros(lead + (3, 3)))
    T, J = call_fk(q)
    E, perr, oerr = task.error(T, pd, Rd)
    valid = valid & o.all_rows(o.isfinite(T))

    # The results of every target; invalid ones keep these.
    q_out = o.copy(q)
    T_out = o.copy(T)
    status = o.full((B,), INVALID_INPUT, o.i64)
    iters = o.zeros((B,), o.i64)
    rest_out = o.zeros((B,), o.i64)
    pe_out = o.copy(perr)
    oe_out = o.copy(oerr)

    eps_p, eps_o = cfg.eps_pos_err_norm, cfg.eps_or_err_norm

    def converged(p, r):
        c = o.full(p.shape, True, boolt)
        if task.want_pos:
            c = c & (p <= eps_p)
        if task.want_or:
            c = c & (r <= eps_o)
        return c

    # The state of the targets still running, compacted as they finish.
    ids = o.nonzero(valid)
    st = {
        "ids": ids, "Q": q[ids], "T": T[ids], "J": J[ids], "E": E[ids],
        "perr": perr[ids], "oerr": oerr[ids], "pd": pd[ids], "Rd": Rd[ids],
    }
    st["q0"] = o.copy(st["Q"])
    st["cost"] = _cost(st["E"])
    st["best"], st["bT"] = o.copy(st["Q"]), o.copy(st["T"])
    st["bcost"], st["bpos"], st["bor"] = (o.copy(st[k]) for k in
                                          ("cost", "perr", "oerr"))
    b = st["Q"].shape[0]
    st["lam"] = o.full((b,), float(cfg.ls_damping))
    st["stalled"] = o.zeros((b,), o.i64)
    st["restarts"] = o.zeros((b,), o.i64)
    seed = (int(cfg.seed) & _MASK64) ^ 0x5DEECE66D
    rng = np.full((b,), seed, dtype=np.uint64)

    def finish(mask, stop, it):
        """Writes the results of the running targets in mask."""
        sel = o.nonzero(mask)
        if stop == CONVERGED:
            qf, Tf, pf, rf = st["Q"][sel], st["T"][sel], st["perr"][sel], \
                st["oerr"][sel]
        else:
            qf, Tf, pf, rf = st["best"][sel], st["bT"][sel], st["bpos"][sel], \
                st["bor"][sel]
        stat = o.full((qf.shape[0],), stop, o.i64)
        if stop == ITERATION_BUDGET and qf.shape[0] > 0 and K > 0:
            # Singular: the task rows of the best configuration lose rank.
            _, Jb = call_fk(qf)
            M, _ = _normal_matrix(task.jac_rows(Jb))
            ev, _ = _symmetric_eigen(M, o, vectors=False)
            sing = ev[:, 0] < 1e-12 * ev[:, -1]
            stat = o.where(sing, o.full_like(stat, SINGULAR), stat)
        g = st["ids"][sel]
        q_out[g] = qf
        T_out[g] = Tf
        pe_out[g] = pf if task.want_pos else o.full_like(pf, 0.0)
        oe_out[g] = rf if task.want_or else o.full_like(rf, 0.0)
        status[g] = stat
        iters[g] = it
        rest_out[g] = st["restarts"][sel]

    def keep(mask):
        nonlocal rng
        for key in st:
            st[key] = st[key][mask]
        rng = rng[o.to_numpy(mask)]

    max_iter = cfg.max_iter
    max_time = float(cfg.max_time)
    max_step = float(cfg.max_step)
    it = 0
    while st["Q"].shape[0] > 0:
        conv = converged(st["perr"], st["oerr"])
        if o.any(conv):
            finish(conv, CONVERGED, it)
            keep(~conv)
            if st["Q"].shape[0] == 0:
                break
        everyone = o.full((st["Q"].shape[0],), True, boolt)
        if it >= max_iter:
            finish(everyone, ITERATION_BUDGET, it)
            break
        if max_time > 0 and time.perf_counter() - start > max_time:
            finish(everyone, TIME_BUDGET, it)
            break
        it += 1
        Q = st["Q"]
        X = Q[:, coords]
        dq = _lm_step(o, task.jac_rows(st["J"]), st["E"], st["lam"], X,
                      lo_t, hi_t)
        dq = o.where(o.all_rows(o.isfinite(dq))[:, None], dq,
                     o.full_like(dq, 0.0))
        big = o.max_rows(abs(dq))
        over = big > max_step
        dq = o.where(over[:, None], dq * (max_step / big)[:, None], dq)
        trial = o.copy(Q)
        trial[:, coords] = X + dq
        trial = _clamp(o, trial, coords, lo_t, hi_t)
        TT, JT = call_fk(trial)
        ET, PT, OT = task.error(TT, st["pd"], st["Rd"])
        cost_t = finite_cost(TT, ET)
        cost = st["cost"]
        acc = cost_t < cost
        inc = st["stalled"] + 1
        st["stalled"] = o.where(acc, o.where(cost_t > cost * (1 - 1e-3), inc,
                                             o.full_like(inc, 0)), inc)
        a1, a2 = acc[:, None], acc[:, None, None]
        st["Q"] = o.where(a1, trial, Q)
        st["T"] = o.where(a2, TT, st["T"])
        st["J"] = o.where(a2, JT, st["J"])
        st["E"] = o.where(a1, ET, st["E"])
        st["cost"] = o.where(acc, cost_t, cost)
        st["perr"] = o.where(acc, PT, st["perr"])
        st["oerr"] = o.where(acc, OT, st["oerr"])
        lam = st["lam"]
        st["lam"] = o.where(acc, _max(lam / 3, o.full_like(lam, 1e-12), o),
                            _min(lam * 4, o.full_like(lam, MAX_DAMPING), o))
        better = acc & (st["cost"] < st["bcost"])
        b1, b2 = better[:, None], better[:, None, None]
        st["best"] = o.where(b1, st["Q"], st["best"])
        st["bT"] = o.where(b2, st["T"], st["bT"])
        st["bcost"] = o.where(better, st["cost"], st["bcost"])
        st["bpos"] = o.where(better, st["perr"], st["bpos"])
        st["bor"] = o.where(better, st["oerr"], st["bor"])
        again = ((st["stalled"] >= cfg.stall_iter) |
                 (st["lam"] >= MAX_DAMPING)) & \
            ~converged(st["perr"], st["oerr"]) & \
            (st["restarts"] < cfg.max_restarts)
        if o.any(again):
            # Restart from a seeded random configuration within the limits;
            # unbounded coordinates: one turn around the guess.
            r = o.nonzero(again)
            rn = o.to_numpy(r)
            st["restarts"][r] = st["restarts"][r] + 1
            state = rng[rn]
            qr = o.copy(st["Q"][r])
            q0 = st["q0"][r]
            for c, ci in enumerate(coords):
                u = o.from_numpy(_splitmix_uniform(state))
                g = q0[:, ci]
                lc = lo[c] if math.isfinite(lo[c]) else g - _TURN
                hc = hi[c] if math.isfinite(hi[c]) else g + _TURN
                qr[:, ci] = lc + (hc - lc) * u
            rng[rn] = state
            qr = _clamp(o, qr, coords, lo_t, hi_t)
            Tr, Jr = call_fk(qr)
            Er, pr, orr = task.error(Tr, st["pd"][r], st["Rd"][r])
            st["Q"][r] = qr
            st["T"][r] = Tr
            st["J"][r] = Jr
            st["E"][r] = Er
            st["perr"][r] = pr
            st["oerr"][r] = orr
            st["cost"][r] = finite_cost(Tr, Er)
            st["lam"][r] = float(cfg.ls_damping)
            st["stalled"][r] = 0
    dbg = IKPosDebug(status.reshape(lead), iters.reshape(lead),
                     rest_out.reshape(lead), pe_out.reshape(lead),
                     oe_out.reshape(lead),
                     T_out[:, 0:3, 3].reshape(lead + (3,)),
                     T_out[:, 0:3, 0:3].reshape(lead + (3, 3)))
    return q_out.reshape(lead + (n,)), dbg
