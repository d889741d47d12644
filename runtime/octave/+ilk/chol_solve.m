function X = chol_solve(L, B)
%CHOL_SOLVE L L' x = B (detail::choleskySolve) for B (b x N), or (b x N x M)
%   with M right-hand sides, each solved as the C++ solves one. Internal to
%   the IK runtime of ILK's generated Octave/MATLAB packages.
  N = size(L, 2);
  X = B;
  if N == 0
    return;
  end
  for i = 1:N
    s = X(:, i, :);
    for k = 1:i - 1
      s = s - L(:, i, k) .* X(:, k, :);
    end
    X(:, i, :) = s ./ L(:, i, i);
  end
  for i = N:-1:1
    s = X(:, i, :);
    for k = i + 1:N
      s = s - L(:, k, i) .* X(:, k, :);
    end
    X(:, i, :) = s ./ L(:, i, i);
  end
end
