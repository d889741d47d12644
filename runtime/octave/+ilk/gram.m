function H = gram(A)
%GRAM A' A of A (b x R x K), each entry summed over the rows in order.
%   Internal to the IK runtime of ILK's generated Octave/MATLAB packages.
  b = size(A, 1);
  R = size(A, 2);
  K = size(A, 3);
  H = zeros(b, K, K);
  for i = 1:K
    for j = 1:K
      s = 0 + A(:, 1, i) .* A(:, 1, j);
      for r = 2:R
        s = s + A(:, r, i) .* A(:, r, j);
      end
      H(:, i, j) = s;
    end
  end
end
