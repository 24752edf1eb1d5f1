// A node-mavlink ground station that connects to Swiftlet the way QGroundControl does
// (../shared/research/gcs_ecosystem.md 1.2) and then flies it. Used by mavlink.end_to_end.
//   node qgc.mjs fly    VEHICLE_PORT LISTEN_PORT PARAMS_JSON   heartbeat, AUTOPILOT_VERSION, all
//        parameters (checked against `swiftlet link param list --json`), set and read back a
//        gain, an arming refusal, arm, climb, stop sending: FAILSAFE, land, disarm
//   node qgc.mjs params VEHICLE_PORT LISTEN_PORT LOSS          the parameter download alone, with
//        LOSS (0..1) of the vehicle's datagrams dropped at random, re-requesting what is missing
//   node qgc.mjs flood  VEHICLE_PORT SECONDS                   garbage and broken frames as fast
//        as it can (the vehicle must count and drop them)
// Prints its figures; exits non-zero on the first failed check.
import dgram from 'node:dgram'
import { PassThrough } from 'node:stream'
import {
  MavLinkProtocolV2, MavLinkPacketSplitter, MavLinkPacketParser, minimal, standard, common,
} from 'node-mavlink'

const REGISTRY = { ...minimal.REGISTRY, ...standard.REGISTRY, ...common.REGISTRY }
const [mode, vehiclePortText, third, fourth] = process.argv.slice(2)
const vehiclePort = Number(vehiclePortText)
const proto = new MavLinkProtocolV2(255, 190)  // QGC's own system id
const now = () => Number(process.hrtime.bigint() / 1000n) / 1000  // ms
const sleep = (ms) => new Promise(r => setTimeout(r, ms))
function fail(msg) { console.log('FAIL: ' + msg); process.exit(1) }

if (mode === 'flood') {
  const sock = dgram.createSocket('udp4')
  const until = now() + Number(third) * 1000
  let sent = 0
  const junk = Buffer.alloc(300)
  while (now() < until) {
    for (let i = 0; i < 50; i++) {
      for (let j = 0; j < junk.length; j++) junk[j] = (Math.random() * 256) | 0
      if (i % 3 === 0) junk[0] = 0xfd  // looks like a frame, CRC wrong
      if (i % 7 === 0) junk[0] = 0xfe  // MAVLink 1
      sock.send(junk.subarray(0, 12 + (i * 13) % 280), vehiclePort, '127.0.0.1')
      sent++
    }
    await sleep(1)
  }
  console.log(`flood: ${sent} datagrams of garbage sent`)
  sock.close()
  process.exit(0)
}

const listenPort = Number(third)
const sock = dgram.createSocket('udp4')
const loss = mode === 'params' ? Number(fourth) : 0
const packets = new PassThrough({ objectMode: false })
const reader = packets.pipe(new MavLinkPacketSplitter()).pipe(new MavLinkPacketParser())
const waiters = []
let dropped = 0
const seen = { heartbeat: null, texts: [], params: new Map(), count: -1, altitude: NaN, attitude: null, attitudes: 0 }
reader.on('data', (p) => {
  const clazz = REGISTRY[p.header.msgid]
  if (!clazz) return
  const m = p.protocol.data(p.payload, clazz)
  const name = clazz.MSG_NAME
  if (name === 'HEARTBEAT') seen.heartbeat = m
  if (name === 'STATUSTEXT') seen.texts.push({ at: now(), text: m.text.replace(/\0+$/, '') })
  if (name === 'PARAM_VALUE') { seen.params.set(m.paramIndex, m); seen.count = m.paramCount; seen.lastParamAt = now() }
  if (name === 'ALTITUDE') seen.altitude = m.altitudeRelative
  if (name === 'ATTITUDE') { seen.attitude = m; seen.attitudes++ }
  for (const w of [...waiters]) if (w.test(name, m)) { waiters.splice(waiters.indexOf(w), 1); w.resolve(m) }
})
sock.on('message', (msg) => {
  if (loss > 0 && Math.random() < loss) { dropped++; return }
  packets.write(msg)
})
await new Promise(r => sock.bind(listenPort, '127.0.0.1', r))
const send = (m) => sock.send(proto.serialize(m, 0), vehiclePort, '127.0.0.1')
function waitFor(test, ms, what) {
  return new Promise((resolve) => {
    const w = { test, resolve }
    waiters.push(w)
    setTimeout(() => { if (waiters.includes(w)) { waiters.splice(waiters.indexOf(w), 1); fail(`timed out after ${ms} ms waiting for ${what}`) } }, ms)
  })
}
function commandLong(command, params = []) {
  const c = new common.CommandLong()
  c.targetSystem = 1; c.targetComponent = 1; c.command = command; c.confirmation = 0
  params.forEach((v, i) => { c['_param' + (i + 1)] = v })
  return c
}
async function command(cmd, params, what) {
  const ack = waitFor((n, m) => n === 'COMMAND_ACK' && m.command === cmd, 3000, `COMMAND_ACK of ${what}`)
  send(commandLong(cmd, params))
  return ack
}
// QGC's GCS heartbeat, 1 Hz.
const gcsHeartbeat = () => {
  const h = new minimal.Heartbeat()
  h.type = minimal.MavType.GCS; h.autopilot = minimal.MavAutopilot.INVALID; h.mavlinkVersion = 3
  send(h)
}
gcsHeartbeat()
const hbTimer = setInterval(gcsHeartbeat, 1000)

// The parameter name rule of docs/mavlink.md, written again here so the test checks the rule
// as documented, not the code against itself.
function mavlinkName(name) {
  let s = name
  const groupEnd = s.includes('.') ? s.indexOf('.') + 1 : 0
  let end = s.length
  while (s.length > 16 && end > groupEnd) {
    let begin = end
    while (begin > groupEnd && !'_.'.includes(s[begin - 1])) begin--
    for (let i = end - 1; i > begin && s.length > 16; i--) if ('aeiou'.includes(s[i])) s = s.slice(0, i) + s.slice(i + 1)
    end = begin > groupEnd ? begin - 1 : groupEnd
  }
  return s
}

async function downloadParams() {
  const start = now()
  const l = new common.ParamRequestList(); l.targetSystem = 1; l.targetComponent = 1
  send(l)
  let rereads = 0
  while (seen.count < 0 || seen.params.size < seen.count) {
    await sleep(50)
    if (now() - start > 30000) fail(`parameters: ${seen.params.size} of ${seen.count} after 30 s`)
    // Like QGC: when the list goes quiet, read the missing ones by index.
    if (seen.count > 0 && now() - (seen.lastParamAt || start) > 300) {
      for (let i = 0; i < seen.count; i++) {
        if (seen.params.has(i)) continue
        const r = new common.ParamRequestRead(); r.targetSystem = 1; r.targetComponent = 1; r.paramIndex = i; r.paramId = ''
        send(r); rereads++
      }
      seen.lastParamAt = now()
    }
    if (seen.count < 0 && now() - start > 2000) { send(l); }
  }
  return { ms: now() - start, rereads }
}

// --- connect ---------------------------------------------------------------------------------
const t0 = now()
await waitFor((n, m) => n === 'HEARTBEAT' && m.type === minimal.MavType.QUADROTOR, 10000, 'the vehicle heartbeat')
const tHeartbeat = now()
if (mode === 'params') {
  const d = await downloadParams()
  console.log(`params: ${seen.params.size} of ${seen.count} in ${d.ms.toFixed(0)} ms at ${(loss * 100).toFixed(0)} % loss ` +
    `(${dropped} datagrams dropped, ${d.rereads} re-read by index)`)
  clearInterval(hbTimer); sock.close(); process.exit(0)
}
console.log(`heartbeat ${(tHeartbeat - t0).toFixed(0)} ms after start: type ${seen.heartbeat.type}, autopilot ${seen.heartbeat.autopilot}`)
const versionSeen = waitFor((n) => n === 'AUTOPILOT_VERSION', 3000, 'AUTOPILOT_VERSION')
const ack = await command(512, [148], 'REQUEST_MESSAGE(AUTOPILOT_VERSION)')
if (ack.result !== 0) fail(`REQUEST_MESSAGE answered ${ack.result}`)
const version = await versionSeen
if (!(BigInt(version.capabilities) & 8192n)) fail('AUTOPILOT_VERSION does not say MAVLink 2')
const d = await downloadParams()
console.log(`connected: heartbeat -> parameters loaded in ${(now() - tHeartbeat).toFixed(0)} ms ` +
  `(${seen.count} parameters, list ${d.ms.toFixed(0)} ms, ${d.rereads} re-read)`)

// --- parameters: count, indices, values equal to the drone's own list ------------------------
const expected = JSON.parse((await import('node:fs')).readFileSync(fourth, 'utf8'))
if (seen.count !== expected.length) fail(`param_count ${seen.count}, the drone has ${expected.length}`)
const byName = new Map([...seen.params.values()].map(p => [p.paramId.replace(/\0+$/, ''), p]))
for (let i = 0; i < seen.count; i++) if (seen.params.get(i).paramIndex !== i) fail(`index ${i} inconsistent`)
for (const e of expected) {
  const p = byName.get(mavlinkName(e.name))
  if (!p) fail(`${e.name} (${mavlinkName(e.name)}) missing`)
  if (Math.fround(p.paramValue) !== Math.fround(e.value)) fail(`${e.name}: MAVLink ${p.paramValue}, link ${e.value}`)
}
console.log(`parameters: ${expected.length} names and values equal to swiftlet link param list`)
// Set a gain and read it back.
const kp = byName.get('rate.roll.kp')
if (!kp) fail('no rate.roll.kp')
const newKp = Math.fround(kp.paramValue * 1.25)
const setAnswer = waitFor((n, m) => n === 'PARAM_VALUE' && m.paramId.startsWith('rate.roll.kp'), 3000, 'the PARAM_SET answer')
const s = new common.ParamSet(); s.targetSystem = 1; s.targetComponent = 1; s.paramId = 'rate.roll.kp'; s.paramValue = newKp; s.paramType = 9
send(s)
if (Math.fround((await setAnswer).paramValue) !== newKp) fail('PARAM_SET not stored')
const readBack = waitFor((n, m) => n === 'PARAM_VALUE' && m.paramId.startsWith('rate.roll.kp'), 3000, 'PARAM_REQUEST_READ')
const r = new common.ParamRequestRead(); r.targetSystem = 1; r.targetComponent = 1; r.paramIndex = -1; r.paramId = 'rate.roll.kp'
send(r)
if (Math.fround((await readBack).paramValue) !== newKp) fail('read back differs')
console.log(`PARAM_SET rate.roll.kp ${kp.paramValue} -> ${newKp}, read back equal`)

// --- fly with MANUAL_CONTROL at 25 Hz -----------------------------------------------------
let stick = { z: 0, x: 0, on: true }
const manual = setInterval(() => {
  if (!stick.on) return
  const m = new common.ManualControl(); m.target = 1; m.x = stick.x; m.y = 0; m.z = stick.z; m.r = 0; m.buttons = 0
  send(m)
}, 40)
// An arming refusal: throttle up.
stick.z = 600
await sleep(600)
const refusalFrom = seen.texts.length
const refused = await command(400, [1, 0], 'arm with throttle up')
if (refused.result !== 2) fail(`arming with throttle up answered ${refused.result}, not DENIED`)
const reason = seen.texts.slice(refusalFrom).map(t => t.text).join(' | ')
if (!/throttle/.test(reason)) fail(`no STATUSTEXT naming the reason: "${reason}"`)
console.log(`arming refused: MAV_RESULT_DENIED, STATUSTEXT "${reason}"`)
stick.z = 0
await sleep(600)
const armed = await command(400, [1, 0], 'arm')
if (armed.result !== 0) fail(`arm answered ${armed.result}: ${seen.texts.slice(-2).map(t => t.text).join(' | ')}`)
await waitFor((n, m) => n === 'HEARTBEAT' && (m.baseMode & 128), 2500, 'the armed flag in HEARTBEAT')
console.log('armed: COMMAND_ACK ACCEPTED, HEARTBEAT armed')
stick.z = 850
const climbStart = now()
while (!(seen.altitude > 1.0)) {
  if (now() - climbStart > 10000) fail(`did not climb above 1 m (ALTITUDE ${seen.altitude})`)
  await sleep(20)
}
stick.z = 720
await sleep(1000)
console.log(`climbed to ${seen.altitude.toFixed(2)} m in ${((now() - climbStart) / 1000).toFixed(1)} s`)
// Stick forward (x = 300, 30 % of the 30 deg angle-mode range): ATTITUDE must pitch nose down.
stick.x = 300
let minPitch = 0
const leanStart = now()
while (now() - leanStart < 1000) { minPitch = Math.min(minPitch, seen.attitude.pitch * 180 / Math.PI); await sleep(20) }
stick.x = 0
if (!(minPitch < -5)) fail(`stick forward: pitch ${minPitch.toFixed(1)} deg, expected nose down`)
console.log(`stick forward: pitched ${minPitch.toFixed(1)} deg (nose down); MANUAL_CONTROL stops now`)
await sleep(500)
const stopAt = now()
const textsFrom = seen.texts.length
stick.on = false
const failsafe = await waitFor((n, m) => n === 'STATUSTEXT' && /FAILSAFE/.test(m.text), 3000, 'FAILSAFE')
const failsafeMs = seen.texts.slice(textsFrom).find(t => /FAILSAFE/.test(t.text)).at - stopAt
if (seen.heartbeat && (seen.heartbeat.baseMode & 128) === 0) fail('disarmed at once instead of a failsafe')
await waitFor((n, m) => n === 'HEARTBEAT' && !(m.baseMode & 128), 40000, 'landing and disarming')
const tilt = Math.max(Math.abs(seen.attitude.roll), Math.abs(seen.attitude.pitch)) * 180 / Math.PI
console.log(`FAILSAFE ${failsafeMs.toFixed(0)} ms after the last MANUAL_CONTROL ("${failsafe.text.replace(/\0+$/, '')}"); ` +
  `landed and disarmed ${((now() - stopAt) / 1000).toFixed(1)} s later, tilt ${tilt.toFixed(1)} deg, height ${seen.altitude.toFixed(2)} m`)
if (tilt > 5) fail('not level after landing')
if (!(seen.altitude < 0.2)) fail('not on the ground')
clearInterval(manual); clearInterval(hbTimer)
console.log(`ATTITUDE received ${seen.attitudes} times`)
sock.close()
process.exit(0)
