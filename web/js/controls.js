// The pilot's inputs from the keyboard or a gamepad, and the deadman that lets them through.
//
// Keyboard (the deadman is Space, held): W/S raise/lower the throttle (it stays where it is left,
// like a throttle stick), A/D yaw, arrow keys roll and pitch; X cuts the throttle to zero.
// Gamepad (standard mapping): the deadman is the left bumper, held (a connected pad alone is not
// a hand on the sticks); right trigger throttle, left stick X yaw, right stick roll/pitch.
// Leaving the window (blur) or hiding the tab releases every key and so the deadman.
const THROTTLE_PER_S = 0.5;  // W/S: full range in 2 s
const STICK = 0.4;           // keyboard roll/pitch/yaw deflection
const DEAD_ZONE = 0.06;      // gamepad sticks
const DEADMAN_BUTTON = 4;    // standard mapping: left bumper

const clamp = (v, lo, hi) => Math.min(hi, Math.max(lo, v));
const deadZone = (v) => (Math.abs(v) < DEAD_ZONE ? 0 : v);

export class Controls {
  constructor() {
    this.keys = new Set();
    this.throttle = 0;
    this.last = performance.now();
    this.gamepad = null;
    const typing = (e) => e.target instanceof HTMLInputElement || e.target instanceof HTMLTextAreaElement;
    addEventListener('keydown', (e) => {
      if (typing(e)) return;
      if (['Space', 'ArrowUp', 'ArrowDown', 'ArrowLeft', 'ArrowRight'].includes(e.code)) e.preventDefault();
      this.keys.add(e.code);
      if (e.code === 'KeyX') this.throttle = 0;
    });
    addEventListener('keyup', (e) => this.keys.delete(e.code));
    addEventListener('blur', () => this.keys.clear());
    document.addEventListener('visibilitychange', () => { if (document.hidden) this.keys.clear(); });
  }

  readGamepad() {
    const pads = navigator.getGamepads ? navigator.getGamepads() : [];
    for (const p of pads) if (p && p.connected && p.mapping === 'standard') return p;
    return null;
  }

  static padDeadman(pad) { return !!(pad && pad.buttons[DEADMAN_BUTTON] && pad.buttons[DEADMAN_BUTTON].pressed); }

  deadmanHeld() { return Controls.padDeadman(this.readGamepad()) || this.keys.has('Space'); }

  // Throttle to zero (the keyboard's; a gamepad's trigger is where the pilot's finger is).
  cutThrottle() { this.throttle = 0; }

  // The inputs now: { throttle, roll, pitch, yaw, deadman, source }.
  sample() {
    const now = performance.now();
    const dt = Math.min(0.1, (now - this.last) / 1000);
    this.last = now;
    const pad = this.readGamepad();
    this.gamepad = pad;
    if (pad) {
      return {
        throttle: clamp(pad.buttons[7] ? pad.buttons[7].value : 0, 0, 1),
        yaw: clamp(deadZone(pad.axes[0]), -1, 1),
        roll: clamp(deadZone(pad.axes[2]), -1, 1),
        pitch: clamp(deadZone(pad.axes[3]), -1, 1),  // stick forward (-1): nose down
        deadman: Controls.padDeadman(pad),
        source: 'gamepad ' + pad.id.slice(0, 24),
      };
    }
    const k = (code) => this.keys.has(code);
    if (k('KeyW')) this.throttle += THROTTLE_PER_S * dt;
    if (k('KeyS')) this.throttle -= THROTTLE_PER_S * dt;
    this.throttle = clamp(this.throttle, 0, 1);
    return {
      throttle: this.throttle,
      yaw: (k('KeyD') ? STICK : 0) - (k('KeyA') ? STICK : 0),
      roll: (k('ArrowRight') ? STICK : 0) - (k('ArrowLeft') ? STICK : 0),
      pitch: (k('ArrowDown') ? STICK : 0) - (k('ArrowUp') ? STICK : 0),  // up: nose down, fly forward
      deadman: k('Space'),
      source: 'keyboard',
    };
  }
}
