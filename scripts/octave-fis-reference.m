% Writes Octave evalfis reference outputs for the fuzzy-logic-toolkit's example FIS files
% into tests/fis/reference/ (CI has no Octave; the test suite replays these tables).
%
%   octave --no-gui --quiet scripts/octave-fis-reference.m
%
% Grid: 21 evenly spaced values per input over its Range (linspace), all combinations
% (21^n rows), evaluated with evalfis's default 101 output samples. For Sugeno engines whose
% AggMethod is not 'sum', a second table <name>.sum.tsv is written with AggMethod='sum':
% the toolkit merges rule outputs with equal values by AggMethod before the weighted average,
% which MATLAB and this library do not (docs/formats.md), so the test matches that table and
% docs/formats.md reports the difference from the first.
pkg load fuzzy-logic-toolkit
toolkit = fileparts (which ('evalfis'));
out_dir = fullfile (fileparts (mfilename ('fullpath')), '..', 'tests', 'fis', 'reference');
files = dir (fullfile (toolkit, '*.fis'));
for k = 1:numel (files)
  [~, base] = fileparts (files(k).name);
  fis = readfis (fullfile (toolkit, files(k).name));
  n = numel (fis.input);
  axes = cell (1, n);
  for i = 1:n
    axes{i} = linspace (fis.input(i).range(1), fis.input(i).range(2), 21);
  end
  grids = cell (1, n);
  [grids{:}] = ndgrid (axes{:});
  X = zeros (numel (grids{1}), n);
  for i = 1:n
    X(:, i) = grids{i}(:);
  end
  variants = {'', fis.aggMethod};
  if (strcmp (fis.type, 'sugeno') && !strcmp (fis.aggMethod, 'sum'))
    variants{end + 1} = 'sum';
  end
  for v = 2:numel (variants)
    f = fis;
    f.aggMethod = variants{v};
    Y = evalfis (X, f);
    suffix = '';
    if (v == 3)
      suffix = '.sum';
    end
    fid = fopen (fullfile (out_dir, [base suffix '.tsv']), 'w');
    names = [arrayfun(@(s) s.name, fis.input, 'UniformOutput', false), ...
             arrayfun(@(s) s.name, fis.output, 'UniformOutput', false)];
    fprintf (fid, '%s\n', strjoin (names, "\t"));
    for r = 1:rows (X)
      fprintf (fid, '%s\n', strjoin (arrayfun (@(x) sprintf ('%.17g', x), [X(r, :) Y(r, :)], ...
                                               'UniformOutput', false), "\t"));
    end
    fclose (fid);
  end
end
