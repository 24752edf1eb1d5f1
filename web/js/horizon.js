// The attitude indicator: an artificial horizon (sky and ground turned by roll, moved by pitch,
// 10° pitch ladder), a fixed aircraft symbol, and a heading tape along the top.
const PX_PER_DEG = 3;

export function drawHorizon(canvas, rollDeg, pitchDeg, yawDeg) {
  const g = canvas.getContext('2d');
  const w = canvas.width, h = canvas.height;
  g.save();
  g.translate(w / 2, h / 2);
  g.rotate((-rollDeg * Math.PI) / 180);
  g.translate(0, pitchDeg * PX_PER_DEG);
  const big = Math.max(w, h) * 2;
  g.fillStyle = '#3b7dd8';
  g.fillRect(-big, -big, 2 * big, big);
  g.fillStyle = '#8a5a2b';
  g.fillRect(-big, 0, 2 * big, big);
  g.strokeStyle = '#fff';
  g.fillStyle = '#fff';
  g.lineWidth = 2;
  g.beginPath();
  g.moveTo(-big, 0);
  g.lineTo(big, 0);
  g.stroke();
  g.lineWidth = 1;
  g.font = '10px sans-serif';
  for (let p = -60; p <= 60; p += 10) {
    if (p === 0) continue;
    const y = -p * PX_PER_DEG, half = p % 20 === 0 ? 30 : 15;
    g.beginPath();
    g.moveTo(-half, y);
    g.lineTo(half, y);
    g.stroke();
    if (p % 20 === 0) g.fillText(String(p), half + 4, y + 3);
  }
  g.restore();
  // The aircraft, fixed.
  g.strokeStyle = '#ffd400';
  g.lineWidth = 3;
  g.beginPath();
  g.moveTo(w / 2 - 40, h / 2);
  g.lineTo(w / 2 - 12, h / 2);
  g.lineTo(w / 2, h / 2 + 8);
  g.lineTo(w / 2 + 12, h / 2);
  g.lineTo(w / 2 + 40, h / 2);
  g.stroke();
  // Heading tape.
  const heading = ((yawDeg % 360) + 360) % 360;
  g.fillStyle = 'rgba(0,0,0,0.55)';
  g.fillRect(0, 0, w, 22);
  g.fillStyle = '#fff';
  g.strokeStyle = '#fff';
  g.lineWidth = 1;
  g.font = '11px sans-serif';
  g.textAlign = 'center';
  const names = { 0: 'N', 90: 'E', 180: 'S', 270: 'W' };
  for (let d = Math.floor((heading - 60) / 10) * 10; d <= heading + 60; d += 10) {
    const x = w / 2 + (d - heading) * 2;
    const label = ((d % 360) + 360) % 360;
    g.beginPath();
    g.moveTo(x, 22);
    g.lineTo(x, label % 30 === 0 ? 14 : 18);
    g.stroke();
    if (label % 30 === 0) g.fillText(names[label] || String(label), x, 11);
  }
  g.fillStyle = '#ffd400';
  g.fillText(headingLabel(yawDeg), w / 2, h - 6);
}

// A compass heading as pilots read it: three digits, 000 to 359 (yaw 359.7° rounds to 000, not
// to 360; -0.2° is 000, not -00).
export function headingLabel(yawDeg) {
  const whole = ((Math.round(yawDeg) % 360) + 360) % 360;
  return String(whole).padStart(3, '0') + '°';
}
