// What the page says of the battery, from the drone's own reading (telemetry battery_v,
// battery_cells, battery_level; the thresholds are the drone's, drivers/battery_monitor.h).
// `warning` is '' while the pack is fine: the header shows it only when there is something to do.
export function batteryStatus(t) {
  const volts = Number.isFinite(t.battery_v) ? t.battery_v.toFixed(2) + ' V' : '–';
  if (!t.battery_cells) return { text: 'not measured', level: 'none', warning: '' };
  const perCell = (t.battery_v / t.battery_cells).toFixed(2);
  const text = `${volts} (${t.battery_cells}S, ${perCell} V/cell)`;
  if (t.battery_level === 'critical') return { text, level: 'critical', warning: `battery critical ${perCell} V/cell — land now` };
  if (t.battery_level === 'low') return { text, level: 'low', warning: `battery low ${perCell} V/cell — land soon` };
  return { text, level: 'ok', warning: '' };
}
