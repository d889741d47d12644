function [q_out, dbg] = ik_pos(fk, space, p_des, R_des, q_guess, coords, lo, hi, cfg)
%IK_POS Joint positions reaching poses, positions or orientations
%   (ik_pos_solve), for every target of a batch of B.
%   [Q, DBG] = ilk.ik_pos(FK, SPACE, P_DES, R_DES, Q_GUESS, COORDS, LO, HI,
%   CFG): FK a function handle, [T, J] = FK(Q) for Q (N x b) giving the
%   pose T (4 x 4 x b) of the target frame in the reference frame and its
%   geometric Jacobian J (6 x K x b, [angular; linear]) of the coordinates
%   COORDS (K indices from 1); SPACE 'linear' (reads P_DES, 3 x B),
%   'angular' (R_DES, 3 x 3 x B) or 'pose' (both); Q_GUESS (N x B); LO, HI
%   the K limits (-Inf, Inf: none); CFG a struct of ilk.ik_pos_config's
%   fields (missing ones: the defaults).
%
%   Per target as in C++ and Python: Levenberg-Marquardt on
%   [rotvec(R_d R'); p_d - p] with an active set at the limits, at most
%   cfg.max_step per coordinate, every iterate within the limits, restarts
%   from SplitMix64 draws seeded by cfg.seed after cfg.stall_iter
%   iterations without progress, the best configuration seen returned when
%   a budget ends (docs/IK.md). Q (N x B) is finite and within the limits
%   whatever the status. DBG has the fields status (0 converged, 1
%   iteration budget, 2 time budget, 3 singular, 4 invalid input;
%   ilk.status_name), iter_count, restarts, pos_error, or_error (1 x B),
%   actual_pos (3 x B) and actual_or (3 x 3 x B). Part of the runtime of
%   ILK's generated Octave/MATLAB packages.
  start = tic;
  def = ilk.ik_pos_config();
  if nargin < 9 || isempty(cfg)
    cfg = def;
  end
  names = fieldnames(def);
  for k = 1:numel(names)
    if ~isfield(cfg, names{k})
      cfg.(names{k}) = def.(names{k});
    end
  end
  [want_pos, want_or] = task_parts(space);
  n = size(q_guess, 1);
  B = size(q_guess, 2);
  K = numel(coords);
  lo = reshape(lo, 1, []);
  hi = reshape(hi, 1, []);
  qg = q_guess.';
  if want_pos
    pd = reshape(p_des, 3, B).';
  else
    pd = zeros(B, 3);
  end
  if want_or
    Rd = permute(reshape(R_des, 3, 3, B), [3 1 2]);
  else
    Rd = zeros(B, 3, 3);
  end
  valid = all(isfinite(qg), 2);
  if ~cfg_valid(cfg) || any(lo > hi)
    valid(:) = false;
  end
  if want_pos
    valid = valid & all(isfinite(pd), 2);
  end
  if want_or
    valid = valid & ilk.is_rotation(Rd);
  end
  q = qg;
  q(~isfinite(q)) = 0;
  q = clamp(q, coords, lo, hi);
  [T, J] = call_fk(fk, q, K);
  [E, perr, oerr] = task_error(T, pd, Rd, want_pos, want_or);
  valid = valid & all(isfinite(reshape(T, B, [])), 2);

  % The results of every target; invalid ones keep these.
  q_res = q;
  T_res = T;
  status = 4 * ones(B, 1);
  iters = zeros(B, 1);
  rest_res = zeros(B, 1);
  pe_res = perr;
  oe_res = oerr;

  % The targets still running, compacted as they finish.
  ids = find(valid);
  Q = q(ids, :);
  Tc = T(ids, :, :);
  Jc = J(ids, :, :);
  Ec = E(ids, :);
  pe = perr(ids);
  oe = oerr(ids);
  pdc = pd(ids, :);
  Rdc = Rd(ids, :, :);
  q0 = Q;
  cost = half_norm2(Ec);
  best = Q;
  bT = Tc;
  bcost = cost;
  bpos = pe;
  bor = oe;
  b = numel(ids);
  lam = cfg.ls_damping * ones(b, 1);
  stalled = zeros(b, 1);
  restarts = zeros(b, 1);
  rng = repmat(seed_limbs(cfg.seed), b, 1);
  max_damping = 1e12;
  turn = 3.14159265358979323846;
  it = 0;
  while ~isempty(ids)
    conv = converged(pe, oe, want_pos, want_or, cfg);
    if any(conv)
      finish(conv, 0);
      keep(~conv);
      if isempty(ids)
        break;
      end
    end
    everyone = true(numel(ids), 1);
    if it >= cfg.max_iter
      finish(everyone, 1);
      break;
    end
    if cfg.max_time > 0 && toc(start) > cfg.max_time
      finish(everyone, 2);
      break;
    end
    it = it + 1;
    X = Q(:, coords);
    dq = lm_step(task_rows(Jc, want_pos, want_or), Ec, lam, X, lo, hi);
    dq(~all(isfinite(dq), 2), :) = 0;
    big = max_rows(abs(dq));
    over = big > cfg.max_step;
    if any(over)
      dq(over, :) = dq(over, :) .* (cfg.max_step ./ big(over));
    end
    trial = Q;
    trial(:, coords) = X + dq;
    trial = clamp(trial, coords, lo, hi);
    [TT, JT] = call_fk(fk, trial, K);
    [ET, PT, OT] = task_error(TT, pdc, Rdc, want_pos, want_or);
    cost_t = finite_cost(TT, ET);
    acc = cost_t < cost;
    inc = stalled + 1;
    st = inc;
    st(acc & ~(cost_t > cost * (1 - 1e-3))) = 0;
    stalled = st;
    Q(acc, :) = trial(acc, :);
    Tc(acc, :, :) = TT(acc, :, :);
    Jc(acc, :, :) = JT(acc, :, :);
    Ec(acc, :) = ET(acc, :);
    cost(acc) = cost_t(acc);
    pe(acc) = PT(acc);
    oe(acc) = OT(acc);
    down = lam / 3;
    down(down < 1e-12) = 1e-12;
    up = lam * 4;
    up(max_damping < up) = max_damping;
    lam(acc) = down(acc);
    lam(~acc) = up(~acc);
    better = acc & (cost < bcost);
    best(better, :) = Q(better, :);
    bT(better, :, :) = Tc(better, :, :);
    bcost(better) = cost(better);
    bpos(better) = pe(better);
    bor(better) = oe(better);
    again = ((stalled >= cfg.stall_iter) | (lam >= max_damping)) & ...
            ~converged(pe, oe, want_pos, want_or, cfg) & ...
            (restarts < cfg.max_restarts);
    if any(again)
      % Restart from a seeded random configuration within the limits;
      % unbounded coordinates: one turn around the guess.
      r = find(again);
      restarts(r) = restarts(r) + 1;
      state = rng(r, :);
      qr = Q(r, :);
      for c = 1:K
        ci = coords(c);
        [u, state] = ilk.splitmix_uniform(state);
        g = q0(r, ci);
        if isfinite(lo(c))
          lc = lo(c) + 0 * g;
        else
          lc = g - turn;
        end
        if isfinite(hi(c))
          hc = hi(c) + 0 * g;
        else
          hc = g + turn;
        end
        qr(:, ci) = lc + (hc - lc) .* u;
      end
      rng(r, :) = state;
      qr = clamp(qr, coords, lo, hi);
      [Tr, Jr] = call_fk(fk, qr, K);
      [Er, pr, orr] = task_error(Tr, pdc(r, :), Rdc(r, :, :), want_pos, ...
                                 want_or);
      Q(r, :) = qr;
      Tc(r, :, :) = Tr;
      Jc(r, :, :) = Jr;
      Ec(r, :) = Er;
      pe(r) = pr;
      oe(r) = orr;
      cost(r) = finite_cost(Tr, Er);
      lam(r) = cfg.ls_damping;
      stalled(r) = 0;
    end
  end
  q_out = q_res.';
  dbg = struct('status', status.', 'iter_count', iters.', ...
               'restarts', rest_res.', 'pos_error', pe_res.', ...
               'or_error', oe_res.', ...
               'actual_pos', reshape(T_res(:, 1:3, 4), B, 3).', ...
               'actual_or', permute(T_res(:, 1:3, 1:3), [2 3 1]));

  function finish(mask, stop)
    % Writes the results of the running targets in mask.
    sel = find(mask);
    if stop == 0
      qf = Q(sel, :);
      Tf = Tc(sel, :, :);
      pf = pe(sel);
      rf = oe(sel);
    else
      qf = best(sel, :);
      Tf = bT(sel, :, :);
      pf = bpos(sel);
      rf = bor(sel);
    end
    stat = stop * ones(numel(sel), 1);
    if stop == 1 && ~isempty(sel) && K > 0
      % Singular: the task rows of the best configuration lose rank.
      [~, Jb] = call_fk(fk, qf, K);
      M = ilk.normal_matrix(task_rows(Jb, want_pos, want_or));
      ev = ilk.symmetric_eigen(M, false);
      stat(ev(:, 1) < 1e-12 * ev(:, end)) = 3;
    end
    g = ids(sel);
    q_res(g, :) = qf;
    T_res(g, :, :) = Tf;
    if ~want_pos
      pf = 0 * pf;
    end
    if ~want_or
      rf = 0 * rf;
    end
    pe_res(g) = pf;
    oe_res(g) = rf;
    status(g) = stat;
    iters(g) = it;
    rest_res(g) = restarts(sel);
  end

  function keep(mask)
    ids = ids(mask);
    Q = Q(mask, :);
    Tc = Tc(mask, :, :);
    Jc = Jc(mask, :, :);
    Ec = Ec(mask, :);
    pe = pe(mask);
    oe = oe(mask);
    pdc = pdc(mask, :);
    Rdc = Rdc(mask, :, :);
    q0 = q0(mask, :);
    cost = cost(mask);
    best = best(mask, :);
    bT = bT(mask, :, :);
    bcost = bcost(mask);
    bpos = bpos(mask);
    bor = bor(mask);
    lam = lam(mask);
    stalled = stalled(mask);
    restarts = restarts(mask);
    rng = rng(mask, :);
  end
end

function [want_pos, want_or] = task_parts(space)
  switch space
    case 'linear'
      want_pos = true;
      want_or = false;
    case 'angular'
      want_pos = false;
      want_or = true;
    case 'pose'
      want_pos = true;
      want_or = true;
    otherwise
      error('ilk:space', 'ilk.ik_pos: no space %s', mat2str(space));
  end
end

function ok = cfg_valid(c)
  ok = c.eps_pos_err_norm >= 0 && c.eps_or_err_norm >= 0 && ...
       c.max_iter >= 0 && c.max_restarts >= 0 && c.max_step > 0 && ...
       c.ls_damping >= 0 && c.ls_damping < 1e12 && c.stall_iter >= 1 && ...
       c.max_time >= 0;
end

function limbs = seed_limbs(seed)
  % (seed mod 2^64) xor 0x5DEECE66D in 16-bit limbs.
  s = mod(floor(seed), 2 ^ 53);
  limbs = zeros(1, 4);
  for k = 1:4
    limbs(k) = mod(s, 65536);
    s = floor(s / 65536);
  end
  limbs = bitxor(limbs, [58989, 57068, 5, 0]);
end

function [T, J] = call_fk(fk, q, K)
  b = size(q, 1);
  [T, J] = fk(q.');
  T = permute(reshape(T, 4, 4, b), [3 1 2]);
  J = permute(reshape(J, 6, K, b), [3 1 2]);
end

function q = clamp(q, coords, lo, hi)
  % std::min(std::max(x, lo), hi), per coordinate.
  for c = 1:numel(coords)
    x = q(:, coords(c));
    x(x < lo(c)) = lo(c);
    x(hi(c) < x) = hi(c);
    q(:, coords(c)) = x;
  end
end

function A = task_rows(J, want_pos, want_or)
  if want_pos && want_or
    A = J;
  elseif want_pos
    A = J(:, 4:6, :);
  else
    A = J(:, 1:3, :);
  end
end

function [E, perr, oerr] = task_error(T, pd, Rd, want_pos, want_or)
  % E = [rotvec(Rd R'); pd - p], the requested parts; 0 errors for a part
  % not asked for.
  b = size(T, 1);
  perr = zeros(b, 1);
  oerr = zeros(b, 1);
  E = zeros(b, 0);
  if want_or
    eo = ilk.orientation_error(Rd, T(:, 1:3, 1:3));
    oerr = norm3(eo);
    E = eo;
  end
  if want_pos
    ep = pd - reshape(T(:, 1:3, 4), b, 3);
    perr = norm3(ep);
    E = [E, ep];
  end
end

function r = norm3(v)
  r = sqrt((v(:, 1) .* v(:, 1) + v(:, 2) .* v(:, 2)) + v(:, 3) .* v(:, 3));
end

function c = half_norm2(E)
  s = 0 + E(:, 1) .* E(:, 1);
  for i = 2:size(E, 2)
    s = s + E(:, i) .* E(:, i);
  end
  c = 0.5 * s;
end

function c = finite_cost(T, E)
  c = half_norm2(E);
  c(~all(isfinite(reshape(T, size(T, 1), [])), 2)) = Inf;
end

function c = converged(p, r, want_pos, want_or, cfg)
  c = true(size(p));
  if want_pos
    c = c & (p <= cfg.eps_pos_err_norm);
  end
  if want_or
    c = c & (r <= cfg.eps_or_err_norm);
  end
end

function m = max_rows(a)
  % The largest entry of each row, in order, as the C++ loop keeps it.
  m = a(:, 1);
  for k = 2:size(a, 2)
    upd = m < a(:, k);
    m(upd) = a(upd, k);
  end
end

function dq = lm_step(A, E, lam, X, lo, hi)
  % dq of (A'A + lam (diag(A'A) + 1e-6 I)) dq = A'e, solved again without
  % the coordinates a bound blocks; 0 where not positive definite.
  dq = solve(A, E, lam, []);
  blk = blocked(dq, X, lo, hi, []);
  again = all(~blk, 2);
  if all(again)
    return;
  end
  idx = find(~again);
  dq(idx, :) = solve(A(idx, :, :), E(idx, :), lam(idx), ~blk(idx, :));
end

function dq = solve(A, E, lam, free)
  if ~isempty(free)
    A(~repmat(reshape(free, size(free, 1), 1, size(free, 2)), ...
              1, size(A, 2), 1)) = 0;
  end
  H = ilk.gram(A);
  b = size(A, 1);
  K = size(A, 3);
  G = 0 + reshape(A(:, 1, :), b, K) .* E(:, 1);
  for r = 2:size(A, 2)
    G = G + reshape(A(:, r, :), b, K) .* E(:, r);
  end
  for c = 1:K
    H(:, c, c) = H(:, c, c) + lam .* (H(:, c, c) + 1e-6);
  end
  [L, ok] = ilk.chol_factor(H);
  dq = ilk.chol_solve(L, G);
  dq(~ok, :) = 0;
end

function out = blocked(dq, X, lo, hi, free)
  out = ((X <= lo) & (dq < 0)) | ((X >= hi) & (dq > 0));
  if ~isempty(free)
    out = out & free;
  end
end
