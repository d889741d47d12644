function r = select(c, a, b)
%SELECT Elementwise choice: a where c is true, else b (ILK's select op).
%   R = ilk.select(C, A, B) broadcasts C, A and B to one size. Part of the
%   runtime of ILK's generated Octave/MATLAB packages (docs/Octave.md).
  z = zeros(size(c + a + b));
  r = b + z;
  a = a + z;
  c = logical(c + z);
  r(c) = a(c);
end
