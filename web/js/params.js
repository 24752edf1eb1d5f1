// The parameter panel: reads the drone's whole table (param_list), sets one value on Enter (or
// a slider for the gains), and shows the drone's answer -- the value it now holds and "ok" or
// why it refused. Everything it shows about a parameter (range, unit, default, description)
// comes from the drone's own reply. Parameters are grouped by their prefix in collapsible
// sections (closed at first, opened by the filter). Save writes the table to a JSON file; Load
// sets every value from one (spaced out, under the ground station's rate limit). A boot-only
// parameter (ctl.rate_hz) is tagged so; a change to it shows what runs until the next start.
import { formatNumber, groupOf, isChanged, isGain, sliderStep } from './param_format.js';

const SEND_SPACING_MS = 25;

export class ParamPanel {
  constructor(root, connection) {
    this.connection = connection;
    this.rows = new Map();    // name -> { tr, input, slider, result, marker, value, def, group }
    this.groups = new Map();  // prefix -> { details, body, count }
    this.container = root.querySelector('#param-groups');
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
    if (!row) {
      if (m.index === 0xffff) {  // an unknown name: no row to put it in
        this.status.textContent = `${m.name}: ${m.result}`;
        return;
      }
      row = this.addRow(m);
    }
    row.value = m.value;
    if (document.activeElement !== row.input) row.input.value = formatNumber(m.value);
    if (row.slider && document.activeElement !== row.slider) row.slider.value = String(m.value);
    const pending = m.boot_only && m.running !== m.value;
    row.result.textContent = pending ? `${m.result}: applies at the next start (running ${formatNumber(m.running)})` : m.result;
    row.tr.classList.toggle('pending', pending);
    const changed = isChanged(m.value, row.def);
    row.marker.textContent = changed ? 'changed' : '';
    row.tr.classList.toggle('changed', changed);
    row.tr.classList.toggle('refused', m.result !== 'ok');
    this.status.textContent = `${this.rows.size} of ${m.count} parameters`;
  }

  group(prefix) {
    let g = this.groups.get(prefix);
    if (g) return g;
    const details = document.createElement('details');
    details.dataset.group = prefix;
    const summary = document.createElement('summary');
    const table = document.createElement('table');
    table.innerHTML = '<thead><tr><th>name</th><th>value</th><th>range · default</th><th>drone\'s answer</th></tr></thead>';
    const body = document.createElement('tbody');
    table.appendChild(body);
    details.append(summary, table);
    const after = [...this.container.children].find((d) => d.dataset.group > prefix);
    this.container.insertBefore(details, after || null);
    g = { details, summary, body, count: 0 };
    this.groups.set(prefix, g);
    return g;
  }

  addRow(m) {
    const g = this.group(groupOf(m.name));
    const tr = document.createElement('tr');
    tr.dataset.name = m.name;
    tr.dataset.index = m.index;
    const name = document.createElement('td');
    name.innerHTML = '<span class="pname"></span><br><span class="small description"></span>';
    name.querySelector('.pname').textContent = m.name;
    name.querySelector('.description').textContent = m.description || '';
    if (m.boot_only) {
      const tag = document.createElement('span');
      tag.className = 'boot-only small';
      tag.textContent = ' boot-only';
      tag.title = 'takes effect at the next start; refused while armed';
      name.querySelector('.pname').after(tag);
    }
    const valueCell = document.createElement('td');
    const input = document.createElement('input');
    input.type = 'number';
    input.className = 'value';
    input.step = m.type === 'float' ? 'any' : '1';
    input.name = m.name;
    input.addEventListener('keydown', (e) => {
      if (e.key !== 'Enter') return;
      input.blur();  // the drone's answer replaces what was typed
      this.set(m.name, Number(input.value));
    });
    valueCell.appendChild(input);
    let slider = null;
    if (isGain(m.name) && typeof m.min === 'number' && m.max > m.min) {
      slider = document.createElement('input');
      slider.type = 'range';
      slider.className = 'slider';
      slider.min = String(m.min);
      slider.max = String(m.max);
      slider.step = sliderStep(m.min, m.max);
      slider.value = String(m.value);
      slider.addEventListener('input', () => { input.value = formatNumber(Number(slider.value)); });
      slider.addEventListener('change', () => this.set(m.name, Number(slider.value)));  // on release
      valueCell.appendChild(slider);
    }
    const range = document.createElement('td');
    range.className = 'small';
    const unit = m.unit ? ' ' + m.unit : '';
    range.textContent = typeof m.min === 'number' ? `${formatNumber(m.min)} … ${formatNumber(m.max)}${unit}` : '';
    const marker = document.createElement('span');
    marker.className = 'marker';
    if (typeof m.default === 'number') {
      range.append(document.createElement('br'), `default ${formatNumber(m.default)} `);
      const reset = document.createElement('button');
      reset.className = 'reset';
      reset.textContent = 'reset';
      reset.title = 'set the default value on the drone';
      reset.addEventListener('click', () => this.set(m.name, m.default));
      range.append(reset, ' ', marker);
    }
    const result = document.createElement('td');
    result.className = 'result';
    tr.append(name, valueCell, range, result);
    // Sorted by index within the group, as the drone lists them.
    const after = [...g.body.children].find((r) => Number(r.dataset.index) > m.index);
    g.body.insertBefore(tr, after || null);
    g.count += 1;
    g.summary.textContent = `${groupOf(m.name)} (${g.count})`;
    const row = { tr, input, slider, result, marker, value: m.value, def: m.default, group: g };
    this.rows.set(m.name, row);
    this.applyFilter();
    return row;
  }

  // The filter matches names and descriptions; groups with a match open, the rest close.
  applyFilter() {
    const f = this.filter.value.trim().toLowerCase();
    const hits = new Map();
    for (const [name, row] of this.rows) {
      const text = name + ' ' + row.tr.querySelector('.description').textContent.toLowerCase();
      const hit = f === '' || text.includes(f);
      row.tr.hidden = !hit;
      if (hit) hits.set(row.group, (hits.get(row.group) || 0) + 1);
    }
    for (const g of this.groups.values()) {
      g.details.hidden = f !== '' && !hits.has(g);
      if (f !== '') g.details.open = hits.has(g);
    }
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
