function cfg = ik_pos_config(varargin)
%IK_POS_CONFIG The settings of position IK, ilk::ik_pos_cfg's defaults.
%   CFG = ilk.ik_pos_config() is a struct with the fields and defaults of
%   the C++ and Python solvers (docs/IK.md):
%     eps_pos_err_norm 1e-6 (m), eps_or_err_norm 1e-6 (rad): tolerances;
%     max_iter 500: iterations over all restarts; ls_damping 1e-3: initial
%     Levenberg-Marquardt damping; max_step 1: largest change of a
%     coordinate per iteration; max_restarts 50; stall_iter 4: iterations
%     without a 0.1 % decrease that make a stall; max_time 0: seconds for
%     the whole call (0: none); seed 1: of the restarts (an integer below
%     2^53); dt 0.004: kept for the original kul::ik_pos_cfg, no effect.
%   CFG = ilk.ik_pos_config('max_iter', 100, ...) sets fields by name; a
%   struct passed to a solver may omit fields, which take these defaults.
%   Part of the runtime of ILK's generated Octave/MATLAB packages.
  cfg = struct('eps_pos_err_norm', 1e-6, 'eps_or_err_norm', 1e-6, ...
               'max_iter', 500, 'ls_damping', 1e-3, 'max_step', 1, ...
               'max_restarts', 50, 'stall_iter', 4, 'max_time', 0, ...
               'seed', 1, 'dt', 0.004);
  if mod(numel(varargin), 2) ~= 0
    error('ilk:config', 'ilk.ik_pos_config takes name, value pairs');
  end
  for k = 1:2:numel(varargin)
    name = varargin{k};
    if ~ischar(name) || ~isfield(cfg, name)
      error('ilk:config', 'ilk.ik_pos_config: no setting %s', ...
            mat2str(name));
    end
    cfg.(name) = varargin{k + 1};
  end
end
