// mavlink.golden: node-mavlink (an independent MAVLink 2 implementation, npm, pinned in
// ground/mavlink/peer/package-lock.json) against our codec, both ways, plain and signed.
//   1. every message our codec encodes is split, CRC-checked (and signature-checked) and decoded
//      by node-mavlink with the same field values;
//   2. every message the vehicle accepts, encoded by node-mavlink, is decoded by ours.
// usage: node ground/mavlink/peer/golden.mjs GOLDEN_TOOL (beside its node_modules)
// PROTOCOL_VERSION (300) is not in node-mavlink's tables: it is checked by our CRC_EXTRA test only.
import { execFileSync } from 'node:child_process'
import { createHash } from 'node:crypto'
import { Readable } from 'node:stream'
import {
  MavLinkProtocolV2, MavLinkPacketSplitter, MavLinkPacketParser, minimal, standard, common,
} from 'node-mavlink'

const tool = process.argv[2]
const REGISTRY = { ...minimal.REGISTRY, ...standard.REGISTRY, ...common.REGISTRY }
const KEY_TEXT = 'golden-passphrase'
const KEY = createHash('sha256').update(KEY_TEXT).digest()
const AT_2025_MS = Date.UTC(2025, 0, 1)
let failures = 0
const fail = (msg) => { console.log('FAIL: ' + msg); failures++ }

// our snake_case XML names -> node-mavlink's camelCase; COMMAND_*'s params are _param1.._param7,
// COMMAND_INT's x, y, z are _param5.._param7.
const camel = (s) => s.replace(/_([a-z0-9])/g, (_, c) => c.toUpperCase())
function nodeName(msg, field) {
  if (/^COMMAND_(LONG|INT)$/.test(msg)) {
    if (/^param[1-7]$/.test(field)) return '_' + field
    if (msg === 'COMMAND_INT' && field === 'x') return '_param5'
    if (msg === 'COMMAND_INT' && field === 'y') return '_param6'
    if (msg === 'COMMAND_INT' && field === 'z') return '_param7'
  }
  return camel(field)
}
function same(a, b) {
  if (typeof b === 'bigint') return String(b) === String(a)
  if (Array.isArray(a)) return Array.isArray(b) && a.length === b.length && a.every((x, i) => same(x, b[i]))
  if (typeof a === 'number' && typeof b === 'number') return Math.fround(a) === Math.fround(b)
  if (typeof a === 'string') return a === String(b).replace(/\0+$/, '')
  return a === b
}

async function parseAll(buffers) {
  const input = Readable.from(buffers)
  const reader = input.pipe(new MavLinkPacketSplitter()).pipe(new MavLinkPacketParser())
  const out = []
  for await (const packet of reader) out.push(packet)
  return out
}

// 1. ours -> node-mavlink
for (const signed of [false, true]) {
  const lines = execFileSync(tool, signed ? ['encode', '--key', KEY_TEXT] : ['encode']).toString().trim().split('\n')
  let checked = 0
  for (const line of lines) {
    const [name, hex, json] = [line.split(' ')[0], line.split(' ')[1], line.split(' ').slice(2).join(' ')]
    if (name === 'PROTOCOL_VERSION') continue
    const want = JSON.parse(json)
    const packets = await parseAll([Buffer.from(hex, 'hex')])
    if (packets.length !== 1) { fail(`${name}${signed ? ' signed' : ''}: node-mavlink did not accept our frame ${hex}`); continue }
    const p = packets[0]
    const clazz = REGISTRY[p.header.msgid]
    if (!clazz || clazz.MSG_NAME !== name) { fail(`${name}: node-mavlink read message ${p.header.msgid}`); continue }
    if (signed) {
      if (!p.signature) { fail(`${name}: no signature seen`); continue }
      if (!p.signature.matches(KEY)) { fail(`${name}: our signature does not verify in node-mavlink`); continue }
    }
    const data = p.protocol.data(p.payload, clazz)
    for (const [field, value] of Object.entries(want)) {
      const got = data[nodeName(name, field)]
      if (!same(value, got)) fail(`${name}.${field}: ours ${JSON.stringify(value)}, node-mavlink ${String(got)}`)
    }
    checked++
  }
  console.log(`ours -> node-mavlink${signed ? ' (signed)' : ''}: ${checked} messages, every field equal`)
}

// 2. node-mavlink -> ours: the messages the vehicle accepts.
function build(clazz, seed) {
  const m = new clazz()
  clazz.FIELDS.forEach((f, i) => {
    const k = seed + i
    if (f.type.startsWith('char')) m[f.name] = 'n' + k
    else if (f.type.startsWith('float')) m[f.name] = f.length ? Array.from({ length: f.length }, (_, j) => k + j + 0.5) : k * 1.5 - 4
    else if (f.type.startsWith('uint64')) m[f.name] = BigInt(k * 1000003)
    else if (f.type.startsWith('int')) m[f.name] = ((k % 2) ? -1 : 1) * (k * 7 % 100)
    else m[f.name] = (k * 11) % 200
  })
  return m
}
const accepted = [minimal.Heartbeat, common.ParamRequestRead, common.ParamRequestList, common.ParamSet,
  common.CommandLong, common.CommandInt, common.ManualControl, common.MissionRequestList, common.MissionAck]
for (const signed of [false, true]) {
  const proto = signed ? new MavLinkProtocolV2(255, 190, MavLinkProtocolV2.IFLAG_SIGNED) : new MavLinkProtocolV2(255, 190)
  const sent = []
  accepted.forEach((clazz, i) => {
    const m = build(clazz, 3 + i)
    let buf = proto.serialize(m, i)
    // One second apart, as our decoder's clock advances: no replay, inside the 60 s window.
    if (signed) buf = proto.sign(buf, 2, KEY, AT_2025_MS + 1000 * (i + 1))
    sent.push({ name: clazz.MSG_NAME, m, hex: buf.toString('hex'), clazz })
  })
  const out = execFileSync(tool, signed ? ['decode', '--key', KEY_TEXT] : ['decode'],
    { input: sent.map(s => s.hex).join('\n') + '\n' }).toString().trim().split('\n')
  sent.forEach((s, i) => {
    const line = out[i] || ''
    if (!line.startsWith(s.name + ' ')) { fail(`${s.name}${signed ? ' signed' : ''}: ours said "${line}" for ${s.hex}`); return }
    const got = JSON.parse(line.slice(s.name.length + 1))
    for (const [field, value] of Object.entries(got)) {
      const mine = s.m[nodeName(s.name, field)]
      if (!same(value, mine)) fail(`${s.name}.${field}: node-mavlink ${String(mine)}, ours ${JSON.stringify(value)}`)
    }
  })
  console.log(`node-mavlink -> ours${signed ? ' (signed)' : ''}: ${sent.length} messages decoded`)
}

// 3. A frame node-mavlink signs with another key is refused by ours in signed-only mode.
{
  const proto = new MavLinkProtocolV2(255, 190, MavLinkProtocolV2.IFLAG_SIGNED)
  const wrong = createHash('sha256').update('not-the-key').digest()
  const buf = proto.sign(proto.serialize(build(minimal.Heartbeat, 1), 0), 2, wrong, AT_2025_MS + 1000)
  const plain = new MavLinkProtocolV2(255, 190).serialize(build(minimal.Heartbeat, 1), 1)
  const out = execFileSync(tool, ['decode', '--key', KEY_TEXT], { input: buf.toString('hex') + '\n' + plain.toString('hex') + '\n' })
    .toString().trim().split('\n')
  if (!/^REJECT .*bad_signature=1/.test(out[0])) fail(`a wrongly signed frame was not refused: ${out[0]}`)
  if (!/^REJECT .*unsigned=1/.test(out[1])) fail(`an unsigned frame was not refused in signed-only mode: ${out[1]}`)
}

if (failures) { console.log(`${failures} failures`); process.exit(1) }
console.log('ok: node-mavlink and our codec agree on every message, plain and signed')
