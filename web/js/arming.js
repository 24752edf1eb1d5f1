// What the page tells the pilot about arming: "ready to arm" when the drone would arm, and for
// every refusal what to do about it. Pure functions of one telemetry snapshot (tested in node).
const ADVICE = {
  'no command link': 'hold the deadman (Space, or the gamepad\'s left bumper) so the page\'s commands reach the drone',
  'release arm first': 'the arm switch must be off first: press Disarm, then Arm',
  'throttle not low': 'lower the throttle to zero (X), then arm',
  'IMU unhealthy': 'the IMU is not answering: check its wiring and the drone\'s boot log',
  'attitude estimate not ready': 'keep the drone still for a few seconds while the estimate settles',
  'tilted too far': 'put the drone level',
  'control loop below rate': 'the control loop is slow: check the loop rate and what else the drone runs',
};

// One line for the arming status: "" while flying.
export function armingStatus(t) {
  if (!t || t.state !== 'DISARMED') return '';
  if (t.arm_refusal === 'none') return 'ready to arm';
  const advice = ADVICE[t.arm_refusal];
  return `not ready: ${t.arm_refusal}` + (advice ? ` — ${advice}` : '');
}

export function refusalAdvice(refusal) { return ADVICE[refusal] || ''; }
