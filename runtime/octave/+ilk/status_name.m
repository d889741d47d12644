function s = status_name(status)
%STATUS_NAME The name of a position IK status (ilk::ik_status_name).
%   S = ilk.status_name(STATUS): 0 'converged', 1 'iteration budget',
%   2 'time budget', 3 'singular', 4 'invalid input', else '?'. Part of the
%   runtime of ILK's generated Octave/MATLAB packages.
  names = {'converged', 'iteration budget', 'time budget', 'singular', ...
           'invalid input'};
  if isscalar(status) && status == floor(status) && status >= 0 && ...
     status < numel(names)
    s = names{status + 1};
  else
    s = '?';
  end
end
