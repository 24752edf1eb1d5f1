// The parameter panel: reads the drone's whole table (param_list), sets one value on Enter, and
// shows the drone's answer — the value it now holds and "ok" or why it refused. Save writes
// the table to a JSON file; Load sets every value from one (spaced out, under the ground
// station's rate limit).
const SEND_SPACING_MS = 25;

export class ParamPanel {
  constructor(root, connection) {
    this.connection = connection;
    this.rows = new Map();  // name -> { tr, input, result, value }
    this.body = root.querySelector('tbody');
    this.filter = root.querySelector('#param-filter');
    this.status = root.querySelector('#param-status');
    root.querySelector('#param-read').addEventListener('click', () => this.readAll());
    root.querySelector('#param-save').addEventListener('click', () => this.save());
    root.querySelector('#param-load').addEventListener('change', (e) => this.load(e.target.files[0]));
    this.filter.addEventListener('input', () => this.applyFilter());
    connection.on('param', (m) => this.onValue(m));
  }

  readAll() {
    if (this.connection.send({ t: 'param_list' })) this.status.textContent = 'reading…';
  }

  set(name, value) {
    const row = this.rows.get(name);
    if (row) row.result.textContent = 'sending…';
    this.connection.send({ t: 'param_set', name, value });
  }

  onValue(m) {
    let row = this.rows.get(m.name);
    if (!row) row = this.addRow(m);
    row.value = m.value;
    if (document.activeElement !== row.input) row.input.value = String(+m.value.toPrecision(6));
    row.result.textContent = m.result;
    row.tr.className = m.result === 'ok' ? '' : 'refused';
    this.status.textContent = `${this.rows.size} of ${m.count} parameters`;
  }

  addRow(m) {
    const tr = document.createElement('tr');
    tr.dataset.name = m.name;
    const name = document.createElement('td');
    name.textContent = m.name;
    name.title = m.description || '';
    const valueCell = document.createElement('td');
    const input = document.createElement('input');
    input.type = 'number';
    input.step = 'any';
    input.name = m.name;
    input.addEventListener('keydown', (e) => {
      if (e.key !== 'Enter') return;
      input.blur();  // the drone's answer replaces what was typed
      this.set(m.name, Number(input.value));
    });
    valueCell.appendChild(input);
    const range = document.createElement('td');
    range.textContent = m.min !== undefined ? `${m.min} … ${m.max} ${m.unit}` : '';
    const result = document.createElement('td');
    result.className = 'result';
    tr.append(name, valueCell, range, result);
    // Keep the table sorted by index, as the drone lists it.
    tr.dataset.index = m.index;
    const after = [...this.body.children].find((r) => Number(r.dataset.index) > m.index);
    this.body.insertBefore(tr, after || null);
    const row = { tr, input, result, value: m.value };
    this.rows.set(m.name, row);
    this.applyFilter();
    return row;
  }

  applyFilter() {
    const f = this.filter.value.trim().toLowerCase();
    for (const [name, row] of this.rows) row.tr.hidden = f !== '' && !name.includes(f);
  }

  save() {
    const values = Object.fromEntries([...this.rows].map(([name, row]) => [name, row.value]));
    const a = document.createElement('a');
    a.href = URL.createObjectURL(new Blob([JSON.stringify(values, null, 2) + '\n'], { type: 'application/json' }));
    a.download = 'swiftlet-params.json';
    a.click();
  }

  async load(file) {
    if (!file) return;
    let values;
    try {
      values = JSON.parse(await file.text());
    } catch {
      this.status.textContent = 'not a parameter file (JSON object of name: value)';
      return;
    }
    const entries = Object.entries(values).filter(([, v]) => typeof v === 'number');
    for (const [i, [name, value]] of entries.entries()) setTimeout(() => this.set(name, value), i * SEND_SPACING_MS);
    this.status.textContent = `setting ${entries.length} parameters…`;
  }
}
