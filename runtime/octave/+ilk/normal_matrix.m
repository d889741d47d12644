function [M, wide] = normal_matrix(A)
%NORMAL_MATRIX A A' when A (b x R x K) is at least as wide as tall, else
%   A' A (detail::normalMatrix), each entry summed in order. Internal to
%   the IK runtime of ILK's generated Octave/MATLAB packages.
  wide = size(A, 3) >= size(A, 2);
  if wide
    M = ilk.gram(permute(A, [1 3 2]));  % A A' = (A')' A'
  else
    M = ilk.gram(A);
  end
end
