function [L, ok] = chol_factor(H)
%CHOL_FACTOR Cholesky factors (detail::choleskyFactor) of every matrix of H
%   (b x N x N): L holds them in its lower triangle; ok says which
%   succeeded (the others hold meaningless numbers). Internal to the IK
%   runtime of ILK's generated Octave/MATLAB packages.
  L = H;
  b = size(H, 1);
  N = size(H, 2);
  ok = true(b, 1);
  for j = 1:N
    d = L(:, j, j);
    for k = 1:j - 1
      d = d - L(:, j, k) .* L(:, j, k);
    end
    ok = ok & (d > 0) & isfinite(d);
    d = sqrt(d);
    L(:, j, j) = d;
    if j < N
      s = L(:, j + 1:N, j);
      for k = 1:j - 1
        s = s - L(:, j + 1:N, k) .* L(:, j, k);
      end
      L(:, j + 1:N, j) = s ./ d;
    end
  end
end
