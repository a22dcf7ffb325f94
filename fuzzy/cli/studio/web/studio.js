// fuzzy studio: the page's start-up, text and history, compiling, saving (see common.js).
'use strict';

// ---------- text, history, compiling ----------
function setText(text, record = true) {
  if (text === state.text) return;
  if (record) {
    state.undo.push(state.text);
    if (state.undo.length > 500) state.undo.shift();
    state.redo = [];
  }
  state.text = text;
  if ($('editor').value !== text) $('editor').value = text;
  updateButtons();
  compileNow();
}

function updateButtons() {
  $('undo').disabled = state.undo.length === 0;
  $('redo').disabled = state.redo.length === 0;
  $('dirty').textContent = state.text === state.loadedText ? '' : ' \u2022 edited';
}

function undo() {
  if (!state.undo.length) return;
  state.redo.push(state.text);
  const text = state.undo.pop();
  state.text = '\u0000';  // forces setText to apply it
  setText(text, false);
}

function redo() {
  if (!state.redo.length) return;
  state.undo.push(state.text);
  const text = state.redo.pop();
  state.text = '\u0000';
  setText(text, false);
}

async function compileNow() {
  const seq = ++state.compileSeq;
  const text = state.text;
  const { status, data } = await api('compile', { text });
  if (seq !== state.compileSeq) return;  // a newer text is on its way
  if (status !== 200) return showError({ message: data.message });
  applyCompile(data, text);
}

function applyCompile(result, text) {
  window.studio.compiled++;
  if (!result.ok) {
    showError(result.error);
    return;
  }
  showError(null);
  const previous = state.model;
  state.model = result.model;
  state.pictures = result.pictures;
  state.validText = text;
  // Slider values survive edits by input name; new inputs start at mid-range.
  const old = new Map(previous ? previous.inputs.map((v, i) => [v.name, state.inputs[i]]) : []);
  state.inputs = state.model.inputs.map((v) => (old.has(v.name) ? old.get(v.name) : (v.min + v.max) / 2));
  $('engine-type').textContent = `${state.format.toUpperCase()} \u00b7 ${state.model.type} \u00b7 ${state.model.inputs.length} inputs, ${state.model.outputs.length} outputs, ${state.model.blocks.reduce((n, b) => n + b.rules.length, 0)} rules`;
  const structureChanged = !previous || JSON.stringify(previous.inputs.map((v) => [v.name, v.min, v.max])) !==
    JSON.stringify(state.model.inputs.map((v) => [v.name, v.min, v.max]));
  if (structureChanged) renderSliders();
  renderVariables();
  renderBlocks();
  renderSurfaceControls();
  requestExplain(null);
  requestSurface();
}

function showError(error) {
  state.error = error;
  $('error-bar').hidden = !error;
  $('error-message').textContent = error ? error.message : '';
  $('error-goto').hidden = !(error && error.location);
}

// Selects the error's place in the text: line:column, "line N", or a JSON pointer.
function gotoError() {
  const error = state.error;
  if (!error || !error.location) return;
  const text = state.text;
  let start = -1, end = -1;
  let m;
  if ((m = /^(\d+):(\d+)$/.exec(error.location)) || (m = /^line (\d+)/.exec(error.location))) {
    const line = Number(m[1]);
    let at = 0;
    for (let n = 1; n < line && at !== -1; n++) at = text.indexOf('\n', at) + 1 || -1;
    if (at >= 0) {
      const lineEnd = text.indexOf('\n', at) === -1 ? text.length : text.indexOf('\n', at);
      start = m[2] ? Math.min(at + Number(m[2]) - 1, lineEnd) : at;
      end = m[2] ? Math.min(start + 1, lineEnd) : lineEnd;
    }
  } else if (error.location.startsWith('/')) {
    try {
      let pointer = error.location;
      let node = null;
      while (!(node = jsonAt(jsonTree(text), pointer)) && pointer) pointer = pointer.slice(0, pointer.lastIndexOf('/'));
      if (node) { start = node.start; end = node.end; }
    } catch (e) { /* the text is not JSON: nothing to point at */ }
  }
  showView('text');
  const editor = $('editor');
  editor.focus();
  if (start >= 0) {
    editor.setSelectionRange(start, end);
    const line = text.slice(0, start).split('\n').length;
    editor.scrollTop = Math.max(0, (line - 5) * parseFloat(getComputedStyle(editor).lineHeight));
  }
}

// ---------- saving ----------
async function save() {
  const status = $('save-status');
  status.classList.remove('bad');
  if (state.error) {
    status.classList.add('bad');
    status.textContent = 'not saved: the text has errors (see above)';
    return;
  }
  const text = state.text;
  const { status: code, data } = await api('save', { text });
  if (code === 200) {
    state.loadedText = text;
    updateButtons();
    status.textContent = `saved (previous version in ${data.backup.split('/').pop()})`;
  } else if (code === 409 && data.conflict) {
    status.classList.add('bad');
    status.textContent = 'not saved: the file changed on disk';
    openConflict(data);
  } else {
    status.classList.add('bad');
    status.textContent = 'not saved: ' + (data.error ? data.error.message : data.message);
  }
}

// A line diff (longest common subsequence) between the file on disk and the page's text.
function lineDiff(a, b) {
  const x = a.split('\n'), y = b.split('\n');
  if (x.length * y.length > 4e6) return [['-', '(too long to compare line by line)']];
  const n = x.length, m = y.length;
  const lcs = Array.from({ length: n + 1 }, () => new Uint32Array(m + 1));
  for (let i = n - 1; i >= 0; i--) for (let j = m - 1; j >= 0; j--) lcs[i][j] = x[i] === y[j] ? lcs[i + 1][j + 1] + 1 : Math.max(lcs[i + 1][j], lcs[i][j + 1]);
  const out = [];
  let i = 0, j = 0;
  while (i < n || j < m) {
    if (i < n && j < m && x[i] === y[j]) { out.push([' ', x[i]]); i++; j++; }
    else if (j < m && (i === n || lcs[i][j + 1] >= lcs[i + 1][j])) { out.push(['+', y[j]]); j++; }
    else { out.push(['-', x[i]]); i++; }
  }
  // Only the changed lines with two lines of context.
  return out.filter((line, k) => out.slice(Math.max(0, k - 2), k + 3).some((l) => l[0] !== ' '));
}

function openConflict(data) {
  $('conflict-message').textContent = data.message;
  const disk = data.disk_text === null ? '' : data.disk_text;
  $('conflict-diff').innerHTML = lineDiff(disk, state.text).map(([kind, line]) =>
    `<span class="${kind === '-' ? 'del' : kind === '+' ? 'add' : ''}">${kind} ${escapeHtml(line)}</span>`).join('\n');
  const dot = state.file.lastIndexOf('.');
  $('conflict-name').value = dot > 0 ? state.file.slice(0, dot) + '-edited' + state.file.slice(dot) : state.file + '-edited';
  $('conflict-status').textContent = '';
  $('conflict').showModal();
}

async function reloadFromDisk() {
  const { status, data } = await api('reload', {});
  if (status !== 200) { $('conflict-status').textContent = data.message; return; }
  state.loadedText = data.text;
  setText(data.text);  // the edits stay one Undo away
  $('conflict').close();
  $('save-status').classList.remove('bad');
  $('save-status').textContent = 'reloaded from disk';
}

async function saveAs() {
  const name = $('conflict-name').value.trim();
  const text = state.text;
  const { status, data } = await api('save-as', { text, name });
  if (status !== 200) { $('conflict-status').textContent = data.error ? data.error.message : data.message; return; }
  state.file = data.name;
  state.loadedText = text;
  $('file-name').textContent = data.name;
  document.title = data.name + ' \u00b7 fuzzy studio';
  updateButtons();
  $('conflict').close();
  $('save-status').classList.remove('bad');
  $('save-status').textContent = 'saved as ' + data.name;
}

// ---------- views and start-up ----------
function showView(name) {
  for (const button of document.querySelectorAll('#tabs button')) button.classList.toggle('active', button.dataset.view === name);
  for (const view of document.querySelectorAll('.view')) view.classList.toggle('active', view.id === 'view-' + name);
  if (name === 'surface') requestSurface();
}

function bind() {
  for (const button of document.querySelectorAll('#tabs button')) button.addEventListener('click', () => showView(button.dataset.view));
  $('undo').addEventListener('click', undo);
  $('redo').addEventListener('click', redo);
  $('save').addEventListener('click', save);
  $('error-goto').addEventListener('click', gotoError);
  $('conflict-reload').addEventListener('click', reloadFromDisk);
  $('conflict-save-as').addEventListener('click', saveAs);
  $('conflict-cancel').addEventListener('click', () => $('conflict').close());
  for (const id of ['surface-output', 'surface-x', 'surface-y']) {
    $(id).addEventListener('change', () => { updateSurfaceSliders(); requestSurface(); });
  }
  const editor = $('editor');
  let burst = null, compileTimer = null;
  editor.addEventListener('input', () => {
    // A burst of typing is one undo step; the library checks the text 150 ms after the last key.
    if (burst === null) { state.undo.push(state.text); state.redo = []; }
    clearTimeout(burst);
    burst = setTimeout(() => { burst = null; }, 1000);
    state.text = editor.value;
    updateButtons();
    clearTimeout(compileTimer);
    compileTimer = setTimeout(compileNow, 150);
  });
  const position = () => {
    const before = editor.value.slice(0, editor.selectionStart).split('\n');
    $('cursor-position').textContent = `line ${before.length}, column ${before[before.length - 1].length + 1}`;
  };
  editor.addEventListener('keyup', position);
  editor.addEventListener('click', position);
  document.addEventListener('keydown', (e) => {
    if (!(e.ctrlKey || e.metaKey)) return;
    const key = e.key.toLowerCase();
    if (key === 's') { e.preventDefault(); save(); }
    else if (key === 'z' && !e.shiftKey) { e.preventDefault(); undo(); }
    else if ((key === 'z' && e.shiftKey) || key === 'y') { e.preventDefault(); redo(); }
  });
  window.addEventListener('beforeunload', (e) => { if (state.text !== state.loadedText) e.preventDefault(); });
}

async function start() {
  bind();
  const { status, data } = await api('state');
  if (status !== 200) { showError({ message: data.message }); return; }
  state.file = data.file;
  state.format = data.format.startsWith('fis') ? data.format : data.format;
  state.text = data.text;
  state.loadedText = data.text;
  $('editor').value = data.text;
  $('file-name').textContent = data.file;
  document.title = data.file + ' \u00b7 fuzzy studio';
  updateButtons();
  applyCompile(data.compile, data.text);
  document.body.dataset.ready = 'true';
}

start();
