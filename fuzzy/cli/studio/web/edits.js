// fuzzy studio: JSON text with positions, and the edits made on it (see common.js).
'use strict';

// ---------- JSON text with positions, so an edit changes only the characters it is about ----------
function jsonTree(text) {
  let i = 0;
  const fail = (what) => { throw new Error(`not JSON at offset ${i}: expected ${what}`); };
  const ws = () => { while (i < text.length && ' \t\n\r'.includes(text[i])) i++; };
  const expect = (c) => { if (text[i] !== c) fail(`'${c}'`); i++; };
  function string() {
    const start = i;
    expect('"');
    while (i < text.length && text[i] !== '"') i += text[i] === '\\' ? 2 : 1;
    expect('"');
    return { type: 'string', start, end: i, value: JSON.parse(text.slice(start, i)) };
  }
  function value() {
    ws();
    const start = i;
    const c = text[i];
    if (c === '{' || c === '[') {
      const object = c === '{';
      i++;
      const node = { type: object ? 'object' : 'array', start, end: 0, members: [], items: [] };
      ws();
      if (text[i] === (object ? '}' : ']')) { i++; node.end = i; return node; }
      for (;;) {
        if (object) {
          ws();
          const key = string();
          ws();
          expect(':');
          node.members.push([key.value, value(), key]);
        } else {
          node.items.push(value());
        }
        ws();
        if (text[i] === ',') { i++; continue; }
        expect(object ? '}' : ']');
        node.end = i;
        return node;
      }
    }
    if (c === '"') return string();
    while (i < text.length && !',]} \t\n\r'.includes(text[i])) i++;
    if (i === start) fail('a value');
    return { type: 'scalar', start, end: i };
  }
  const root = value();
  ws();
  if (i !== text.length) fail('the end');
  return root;
}

function jsonAt(node, pointer) {
  if (pointer === '') return node;
  for (const raw of pointer.split('/').slice(1)) {
    const key = raw.replace(/~1/g, '/').replace(/~0/g, '~');
    if (!node) return null;
    if (node.type === 'object') {
      const found = node.members.filter((m) => m[0] === key).pop();
      node = found ? found[1] : null;
    } else if (node.type === 'array') {
      node = node.items[Number(key)] || null;
    } else {
      return null;
    }
  }
  return node;
}

const splice = (text, start, end, insert) => text.slice(0, start) + insert + text.slice(end);
const lineIndent = (text, at) => {
  const lineStart = text.lastIndexOf('\n', at - 1) + 1;
  return /^[ \t]*/.exec(text.slice(lineStart))[0];
};

// ---------- edits: each gives a candidate text (or the library's refusal) ----------
// JSON is edited in place, character by character; for the other formats the server applies
// the edit to the definition and, where it can, to the user's own text (POST /api/edit,
// text_patch.cpp); where it cannot, the text is the library writer's, and the page says so.
async function candidate(edit) {
  if (state.format !== 'json') {
    const { status, data } = await api('edit', Object.assign({ text: state.text }, edit));
    if (status !== 200) return { ok: false, error: { message: data.message } };
    if (data.ok && data.layout_kept === false) {
      $('save-status').textContent = 'this edit rewrote the text with the library\'s writer: comments and layout are not kept (Undo restores them)';
    }
    return data;
  }
  let text;
  try {
    text = jsonEdit(state.text, edit);
  } catch (e) {
    return { ok: false, error: { message: e.message } };
  }
  const { data } = await api('compile', { text, dry_run: true });
  return data.ok ? { ok: true, text } : { ok: false, error: data.error, text };
}

function jsonEdit(text, edit) {
  const tree = jsonTree(text);
  if (edit.kind === 'term') {
    const pointer = `/${edit.io}s/${edit.variable}/terms/${edit.term}/parameters`;
    const node = jsonAt(tree, pointer);
    if (!node || node.type !== 'array') {
      throw new Error('this term is not written in the file (table cells create it): edit its cells');
    }
    if (node.items.length !== edit.parameters.length) throw new Error(`${pointer} has ${node.items.length} numbers`);
    for (let k = node.items.length - 1; k >= 0; k--) {
      const item = node.items[k];
      const old = text.slice(item.start, item.end);
      if (Number(old) !== edit.parameters[k]) text = splice(text, item.start, item.end, String(edit.parameters[k]));
    }
    return text;
  }
  if (edit.kind === 'replace') {  // a rule string or a table cell, at its JSON pointer
    const node = jsonAt(tree, edit.location);
    if (!node) throw new Error(`nothing at ${edit.location}`);
    return splice(text, node.start, node.end, edit.json);
  }
  if (edit.kind === 'add_rule') {
    const block = jsonAt(tree, `/rule_blocks/${edit.block}`);
    if (!block || block.type !== 'object') throw new Error(`no rule block ${edit.block}`);
    const rule = JSON.stringify(edit.rule_text);
    const rules = jsonAt(block, '/rules');
    if (rules && rules.type === 'array' && rules.items.length) {
      const last = rules.items[rules.items.length - 1];
      return splice(text, last.end, last.end, ',\n' + lineIndent(text, last.start) + rule);
    }
    if (rules && rules.type === 'array') return splice(text, rules.start, rules.end, `[${rule}]`);
    const first = block.members.length ? block.members[0][2].start : block.end - 1;
    const indent = block.members.length ? lineIndent(text, first) : '';
    return splice(text, first, first, `"rules": [${rule}],\n${indent}`);
  }
  throw new Error('unknown edit');
}

