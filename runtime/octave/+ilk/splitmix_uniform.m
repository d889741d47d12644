function [u, state] = splitmix_uniform(state)
%SPLITMIX_UNIFORM Advances every SplitMix64 state once (ilk::Rng::uniform):
%   STATE is b x 4, a 64-bit state per row in four 16-bit limbs, lowest
%   first, held exactly in doubles (MATLAB's uint64 arithmetic saturates);
%   U (b x 1) is double(next() >> 11) / 2^53. Internal to the IK runtime
%   of ILK's generated Octave/MATLAB packages.
  state = add64(state, [31765, 32586, 31161, 40503]);  % 0x9E3779B97F4A7C15
  z = state;
  z = mul64(bitxor(z, shr64(z, 30)), [58809, 7396, 18285, 48984]);
  % 0xBF58476D1CE4E5B9, then 0x94D049BB133111EB
  z = mul64(bitxor(z, shr64(z, 27)), [4587, 4913, 18875, 38096]);
  z = bitxor(z, shr64(z, 31));
  z = shr64(z, 11);
  u = (((z(:, 4) * 65536 + z(:, 3)) * 65536 + z(:, 2)) * 65536 + z(:, 1)) ...
      / 9007199254740992;
end

function z = add64(a, c)
  z = a;
  carry = zeros(size(a, 1), 1);
  for k = 1:4
    s = a(:, k) + c(k) + carry;
    z(:, k) = mod(s, 65536);
    carry = floor(s / 65536);
  end
end

function z = shr64(a, s)
  q = floor(s / 16);
  r = mod(s, 16);
  z = zeros(size(a));
  for k = 1:4
    lo = 0;
    if k + q <= 4
      lo = floor(a(:, k + q) / 2 ^ r);
    end
    hi = 0;
    if k + q + 1 <= 4
      hi = mod(a(:, k + q + 1), 2 ^ r) * 2 ^ (16 - r);
    end
    z(:, k) = lo + hi;
  end
end

function z = mul64(a, c)
  z = zeros(size(a));
  carry = zeros(size(a, 1), 1);
  for k = 1:4
    acc = carry;
    for i = 1:k
      acc = acc + a(:, i) * c(k - i + 1);
    end
    z(:, k) = mod(acc, 65536);
    carry = floor(acc / 65536);
  end
end
