// fuzzy studio: the page. Plain JavaScript, no build step, nothing fetched but the studio's
// own API. Every number shown is the library's: the page computes nothing about the engine;
// it only edits text and asks the server (Engine::explain, the plot module, the readers and
// writers) what the text means.
//
// The page is six classic scripts loaded in order with `defer`, sharing one global scope (no
// modules: each asset request must carry the token, and an `import` would not): this file
// (state, the API call, number formatting), edits.js, viewer.js, variables.js,
// rules_surface.js, and studio.js, which starts the page.
'use strict';

const token = document.querySelector('meta[name="fuzzy-token"]').content;
const $ = (id) => document.getElementById(id);

const state = {
  file: '', format: 'json',
  text: '',          // the text being edited (may be invalid)
  loadedText: '',    // the file's content when loaded or last saved
  model: null,       // the live engine's variables and rules (last valid text)
  pictures: null,
  validText: '',
  error: null,       // the library's error for `text`, or null
  inputs: [],        // one value per input: the sliders
  undo: [], redo: [],
  compileSeq: 0,
  selected: null,    // {io, variable, term} whose vertices can be dragged
};

// Measured by the browser test and docs/studio.md: slider event to updated picture, in ms.
window.studio = { latencies: [], drawn: [], explained: 0, rulesDrawn: 0, surfaces: 0, compiled: 0, state };

async function api(path, body) {
  const init = { method: body === undefined ? 'GET' : 'POST', headers: { 'X-Fuzzy-Token': token } };
  if (body !== undefined) {
    init.headers['Content-Type'] = 'application/json';
    init.body = JSON.stringify(body);
  }
  const response = await fetch('/api/' + path, init);
  let data;
  try { data = await response.json(); } catch (e) { data = { message: response.statusText }; }
  return { status: response.status, data };
}

// ---------- numbers as the CLI prints them ----------
// "%.9g", as `fuzzy eval` and `fuzzy explain` print by default.
function g9(v) {
  if (v === null || v === undefined || Number.isNaN(v)) return 'nan';
  if (!Number.isFinite(v)) return v > 0 ? 'inf' : '-inf';
  if (v === 0) return '0';
  const exponent = Math.floor(Math.log10(Math.abs(v)));
  if (exponent < -4 || exponent >= 9) {
    let [m, e] = v.toExponential(8).split('e');
    if (m.includes('.')) m = m.replace(/0+$/, '').replace(/\.$/, '');
    const n = parseInt(e, 10);
    return m + 'e' + (n < 0 ? '-' : '+') + String(Math.abs(n)).padStart(2, '0');
  }
  let s = v.toPrecision(9);
  if (s.includes('.')) s = s.replace(/0+$/, '').replace(/\.$/, '');
  return s;
}
const short = (v) => (v === null || Number.isNaN(v) ? 'nan' : String(Number(v.toPrecision(4))));
const escapeHtml = (s) => String(s).replace(/[&<>"']/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;', "'": '&#39;' })[c]);

