function e = orientation_error(Rd, Ra)
%ORIENTATION_ERROR rotvec(Rd Ra') of rotations Rd, Ra (b x 3 x 3), b x 3:
%   the orientation error position IK drives to zero, angle in [0, pi],
%   the products summed in order (ilk::orientation_error). Internal to the
%   IK runtime of ILK's generated Octave/MATLAB packages.
  b = size(Rd, 1);
  P = zeros(b, 3, 3);
  for i = 1:3
    for j = 1:3
      P(:, i, j) = (Rd(:, i, 1) .* Ra(:, j, 1) + Rd(:, i, 2) .* Ra(:, j, 2)) ...
                   + Rd(:, i, 3) .* Ra(:, j, 3);
    end
  end
  e = ilk.rotation_vector(P);
end
