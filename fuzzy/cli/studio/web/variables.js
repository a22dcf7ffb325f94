// fuzzy studio: the variables view: plots, parameters, dragging (see common.js).
'use strict';

// ---------- variables: plots, parameters, dragging ----------
function renderVariables() {
  const container = $('variables');
  container.textContent = '';
  const model = state.model;
  for (const io of ['input', 'output']) {
    model[io + 's'].forEach((variable, v) => {
      const card = document.createElement('div');
      card.className = 'variable';
      card.dataset.variable = variable.name;
      card.innerHTML = `<h3>${io} ${escapeHtml(variable.name)}${variable.unit ? ' [' + escapeHtml(variable.unit) + ']' : ''} \u00b7 range [${variable.min}, ${variable.max}]</h3>` +
        `<div class="plot">${state.pictures[io + 's'][v]}</div><table class="grid terms"></table><div class="message"></div>`;
      const table = card.querySelector('table');
      table.innerHTML = '<tr><th>term</th><th>type</th><th>parameters</th></tr>';
      variable.terms.forEach((term, t) => {
        const row = document.createElement('tr');
        row.dataset.term = term.name;
        const selected = state.selected && state.selected.io === io && state.selected.variable === v && state.selected.term === t;
        if (selected) row.className = 'selected';
        row.innerHTML = `<td><label><input type="radio" name="select-term" ${selected ? 'checked' : ''}> ${escapeHtml(term.name)}</label></td><td>${escapeHtml(term.type)}</td><td></td>`;
        row.querySelector('input[type=radio]').addEventListener('change', () => {
          state.selected = { io, variable: v, term: t };
          renderVariables();
        });
        const cell = row.lastChild;
        term.parameters.forEach((p, k) => {
          const box = document.createElement('input');
          box.type = 'number';
          box.step = 'any';
          box.className = 'param';
          box.value = String(p);
          box.dataset.index = String(k);
          box.addEventListener('change', () => {
            const parameters = term.parameters.slice();
            parameters[k] = Number(box.value);
            if (box.value === '' || !Number.isFinite(parameters[k])) { box.classList.add('bad'); return; }
            commitTerm({ io, variable: v, term: t, parameters }, card, box);
          });
          cell.appendChild(box);
        });
        table.appendChild(row);
      });
      container.appendChild(card);
      if (state.selected && state.selected.io === io && state.selected.variable === v) addHandles(card, variable.terms[state.selected.term], io, v, state.selected.term);
    });
  }
}

async function commitTerm(edit, card, box) {
  const result = await candidate(Object.assign({ kind: 'term' }, edit));
  const message = card.querySelector('.message');
  if (!result.ok) {
    if (box) box.classList.add('bad');
    message.textContent = result.error.message;
    return false;
  }
  message.textContent = '';
  setText(result.text);
  return true;
}

// The panel of a plot maps data to pixels (data-x-domain / data-x-px, plot module).
function panelScale(svg) {
  const panel = svg.querySelector('g.panel');
  if (!panel) return null;
  const [x0, x1] = panel.dataset.xDomain.split(' ').map(Number);
  const [px0, px1] = panel.dataset.xPx.split(' ').map(Number);
  const [y0, y1] = panel.dataset.yDomain.split(' ').map(Number);
  const [py0, py1] = panel.dataset.yPx.split(' ').map(Number);
  return {
    x: (v) => px0 + (v - x0) / (x1 - x0) * (px1 - px0),
    y: (v) => py0 + (v - y0) / (y1 - y0) * (py1 - py0),
    invertX: (p) => x0 + (p - px0) / (px1 - px0) * (x1 - x0),
  };
}

// A vertex can be dragged along x when one of the term's parameters is its x (triangles,
// trapezoids, ramps, rectangles, discrete points); each parameter moves with one vertex.
function addHandles(card, term, io, v, t) {
  const svg = card.querySelector('.plot svg');
  const scale = svg && panelScale(svg);
  if (!scale || !term) return;
  const used = new Set();
  const variable = state.model[io + 's'][v];
  term.vertices.forEach(([x, y]) => {
    const k = term.parameters.findIndex((p, index) => p === x && !used.has(index) && !(term.type === 'Discrete' && index % 2 === 1));
    if (k < 0) return;
    used.add(k);
    const circle = document.createElementNS('http://www.w3.org/2000/svg', 'circle');
    circle.setAttribute('class', 'handle');
    circle.setAttribute('cx', scale.x(x));
    circle.setAttribute('cy', scale.y(y));
    circle.setAttribute('r', 6);
    circle.dataset.parameter = String(k);
    svg.appendChild(circle);
    circle.addEventListener('pointerdown', (event) => startDrag(event, card, term, io, v, t, k, variable));
  });
}

// The listeners sit on the document: each accepted step re-renders the plot under the pointer.
function startDrag(event, card, term, io, v, t, k, variable) {
  event.preventDefault();
  const before = state.text;
  const parameters = term.parameters.slice();
  const drag = { busy: false, pending: null, moved: false };
  const step = (variable.max - variable.min) / 1000;
  const selector = `.variable[data-variable="${CSS.escape(variable.name)}"]`;
  const send = async () => {
    if (drag.busy || drag.pending === null) return;
    drag.busy = true;
    const value = drag.pending;
    drag.pending = null;
    const trial = parameters.slice();
    trial[k] = value;
    const result = await candidate({ kind: 'term', io, variable: v, term: t, parameters: trial });
    const message = document.querySelector(selector + ' .message');
    if (result.ok) {
      parameters[k] = value;
      drag.moved = true;
      setText(result.text, false);  // one undo step for the whole drag, below
      if (message) message.textContent = '';
    } else if (message) {
      message.textContent = result.error.message;
    }
    drag.busy = false;
    send();
  };
  const move = (e) => {
    const svg = document.querySelector(selector + ' .plot svg');
    const scale = svg && panelScale(svg);
    if (!scale) return;
    const point = new DOMPoint(e.clientX, e.clientY).matrixTransform(svg.getScreenCTM().inverse());
    drag.pending = Number((Math.round(scale.invertX(point.x) / step) * step).toPrecision(12));
    send();
  };
  const up = () => {
    document.removeEventListener('pointermove', move);
    document.removeEventListener('pointerup', up);
    if (drag.moved) {
      state.undo.push(before);
      state.redo = [];
      updateButtons();
    }
  };
  document.addEventListener('pointermove', move);
  document.addEventListener('pointerup', up);
}

