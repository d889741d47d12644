function [M, wide] = normal_matrix(A)
%NORMAL_MATRIX A A' when A (b x R x K) is at least as wide as tall, else
%   A' A (detail::normalMatrix), each entry summed in order. Internal to
%   the IK runtime of ILK's generated Octave/MATLAB packages.
  b = size(A, 1);
  R = size(A, 2);
  K = size(A, 3);
  wide = K >= R;
  if wide
    M = zeros(b, R, R);
    for i = 1:R
      for j = 1:R
        s = 0 + A(:, i, 1) .* A(:, j, 1);
        for l = 2:K
          s = s + A(:, i, l) .* A(:, j, l);
        end
        M(:, i, j) = s;
      end
    end
  else
    M = ilk.gram(A);
  end
end
