function [ev, V] = symmetric_eigen(A, vectors)
%SYMMETRIC_EIGEN Cyclic Jacobi (detail::symmetricEigen, at most 60 sweeps)
%   on every symmetric matrix of A (b x N x N): eigenvalues ascending
%   (b x N) and, if VECTORS, the eigenvectors as columns (b x N x N). Each
%   matrix stops when its own off-diagonal norm is small, as the C++ loop
%   breaks. Internal to the IK runtime of ILK's generated Octave/MATLAB
%   packages.
  b = size(A, 1);
  N = size(A, 2);
  V = [];
  if vectors
    V = zeros(b, N, N);
    for i = 1:N
      V(:, i, i) = 1;
    end
  end
  active = true(b, 1);
  for sweep = 1:60
    diag_ = 0 + A(:, 1, 1) .* A(:, 1, 1);
    for p = 2:N
      diag_ = diag_ + A(:, p, p) .* A(:, p, p);
    end
    off = zeros(b, 1);
    first = true;
    for p = 1:N
      for q = p + 1:N
        t = A(:, p, q) .* A(:, p, q);
        if first
          off = 0 + t;
          first = false;
        else
          off = off + t;
        end
      end
    end
    active = active & (off > 1e-34 * diag_);
    if ~any(active)
      break;
    end
    for p = 1:N
      for q = p + 1:N
        apq = A(:, p, q);
        m = active & (apq ~= 0);
        if ~any(m)
          continue;
        end
        theta = (A(:, q, q) - A(:, p, p)) ./ (2 * apq);
        at = abs(theta);
        sgn = ones(b, 1);
        sgn(~(theta >= 0)) = -1;
        t = sgn ./ (at + sqrt(theta .* theta + 1));
        t(~(at <= 1e150)) = 0;
        c = 1 ./ sqrt(t .* t + 1);
        s = t .* c;
        kp = A(:, :, p);
        kq = A(:, :, q);
        A(m, :, p) = c(m) .* kp(m, :) - s(m) .* kq(m, :);
        A(m, :, q) = s(m) .* kp(m, :) + c(m) .* kq(m, :);
        pk = A(:, p, :);
        qk = A(:, q, :);
        A(m, p, :) = c(m) .* pk(m, 1, :) - s(m) .* qk(m, 1, :);
        A(m, q, :) = s(m) .* pk(m, 1, :) + c(m) .* qk(m, 1, :);
        A(m, p, q) = 0;
        A(m, q, p) = 0;
        if vectors
          vp = V(:, :, p);
          vq = V(:, :, q);
          V(m, :, p) = c(m) .* vp(m, :) - s(m) .* vq(m, :);
          V(m, :, q) = s(m) .* vp(m, :) + c(m) .* vq(m, :);
        end
      end
    end
  end
  ev = zeros(b, N);
  for i = 1:N
    ev(:, i) = A(:, i, i);
  end
  % Selection sort, strict <, eigenvectors along: the C++ order of ties.
  for i = 1:N
    mi = i * ones(b, 1);
    mv = ev(:, i);
    for j = i + 1:N
      lt = ev(:, j) < mv;
      mi(lt) = j;
      mv(lt) = ev(lt, j);
    end
    old = ev(:, i);
    if vectors
      oldc = V(:, :, i);
    end
    for j = i + 1:N
      sel = mi == j;
      ev(sel, j) = old(sel);
      if vectors
        V(sel, :, i) = V(sel, :, j);
        V(sel, :, j) = oldc(sel, :);
      end
    end
    ev(:, i) = mv;
  end
end
