function r = rotation_vector(M)
%ROTATION_VECTOR The rotation vector (b x 3) of every rotation M (b x 3 x 3):
%   through its quaternion as Eigen's Quaternion(R) computes it, exact at
%   pi (rots.h's rotation_vector). Internal to the IK runtime of ILK's
%   generated Octave/MATLAB packages.
  b = size(M, 1);
  m = @(i, j) M(:, i + 1, j + 1);
  tr = (m(0, 0) + m(1, 1)) + m(2, 2);
  t = sqrt(tr + 1.0);
  q = zeros(b, 4);
  q(:, 4) = 0.5 * t;
  t = 0.5 ./ t;
  q(:, 1) = (m(2, 1) - m(1, 2)) .* t;
  q(:, 2) = (m(0, 2) - m(2, 0)) .* t;
  q(:, 3) = (m(1, 0) - m(0, 1)) .* t;
  big = zeros(b, 1);
  big(m(1, 1) > m(0, 0)) = 1;
  mii = m(0, 0);
  mii(big == 1) = M(big == 1, 2, 2);
  big(m(2, 2) > mii) = 2;
  other = ~(tr > 0);
  for i = 0:2
    j = mod(i + 1, 3);
    k = mod(i + 2, 3);
    t = sqrt(((m(i, i) - m(j, j)) - m(k, k)) + 1.0);
    qi = zeros(b, 4);
    qi(:, i + 1) = 0.5 * t;
    t = 0.5 ./ t;
    qi(:, 4) = (m(k, j) - m(j, k)) .* t;
    qi(:, j + 1) = (m(j, i) + m(i, j)) .* t;
    qi(:, k + 1) = (m(k, i) + m(i, k)) .* t;
    sel = other & (big == i);
    q(sel, :) = qi(sel, :);
  end
  neg = q(:, 4) < 0;
  q(neg, :) = -q(neg, :);
  s = sqrt((q(:, 1) .* q(:, 1) + q(:, 2) .* q(:, 2)) + q(:, 3) .* q(:, 3));
  f = (2.0 * atan2(s, q(:, 4))) ./ s;
  r = q(:, 1:3) .* f;
  r(s < 1e-300, :) = 0;
end
