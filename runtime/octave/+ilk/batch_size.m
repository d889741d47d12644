function n = batch_size(fn, varargin)
%BATCH_SIZE The number of configurations of a generated function's arguments.
%   N = ilk.batch_size(FN, X1, R1, C1, NAME1, ...) checks that every argument
%   Xi is a real double array of Ri x Ci pages (Ci = 1: an Ri x N matrix;
%   else Ri x Ci x N) with finite values, all with the same N, and returns
%   N. Errors name function FN and the argument. Part of the runtime of
%   ILK's generated Octave/MATLAB packages (docs/Octave.md).
  n = -1;
  for k = 1:4:numel(varargin)
    x = varargin{k};
    r = varargin{k + 1};
    c = varargin{k + 2};
    name = varargin{k + 3};
    if ~isa(x, 'double') || ~isreal(x)
      error('ilk:type', '%s: argument %s must be a real double array', ...
            fn, name);
    end
    s = size(x);
    if c == 1
      ok = numel(s) == 2 && s(1) == r;
      m = s(2);
      want = sprintf('%dxN', r);
    else
      s(end + 1:3) = 1;
      ok = numel(s) == 3 && s(1) == r && s(2) == c;
      m = s(3);
      want = sprintf('%dx%dxN', r, c);
    end
    if ~ok
      error('ilk:size', '%s: argument %s must be %s, not %s', fn, name, ...
            want, mat2str(size(x)));
    end
    if ~all(isfinite(x(:)))
      error('ilk:value', '%s: argument %s has NaN or infinite values', ...
            fn, name);
    end
    if n >= 0 && m ~= n
      error('ilk:size', ['%s: argument %s has %d configurations, the ' ...
            'earlier ones %d'], fn, name, m, n);
    end
    n = m;
  end
  if n < 0
    n = 1;
  end
end
