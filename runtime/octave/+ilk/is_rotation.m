function ok = is_rotation(R)
%IS_ROTATION Whether every R (b x 3 x 3) is a rotation (detail::isRotation:
%   finite, orthonormal within 1e-6, determinant > 0). Internal to the IK
%   runtime of ILK's generated Octave/MATLAB packages.
  b = size(R, 1);
  fin = all(isfinite(reshape(R, b, 9)), 2);
  R(~fin, :, :) = 0;
  worst = zeros(b, 1);
  for i = 1:3
    for j = 1:3
      d = (R(:, 1, i) .* R(:, 1, j) + R(:, 2, i) .* R(:, 2, j)) + ...
          R(:, 3, i) .* R(:, 3, j);
      d = abs(d - (i == j));
      worst(worst < d) = d(worst < d);
    end
  end
  r = @(i, j) R(:, i + 1, j + 1);
  det_ = (r(0, 0) .* (r(1, 1) .* r(2, 2) - r(1, 2) .* r(2, 1)) - ...
          r(0, 1) .* (r(1, 0) .* r(2, 2) - r(1, 2) .* r(2, 0))) + ...
         r(0, 2) .* (r(1, 0) .* r(2, 1) - r(1, 1) .* r(2, 0));
  ok = fin & (worst < 1e-6) & (det_ > 0);
end
