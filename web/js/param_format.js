// Number formatting and grouping for the parameter panel: pure functions (tested in node).

// A float as people write it: 6 significant digits, no "0.30000001" noise from float -> JSON.
export function formatNumber(v) {
  return typeof v === 'number' && Number.isFinite(v) ? String(+v.toPrecision(6)) : '';
}

// The group a parameter belongs to: its name up to the first dot ("rate.roll.kp" -> "rate").
export function groupOf(name) {
  const dot = name.indexOf('.');
  return dot < 0 ? name : name.slice(0, dot);
}

// PID-like gains get a slider besides the number box.
export function isGain(name) { return /\.(kp|ki|kd|kb|kff|dmax)$/.test(name); }

// A slider step for a range: about 1/200 of it, rounded to 1, 2 or 5 times a power of ten.
export function sliderStep(min, max) {
  const raw = (max - min) / 200;
  if (!(raw > 0)) return 'any';
  const p = 10 ** Math.floor(Math.log10(raw));
  const m = raw / p;
  return formatNumber((m < 1.5 ? 1 : m < 3.5 ? 2 : 5) * p);
}

// The value differs from the default (beyond float rounding).
export function isChanged(value, def) {
  if (typeof def !== 'number') return false;
  return Math.abs(value - def) > 1e-6 * Math.max(1, Math.abs(def));
}
