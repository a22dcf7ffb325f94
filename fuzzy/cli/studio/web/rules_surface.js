// fuzzy studio: the rules view and the surface viewer (see common.js).
'use strict';

// ---------- rules: text of each rule, table cells, a new rule ----------
function tableLabels(table, inputs) {
  const axis = (entries) => {
    let labels = [''];
    for (const entry of entries) {
      const name = typeof entry === 'string' ? entry : entry.variable;
      const variable = inputs.find((x) => x.name === name);
      const terms = typeof entry === 'string' || !entry.terms ? (variable ? variable.terms.map((x) => x.name) : ['?']) : entry.terms;
      labels = labels.flatMap((l) => terms.map((term) => (l ? l + ', ' : '') + name + ' ' + term));
    }
    return labels;
  };
  return { rows: axis(table.rows || []), columns: axis(table.columns || []) };
}

function renderBlocks() {
  const container = $('blocks');
  if (container.contains(document.activeElement)) return;  // never under the user's cursor
  container.textContent = '';
  const model = state.model;
  let parsed = null, tree = null;
  if (state.format === 'json') {
    try { parsed = JSON.parse(state.validText); tree = jsonTree(state.validText); } catch (e) { parsed = null; }
  }
  model.blocks.forEach((block, b) => {
    const div = document.createElement('div');
    div.className = 'block';
    div.dataset.block = String(b);
    div.innerHTML = `<h3>${escapeHtml(block.name || 'block ' + (b + 1))} \u00b7 ${block.rules.length} rules</h3>`;
    const add = document.createElement('div');
    add.className = 'rule add';
    add.innerHTML = '<span class="index">new</span><input class="new-rule" placeholder="a new rule: if ... then ... (checked as you type; Enter adds it)"><span></span><div class="message"></div>';
    const newRule = add.querySelector('input');
    bindRuleInput(newRule, () => ({ kind: 'add_rule', block: b, rule_text: newRule.value }), add.querySelector('.message'));
    div.appendChild(add);
    const definition = parsed && parsed.rule_blocks && parsed.rule_blocks[b];
    if (definition && definition.table && tree) {
      const cells = jsonAt(tree, `/rule_blocks/${b}/table/cells`);
      const labels = tableLabels(definition.table, model.inputs);
      const wrap = document.createElement('div');
      wrap.className = 'cells';
      let html = `<table><tr><th>${escapeHtml(definition.table.output)}</th>${labels.columns.map((c) => `<th>${escapeHtml(c).replace(/, /g, '<br>')}</th>`).join('')}</tr>`;
      (cells ? cells.items : []).forEach((row, r) => {
        html += `<tr><th>${escapeHtml(labels.rows[r] || 'row ' + r)}</th>` + row.items.map((cell, c) =>
          `<td><input class="cell" data-location="/rule_blocks/${b}/table/cells/${r}/${c}" value="${escapeHtml(state.validText.slice(cell.start, cell.end).replace(/^"(.*)"$/, '$1'))}"></td>`).join('') + '</tr>';
      });
      wrap.innerHTML = html + '</table><div class="message"></div>';
      for (const input of wrap.querySelectorAll('input.cell')) {
        const edit = () => ({ kind: 'replace', location: input.dataset.location, json: cellJson(input.value) });
        bindRuleInput(input, edit, wrap.querySelector('.message'));
      }
      div.appendChild(wrap);
    }
    const list = document.createElement('div');
    block.rules.forEach((rule, r) => {
      const row = document.createElement('div');
      row.className = 'rule';
      const fromTable = rule.location.includes('/table/');
      row.innerHTML = `<span class="index">${r + 1}</span><input class="rule-text" ${fromTable ? 'readonly title="from ' + rule.location + ': edit the cell"' : ''} value="${escapeHtml(rule.text)}"><span></span><div class="message"></div>`;
      const input = row.querySelector('input');
      if (!fromTable) {
        const edit = () => (state.format === 'json'
          ? { kind: 'replace', location: rule.location, json: JSON.stringify(input.value) }
          : { kind: 'rule', block: b, rule: r, rule_text: input.value });
        bindRuleInput(input, edit, row.querySelector('.message'));
      }
      list.appendChild(row);
    });
    div.appendChild(list);
    container.appendChild(div);
  });
}

function cellJson(value) {
  const v = value.trim();
  if (v === '' || v === 'null') return 'null';
  if (/^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$/.test(v)) return v.replace(/^\+/, '');
  return JSON.stringify(v);
}

// Checked by the library as it is typed (the message shows at once); Enter or leaving the box
// takes the edit when it is valid, and only then.
function bindRuleInput(input, makeEdit, message) {
  let timer = null, seq = 0;
  const check = async () => {
    const mine = ++seq;
    const result = await candidate(makeEdit());
    if (mine !== seq) return null;
    input.classList.toggle('bad', !result.ok);
    message.textContent = result.ok ? '' : result.error.message;
    message.dataset.location = result.ok ? '' : (result.error.location || '');
    return result;
  };
  input.addEventListener('input', () => { clearTimeout(timer); timer = setTimeout(check, 150); });
  const commit = async () => {
    clearTimeout(timer);
    const result = await check();
    if (result && result.ok) {
      input.blur();
      if (input.classList.contains('new-rule')) input.value = '';
      setText(result.text);
    }
  };
  input.addEventListener('keydown', (e) => { if (e.key === 'Enter') { e.preventDefault(); commit(); } });
  input.addEventListener('change', commit);
}

// ---------- surface ----------
function renderSurfaceControls() {
  const model = state.model;
  const fill = (select, names, fallback) => {
    const keep = select.value;
    select.innerHTML = names.map((n) => `<option>${escapeHtml(n)}</option>`).join('');
    select.value = names.includes(keep) ? keep : names[fallback] || names[0];
  };
  const inputs = model.inputs.map((v) => v.name);
  fill($('surface-output'), model.outputs.map((v) => v.name), 0);
  fill($('surface-x'), inputs, 0);
  fill($('surface-y'), inputs, 1);
  updateSurfaceSliders();
}

function updateSurfaceSliders() {
  for (const row of document.querySelectorAll('#surface-sliders .slider')) {
    const name = row.dataset.input;
    row.hidden = name === $('surface-x').value || name === $('surface-y').value;
  }
}

const surfaceQueue = { busy: false, again: false };
async function requestSurface() {
  if (!state.model || !$('view-surface').classList.contains('active') || state.model.inputs.length < 2) return;
  if (surfaceQueue.busy) { surfaceQueue.again = true; return; }
  surfaceQueue.busy = true;
  try {
    const request = { output: $('surface-output').value, x: $('surface-x').value, y: $('surface-y').value, inputs: state.inputs.slice() };
    const { status, data } = await api('surface', request);
    $('surface').innerHTML = status === 200 ? data.picture : `<p class="message">${escapeHtml(data.message)}</p>`;
    if (status === 200) {
      $('surface').dataset.request = JSON.stringify(request);
      window.studio.surfaces++;
      document.dispatchEvent(new CustomEvent('studio-surface'));
    }
  } finally {
    surfaceQueue.busy = false;
    if (surfaceQueue.again) { surfaceQueue.again = false; requestSurface(); }
  }
}

