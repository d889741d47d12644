function [qd, dbg] = ik_vel(J, space, v, coords, n)
%IK_VEL Joint rates realizing the requested part of twists (ik_vel_solve).
%   [QD, DBG] = ilk.ik_vel(J, SPACE, V, COORDS, N) for a batch of B:
%   J (6 x K x B) geometric Jacobians [angular; linear] of the coordinates
%   COORDS (K indices from 1 into the N joint coordinates); SPACE 'linear',
%   'angular' or 'pose'; V (6 x B) desired twists (only the requested half
%   is read). QD (N x B) = A+ b on the requested rows A of J, each singular
%   direction damped below 1e-2 (docs/IK.md), 0 for coordinates not in
%   COORDS and for targets with NaN or infinite input. DBG has the fields
%   singular_values (S x B, largest first, S = min(rows, K)), rank,
%   manipulability and damping (1 x B). The algorithm and the order of its
%   arithmetic are the C++ and Python solvers'. Part of the runtime of ILK's
%   generated Octave/MATLAB packages.
  [r0, rows] = space_rows(space);
  K = numel(coords);
  b = size(v, 2);
  S = min(rows, K);
  qd = zeros(b, n);
  sv = zeros(b, S);
  rnk = zeros(b, 1);
  manip = zeros(b, 1);
  damp = zeros(b, 1);
  if K > 0 && b > 0
    Jb = permute(reshape(J, 6, K, b), [3 1 2]);
    A = Jb(:, r0 + 1:r0 + rows, :);
    Bv = v(r0 + 1:r0 + rows, :).';
    fin = all(isfinite(reshape(A, b, [])), 2) & all(isfinite(Bv), 2);
    A(~fin, :, :) = 0;
    Bv(~fin, :) = 0;
    [M, wide] = ilk.normal_matrix(A);
    if wide
      rhs = Bv;
    else
      rhs = 0 + reshape(A(:, 1, :), b, K) .* Bv(:, 1);
      for l = 2:rows
        rhs = rhs + reshape(A(:, l, :), b, K) .* Bv(:, l);
      end
    end
    [L, ok] = ilk.chol_factor(M);
    % The rows of M^-1 bound its largest eigenvalue 1/s_min^2.
    eye_ = zeros(b, S, S);
    for i = 1:S
      eye_(:, i, i) = 1;
    end
    Minv = ilk.chol_solve(L, eye_);
    bound = zeros(b, 1);
    for i = 1:S
      sm = 0 + abs(Minv(:, 1, i));
      for l = 2:S
        sm = sm + abs(Minv(:, l, i));
      end
      bound(bound < sm) = sm(bound < sm);
    end
    undamped = ok & isfinite(bound) & (bound * 1e-2 * 1e-2 <= 1);
    Y = ilk.chol_solve(L, rhs);
    damped = fin & ~undamped;
    Y(~undamped, :) = 0;
    need = fin;
    if nargout < 2
      need = damped;
    end
    if any(need)
      idx = find(need);
      [Ev, U] = ilk.symmetric_eigen(M(idx, :, :), true);
      rs = rhs(idx, :);
      s2 = Ev;
      s2(s2 < 0) = 0;
      l2 = zeros(size(s2));
      e2 = 1e-2 * 1e-2;
      low = s2 < e2;
      l2(low) = (1 - s2(low) / e2) * 5e-2 * 5e-2;
      W = 1 ./ (s2 + l2);
      utb = zeros(numel(idx), S);
      for i = 1:S
        t = 0 + U(:, 1, i) .* rs(:, 1);
        for l = 2:S
          t = t + U(:, l, i) .* rs(:, l);
        end
        utb(:, i) = W(:, i) .* t;
      end
      Yd = zeros(numel(idx), S);
      for i = 1:S
        t = 0 + U(:, i, 1) .* utb(:, 1);
        for l = 2:S
          t = t + U(:, i, l) .* utb(:, l);
        end
        Yd(:, i) = t;
      end
      dn = damped(idx);
      Yi = Y(idx, :);
      Yi(dn, :) = Yd(dn, :);
      Y(idx, :) = Yi;
      if nargout > 1
        % Eigenvalues ascending: singular values descending.
        e = Ev(:, S);
        e(e < 0) = 0;
        smax = sqrt(e);
        m_ = ones(numel(idx), 1);
        rk = zeros(numel(idx), 1);
        md = zeros(numel(idx), 1);
        svs = zeros(numel(idx), S);
        for i = 1:S
          e = Ev(:, S + 1 - i);
          e(e < 0) = 0;
          si = sqrt(e);
          svs(:, i) = si;
          m_ = m_ .* si;
          rk = rk + (si > 1e-6 * smax);
          x = si / 1e-2;
          x(~(x < 1)) = 1;  % real roots only: used where si < 1e-2
          dd = sqrt(1 - x .* x) * 5e-2;
          upd = si < 1e-2 & md < dd;
          md(upd) = dd(upd);
        end
        sv(idx, :) = svs;
        manip(idx) = m_;
        rnk(idx) = rk;
        md(~dn) = 0;
        damp(idx) = md;
      end
    end
    if wide
      X = zeros(b, K);
      for c = 1:K
        t = 0 + A(:, 1, c) .* Y(:, 1);
        for l = 2:rows
          t = t + A(:, l, c) .* Y(:, l);
        end
        X(:, c) = t;
      end
    else
      X = Y;
    end
    X(~fin, :) = 0;
    qd(:, coords) = X;
  end
  qd = qd.';
  dbg = struct('singular_values', sv.', 'rank', rnk.', ...
               'manipulability', manip.', 'damping', damp.');
end

function [r0, rows] = space_rows(space)
  switch space
    case 'linear'
      r0 = 3;
      rows = 3;
    case 'angular'
      r0 = 0;
      rows = 3;
    case 'pose'
      r0 = 0;
      rows = 6;
    otherwise
      error('ilk:space', 'ilk.ik_vel: no space %s', mat2str(space));
  end
end
