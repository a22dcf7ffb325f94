// fuzzy studio: the rule viewer (see common.js).
'use strict';

// ---------- rule viewer ----------
function renderSliders() {
  for (const [containerId, except] of [['sliders', null], ['surface-sliders', 'surface']]) {
    const container = $(containerId);
    container.textContent = '';
    state.model.inputs.forEach((variable, i) => {
      const row = document.createElement('div');
      row.className = 'slider';
      row.dataset.input = variable.name;
      if (except) row.dataset.surfaceInput = String(i);
      const step = (variable.max - variable.min) / 200;
      row.innerHTML = `<span class="name" title="${escapeHtml(variable.name)}">${escapeHtml(variable.name)}${variable.unit ? ' [' + escapeHtml(variable.unit) + ']' : ''}</span>` +
        `<input type="range" min="${variable.min}" max="${variable.max}" step="${step}" value="${state.inputs[i]}" aria-label="${escapeHtml(variable.name)}">` +
        `<input type="number" step="any" value="${state.inputs[i]}" aria-label="${escapeHtml(variable.name)} value">`;
      const [range, number] = row.querySelectorAll('input');
      range.addEventListener('input', (event) => setInput(i, Number(range.value), range.value, event.timeStamp, true));
      // Released: the rule rows follow at once rather than after the rest delay.
      range.addEventListener('change', () => requestRules());
      number.addEventListener('change', (event) => {
        if (number.value !== '' && Number.isFinite(Number(number.value))) setInput(i, Number(number.value), number.value, event.timeStamp, false);
      });
      container.appendChild(row);
    });
  }
  updateSurfaceSliders();
}

function setInput(i, value, text, timeStamp, moving) {
  state.inputs[i] = value;
  for (const row of document.querySelectorAll(`.slider[data-input="${CSS.escape(state.model.inputs[i].name)}"]`)) {
    const [range, number] = row.querySelectorAll('input');
    if (document.activeElement !== range) range.value = text;
    if (document.activeElement !== number) number.value = text;
  }
  requestExplain(timeStamp, moving);
  requestSurface();
}

// The picture comes in two parts. The result row (each output's aggregated set and crisp
// value, a few kB of SVG) answers every slider event, with the outputs and the fired rules.
// The rule rows (about 4 kB per fired rule: with 16 rules firing, the browser's layout and
// paint of them took longer than everything else between the event and the frame) follow
// when the sliders have rested for kRestMs, at once when a slider is released or a value is
// typed; until then they are marked stale.
const kRestMs = 120;

// One request in flight at a time; events while it runs are folded into the next one, which
// carries the newest values. A latency runs from the oldest event the picture answers.
const explainQueue = { busy: false, again: false, since: null, moving: true };
let restTimer = null;
async function requestExplain(timeStamp, moving = false) {
  if (timeStamp !== null && timeStamp !== undefined && explainQueue.since === null) explainQueue.since = timeStamp;
  explainQueue.moving = explainQueue.moving && moving;
  if (explainQueue.busy) { explainQueue.again = true; return; }
  if (!state.model) return;
  explainQueue.busy = true;
  const since = explainQueue.since;
  const settle = !explainQueue.moving;
  explainQueue.since = null;
  explainQueue.moving = true;
  const inputs = state.inputs.slice();
  $('inference-rules').classList.add('stale');
  clearTimeout(restTimer);
  try {
    const { status, data } = await api('explain', { inputs, picture: 'result' });
    if (status === 200) {
      renderExplanation(data, inputs);
      await new Promise((resolve) => requestAnimationFrame(() => setTimeout(resolve, 0)));
      if (since !== null) window.studio.latencies.push(performance.now() - since);
      window.studio.explained++;
      document.dispatchEvent(new CustomEvent('studio-explained'));
    }
  } finally {
    explainQueue.busy = false;
    if (explainQueue.again) {
      explainQueue.again = false;
      requestExplain(null, explainQueue.moving);
    } else if (settle) {
      requestRules();
    } else {
      restTimer = setTimeout(requestRules, kRestMs);
    }
  }
}

const rulesQueue = { busy: false, again: false };
async function requestRules() {
  clearTimeout(restTimer);
  if (!state.model) return;
  if (rulesQueue.busy) { rulesQueue.again = true; return; }
  rulesQueue.busy = true;
  const inputs = state.inputs.slice();
  try {
    const { status, data } = await api('explain', { inputs, picture: 'rules' });
    if (status === 200) {
      const rules = $('inference-rules');
      rules.innerHTML = data.picture;
      rules.dataset.inputs = JSON.stringify(inputs);
      rules.classList.toggle('stale', JSON.stringify(state.inputs) !== rules.dataset.inputs);
      window.studio.rulesDrawn++;
      document.dispatchEvent(new CustomEvent('studio-rules'));
    }
  } finally {
    rulesQueue.busy = false;
    if (rulesQueue.again) { rulesQueue.again = false; requestRules(); }
  }
}

function renderExplanation(data, inputs) {
  const model = state.model;
  $('outputs').innerHTML = model.outputs.map((o, k) =>
    `<tr><th>${escapeHtml(o.name)}</th><td class="num output-value" data-output="${escapeHtml(o.name)}" data-value="${data.outputs[k] === null ? 'nan' : data.outputs[k]}">${g9(data.outputs[k])}</td><td>${escapeHtml(o.unit || '')}</td></tr>`).join('');
  $('outputs').dataset.inputs = JSON.stringify(inputs);
  $('fired-count').textContent = `(${data.fired.length} of ${model.blocks.reduce((n, b) => n + b.rules.length, 0)})`;
  $('fired').innerHTML = '<tr><th>rule</th><th>text</th><th>activation</th></tr>' + data.fired.map((f) => {
    const block = model.blocks[f.block];
    const name = block.name || `block ${f.block + 1}`;
    const contributions = f.contributions.map((c) =>
      `<div class="contribution">${escapeHtml(model.outputs[c.output].name)} is ${escapeHtml(c.term)}: value ${g9(c.value)}, share ${g9(c.share)}</div>`).join('');
    return `<tr class="fired-rule" data-block="${f.block}" data-rule="${f.rule}"><td class="num">${escapeHtml(name)} ${f.rule + 1}</td>` +
      `<td class="text">${escapeHtml(f.text)}${contributions}</td><td class="num activation" data-value="${f.activation}">${g9(f.activation)}</td></tr>`;
  }).join('');
  $('inference-result').innerHTML = data.picture;
  window.studio.drawn.push([data.fired.length, data.picture.length]);
}

