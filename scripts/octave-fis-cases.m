% Writes Octave evalfis outputs for the small FIS cases of tests/fis/octave_cases/ (each a
% cause of a difference the oracle found, docs/formats.md): for every NAME.fis, the input
% rows of NAME.in (one row per line) and evalfis's outputs go to NAME.tsv, NaN for an output
% on which evalfis fails (no rule of a Sugeno output left a weight). CI has no Octave; the test
% suite replays these tables ("fis: the oracle's cases match evalfis", test_fis_reader.cpp).
%
%   octave --no-gui --quiet scripts/octave-fis-cases.m
pkg load fuzzy-logic-toolkit
warning ('off', 'all');
dir_cases = fullfile (fileparts (mfilename ('fullpath')), '..', 'tests', 'fis', 'octave_cases');
files = dir (fullfile (dir_cases, '*.fis'));
for k = 1:numel (files)
  [~, base] = fileparts (files(k).name);
  fis = readfis (fullfile (dir_cases, files(k).name));
  X = dlmread (fullfile (dir_cases, [base '.in']));
  fid = fopen (fullfile (dir_cases, [base '.tsv']), 'w');
  names = [arrayfun(@(s) s.name, fis.input, 'UniformOutput', false), ...
           arrayfun(@(s) s.name, fis.output, 'UniformOutput', false)];
  fprintf (fid, '%s\n', strjoin (names, "\t"));
  for r = 1:rows (X)
    y = zeros (1, columns (fis.output));
    for o = 1:columns (fis.output)
      % One output at a time: evalfis fails the whole row when one Sugeno output fails.
      f = fis;
      f.output = fis.output(o);
      for i = 1:numel (f.rule)
        f.rule(i).consequent = fis.rule(i).consequent(o);
      end
      try
        y(o) = evalfis (X(r, :), f);
      catch
        y(o) = NaN;
      end
    end
    fprintf (fid, '%s\n', strjoin (arrayfun (@(x) sprintf ('%.17g', x), [X(r, :) y], ...
                                             'UniformOutput', false), "\t"));
  end
  fclose (fid);
end
