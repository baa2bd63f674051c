## The Octave oracle of tests/lti: c2d with "prewarp" and "matched", which SciPy lacks. Run as
##   octave --no-gui -q octave_oracle.m SPEC.json RESULT.json
## (fixed arguments: the C++ test writes the spec file). spec: {"c2d": [{"zeros": [[re, im]...],
## "poles": [...], "gain": k, "dt": s, "method": "prewarp"|"matched", "prewarp_hz": f, "hz": [...]}]}
## result: {"c2d": [{"re": [...], "im": [...]}]}
pkg load control
args = argv ();
spec = jsondecode (fileread (args{1}));
out = struct ("c2d", {{}});
items = spec.c2d;
for i = 1:numel (items)
  if (iscell (items))
    it = items{i};
  else
    it = items(i);
  endif
  if (isempty (it.zeros))
    zc = zeros (0, 1);
  else
    zc = complex (it.zeros(:, 1), it.zeros(:, 2));
  endif
  pc = complex (it.poles(:, 1), it.poles(:, 2));
  f = it.hz(:);
  zz = exp (2i * pi * f * it.dt);
  if (strcmp (it.method, "prewarp"))
    sysd = c2d (ss (zpk (zc, pc, it.gain)), it.dt, "prewarp", 2 * pi * it.prewarp_hz);
    [a, b, c, d] = ssdata (sysd);
    h = zeros (numel (f), 1);
    for k = 1:numel (f)
      h(k) = c * ((zz(k) * eye (rows (a)) - a) \ b) + d;
    endfor
  else
    sysd = c2d (zpk (zc, pc, it.gain), it.dt, "matched");
    [zd, pd, kd] = zpkdata (sysd, "vector");
    h = kd * ones (numel (f), 1);
    for k = 1:numel (f)
      h(k) = h(k) * prod (zz(k) - zd) / prod (zz(k) - pd);
    endfor
  endif
  out.c2d{end + 1} = struct ("re", real (h)', "im", imag (h)');
endfor
fid = fopen (args{2}, "w");
fputs (fid, jsonencode (out));
fclose (fid);
