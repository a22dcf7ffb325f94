% Evaluates many FIS files with Octave's fuzzy-logic-toolkit in one Octave process (starting
% Octave takes seconds; tests/fis/octave_oracle.py writes the files and compares).
%
%   octave --no-gui --quiet --norc tests/fis/octave_oracle_batch.m MANIFEST
%
% MANIFEST lists one case per line: "FIS_FILE<TAB>INPUTS_FILE<TAB>RESULTS_FILE". INPUTS_FILE
% holds one row of inputs per line (whitespace-separated, 17 significant digits); for each row
% RESULTS_FILE gets the evalfis outputs (101 points, the default) with 17 significant digits,
% the word "fails" for an output on which evalfis fails (the toolkit fails when no rule of a
% Sugeno output fires), and for mom, som and lom files "| " and one flag per output
% (rounding_ties below). A file that readfis refuses gets "readfis-error" on its first line.
1;

function text = row_text (values)
  text = strjoin (arrayfun (@(v) sprintf ('%.17g', v), values, 'UniformOutput', false), ' ');
end

% 1 for an output whose maximum is tied by rounding: a sample within 1e-9 (relative, the
% comparison tolerance) of the
% maximum but not equal to it. Which samples count as "at the maximum" there depends on the
% last bits of the arithmetic, which fis-octave reproduces (docs/formats.md); the oracle counts them.
function ties = rounding_ties (sets)
  ties = zeros (1, columns (sets));
  for o = 1:columns (sets)
    y = sets(:, o);
    m = max (y);
    ties(o) = any (y != m & abs (y - m) <= 1e-9 * abs (m));
  end
end

function text = one_output (fis, o, x)
  f = fis;
  f.output = fis.output(o);
  for i = 1:numel (f.rule)
    f.rule(i).consequent = fis.rule(i).consequent(o);
  end
  try
    text = sprintf ('%.17g', evalfis (x, f));
  catch
    text = 'fails';
  end
end

function evaluate_case (fis_path, inputs_path, results_path)
  out = fopen (results_path, 'w');
  try
    fis = readfis (fis_path);
  catch err
    fprintf (out, 'readfis-error %s\n', strrep (err.message, "\n", ' '));
    fclose (out);
    return;
  end
  X = dlmread (inputs_path);
  % evalfis refuses inputs outside an input's Range (MATLAB evaluates them, with a warning).
  % The inference never reads an input's range, so widening it lets Octave evaluate them.
  for j = 1:columns (X)
    fis.input(j).range = [min([fis.input(j).range(1); X(:, j)]), max([fis.input(j).range(2); X(:, j)])];
  end
  of_maximum = any (strcmp (fis.defuzzMethod, {'mom', 'som', 'lom'}));
  for r = 1:rows (X)
    try
      if (of_maximum)
        [y, ~, ~, sets] = evalfis (X(r, :), fis);
        fprintf (out, '%s | %s\n', row_text (y), row_text (rounding_ties (sets)));
      else
        fprintf (out, '%s\n', row_text (evalfis (X(r, :), fis)));
      end
    catch
      % The toolkit fails the whole row when no rule of one Sugeno output fires: evaluate
      % each output on its own to say which.
      values = cell (1, columns (fis.output));
      for o = 1:columns (fis.output)
        values{o} = one_output (fis, o, X(r, :));
      end
      fprintf (out, '%s\n', strjoin (values, ' '));
    end
  end
  fclose (out);
end

warning ('off', 'all');
pkg load fuzzy-logic-toolkit
args = argv ();
manifest = fopen (args{1}, 'r');
line = fgetl (manifest);
while (ischar (line))
  parts = strsplit (line, "\t");
  if (numel (parts) == 3)
    evaluate_case (parts{1}, parts{2}, parts{3});
  end
  line = fgetl (manifest);
end
fclose (manifest);
