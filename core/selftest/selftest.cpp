#include "selftest.h"

#include <cstdio>
#include <cstring>

#include "swiftlet/control/mixer.h"
#include "swiftlet/control/pid.h"
#include "swiftlet/drivers/battery_monitor.h"
#include "swiftlet/drivers/icm42688.h"
#include "swiftlet/drivers/motor_protocol.h"
#include "swiftlet/drivers/mpu6050.h"
#include "swiftlet/flight/flight_controller.h"
#include "swiftlet/link/pairing.h"
#include "swiftlet/math/euler.h"
#include "swiftlet/params/parameter_blob.h"
#include "swiftlet/params/parameter_service.h"
#include "swiftlet/runtime/control_task.h"
#include "swiftlet/testing/fake_icm42688.h"
#include "swiftlet/testing/fake_mpu6050.h"
#include "swiftlet/testing/toy_rotor_plant.h"
#include "swiftlet/testing/truth_estimator.h"

namespace swiftlet::selftest {

namespace {

Result g_result;

void check(bool ok, const char* what) {
  ++g_result.checks;
  if (!ok) {
    ++g_result.failures;
    std::printf("FAIL: %s\n", what);
  }
}

bool near(float a, float b, float tol) { return (a > b ? a - b : b - a) <= tol; }

std::uint32_t fnv1a(std::uint32_t h, float v) {
  std::uint32_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  for (int i = 0; i < 4; ++i) {
    h ^= (bits >> (8 * i)) & 0xFFu;
    h *= 16777619u;
  }
  return h;
}

// Deterministic pseudo-random input in [-1, 1): integer LCG, exact on every target.
struct Lcg {
  std::uint32_t state = 12345u;
  float next() {
    state = state * 1664525u + 1013904223u;
    return static_cast<float>(state >> 8) * (1.0f / 8388608.0f) - 1.0f;
  }
};

PidSettings hybrid_roll_settings() {
  PidSettings s;
  s.kp = 6.0f;
  s.ki = 0.5f;
  s.kd = 0.05f;
  s.integral_limit = 60.0f;
  s.output_limit = 300.0f;
  s.d_cutoff_hz = 40.0f;
  s.sample_rate_hz = 400.0f;
  s.selective = {true, 3.0f, 0.2f, 10.0f, 5.0f};
  s.brake = {0.02f, 1, 0.0f};
  return s;
}

void check_selective_derivative() {
  SelectiveDerivative<float> roll;
  roll.configure({true, 3.0f, 0.2f, 10.0f, 5.0f});
  check(roll.factor(0.0f) == 1.0f, "S_roll(0) = 1");
  check(near(roll.factor(20.0f), 50.0f / 79.2f, 1e-5f), "S_roll(20) = 50/79.2");
  check(near(roll.factor(-30.0f), 50.0f / 179.2f, 1e-5f), "S_roll(-30) = 50/179.2");
  SelectiveDerivative<float> pitch;
  pitch.configure({true, 5.0f, 0.067f, 10.0f, 5.0f});
  check(near(pitch.factor(30.0f), 50.0f / 59.625f, 1e-5f), "S_pitch(30) = 50/59.625");
}

void check_brake_once() {
  FeedforwardBrake<float> b;
  b.configure({0.1f, 1, 0.0f}, 400.0f);
  int pulses = 0;
  float e = 10.0f;
  for (int i = 0; i < 50; ++i) {  // error closing steadily: one event, one pulse
    const float next = e - 0.1f;
    if (b.update(next, next - e) != 0.0f) ++pulses;
    e = next;
  }
  check(pulses == 1, "braking fires once per convergence event");
}

void check_mixer() {
  Mixer m;
  m.configure({MixerGeometry::kQuadX, 0.05f, true});
  const MixerResult hover = m.mix({0.5f, 0.0f, 0.0f, 0.0f});
  bool equal = true;
  for (float c : hover.motors.command) equal = equal && c == hover.motors.command[0];
  check(equal && !hover.saturated, "level hover: four equal motors");
  const MixerResult roll = m.mix({0.5f, 0.2f, 0.0f, 0.0f});
  check(roll.motors.command[2] > roll.motors.command[1], "positive roll lifts the left motors");
  const MixerResult low = m.mix({0.0f, 0.3f, 0.0f, 0.0f});
  check(near(low.motors.command[2] - low.motors.command[1], 0.6f, 1e-5f),
        "air mode keeps the roll differential at zero throttle");
}

// PID (float and fixed) and mixer over 2000 ticks of synthetic input; hashes every output bit.
void control_hash_and_fixed_agreement() {
  Pid<float> pf;
  Pid<Q16> pq;
  pf.configure(hybrid_roll_settings());
  pq.configure(hybrid_roll_settings());
  Mixer mixer;
  mixer.configure({MixerGeometry::kQuadX, 0.05f, true});
  Lcg rng;
  std::uint32_t h = 2166136261u;
  float angle = 0.0f, worst = 0.0f;
  for (int i = 0; i < 2000; ++i) {
    const float setpoint = (i / 400) % 2 == 0 ? 10.0f : -10.0f;
    const float rate = 40.0f * rng.next();
    angle += rate * 0.0025f;
    const PidInput<float> in{setpoint, angle, rate, true, true, false};
    const float uf = pf.update(in);
    const float uq = pq.update(convert_input<Q16>(in)).to_float();
    worst = worst > (uf - uq) ? worst : (uq - uf > worst ? uq - uf : worst);
    const MixerResult mr = mixer.mix({0.4f, uf * 0.001f, 0.3f * rng.next(), 0.1f * rng.next()});
    h = fnv1a(h, uf);
    h = fnv1a(h, uq);
    for (float c : mr.motors.command) h = fnv1a(h, c);
  }
  check(worst < 0.05f, "fixed-point PID within 0.05 deg/s of float");
  g_result.control_hash = h;
}

// own_estimator: the FlightController flies its own estimator (the default inertial AHRS) on
// the plant's IMU samples; otherwise a truth stub, so the control part alone is hashed.
std::uint32_t closed_loop_flight(bool own_estimator) {
  testing::TruthEstimator estimator;
  testing::ToyRotorPlant plant;
  plant.attitude = quaternion_from_euler({deg_to_rad(10.0f), deg_to_rad(-5.0f), 0.0f});
  FlightController stubbed(estimator);
  FlightController own;
  FlightController& fc = own_estimator ? own : stubbed;
  PilotCommand cmd;
  std::uint64_t t = 1000;
  const std::uint64_t dt_us = 2500;
  bool armed = false, failsafe_seen = false;
  std::uint32_t h = 2166136261u;
  for (int i = 0; i < 4000; ++i, t += dt_us) {
    const float seconds = static_cast<float>(i) * 0.0025f;
    if (seconds < 6.0f) cmd.received_us = t;  // link lost at 6 s
    cmd.arm = seconds >= 1.2f;                // after the first 1 s loop-rate window
    cmd.throttle = seconds >= 1.5f ? 0.5f : 0.0f;
    // 8.5 s: the failsafe's descent touches down (20 ms at 1.8 g), then rests at 1 g.
    plant.load_factor = (i >= 3400 && i < 3408) ? 1.8f : 1.0f;
    estimator.set_attitude(plant.attitude);
    const MotorOutputs out = fc.step(plant.sample(t), cmd, t);
    plant.step(out, 0.0025f);
    armed = armed || fc.state() == FlightState::kArmed;
    failsafe_seen = failsafe_seen || fc.state() == FlightState::kFailsafe;
    h = fnv1a(h, out.command[0]);
    if (i == 2300) {  // 5.75 s: levelled after 4 s of flight
      const EulerZyx e = euler_from_quaternion(plant.attitude);
      check(near(rad_to_deg(e.roll), 0.0f, 1.0f) && near(rad_to_deg(e.pitch), 0.0f, 1.0f),
            own_estimator ? "closed loop on the own estimator levels within 1 degree"
                          : "closed loop levels within 1 degree");
    }
  }
  check(armed, "closed loop: armed");
  check(failsafe_seen, "closed loop: FAILSAFE on link loss");
  check(fc.state() == FlightState::kDisarmed &&
            fc.state_machine().last_disarm() == DisarmReason::kLanded,
        "closed loop: landed and disarmed after failsafe");
  return h;
}

// The firmware's portable drivers on the target: the MPU-6050 sequence against the register
// fake, DShot frames, battery cells, the console's key line, the parameter blob.
void check_drivers() {
  static testing::FakeMpu6050 chip;
  testing::FakeMpu6050Clock clock;
  clock.chip = &chip;
  Mpu6050 imu(chip, clock);
  check(imu.init() == ImuStatus::kOk, "MPU-6050 starts against the register fake");
  chip.gyro_dps[0] = 100.0f;
  ImuSample s;
  check(imu.read(s) && near(s.gyro_rad_s.x, 1.7453f, 0.002f) &&
            near(s.accel_m_s2.z, -kGravity, 0.01f),
        "MPU-6050 scales and remaps a burst");
  static testing::FakeIcm42688 icm_chip;
  testing::FakeIcm42688Clock icm_clock;
  icm_clock.chip = &icm_chip;
  Icm42688 icm(icm_chip, icm_clock);
  icm_chip.gyro_dps[1] = -50.0f;
  ImuSample si;
  check(icm.init() == ImuStatus::kOk && icm.read(si) && near(si.gyro_rad_s.y, 0.8727f, 0.002f),
        "ICM-42688-P starts, scales and remaps against its register fake");
  check(motor_protocol::dshot_frame(1046, false) == 0x82C6, "DShot frame and CRC");
  check(
      motor_protocol::dshot_timing(motor_protocol::DshotSpeed::kDshot600, 40000000).one.high == 50,
      "DShot600 bit timing at 40 MHz");
  BatteryMonitor b;
  b.update(2100.0f, 0.01f);
  check(b.cells() == 1 && near(b.volts(), 4.2f, 1e-3f), "battery: one cell at 4.2 V");
  static const char kLine[] =
      "key 0102030405060708090a0b0c0d0e0f101112131415161718191a1b1c1d1e1f20";
  const link::ConsoleLine line = link::parse_console_line(kLine, sizeof kLine - 1);
  check(line.command == link::ConsoleCommand::kKey && line.key[31] == 0x20, "console key line");
  static ParameterTable table;
  static std::uint8_t blob[kParameterBlobCapacity];
  table.set("rate.roll.kp", 0.004f);
  const std::size_t n = encode_parameters(table, blob, sizeof blob);
  static ParameterTable back;
  const ParameterRestore r = decode_parameters(blob, n, back);
  check(r.valid && r.restored == kParamCount && back.get(ParamId::kRateRollKp) == 0.004f,
        "parameter blob round trip");
}

// The drone's control task body on the target, as the firmware runs it: the MPU-6050 driver
// against its register fake as the IMU, and the parameter service's two halves around it (a
// gain changed between steps; ctl.rate_hz, boot-only, stored for the next start).
void check_control_task_body() {
  struct NullMotors final : hal::Motors {
    MotorOutputs last;
    void write(const MotorOutputs& o) override { last = o; }
  };
  static testing::FakeMpu6050 chip;
  testing::FakeMpu6050Clock clock;
  clock.chip = &chip;
  static Mpu6050 imu(chip, clock);
  check(imu.init() == ImuStatus::kOk, "control task: the IMU starts");
  static NullMotors motors;
  static FlightController controller;
  static TripleBuffer<PilotCommand> commands;
  static TripleBuffer<FlightTelemetry> telemetry;
  static ParameterChannel channel;
  static link::ParamRequestQueue requests;
  static link::ParamReplyQueue replies;
  static ControlTask task(imu, motors, clock, controller, commands, telemetry, channel);
  static ParameterService service(channel, requests, replies);
  check(task.start() == 400.0f, "control task: starts at 400 Hz");
  link::ParamRequest set;
  set.kind = link::ParamRequest::Kind::kSet;
  link::copy_name(set.name, "ang.roll.kp");
  set.value = 4.5f;
  requests.push(set);
  link::copy_name(set.name, "ctl.rate_hz");
  set.value = 800.0f;
  requests.push(set);
  for (int i = 0; i < 40; ++i) {
    service.poll();
    chip.now_ms += 3;  // the fake's clock counts milliseconds
    task.step();
  }
  service.poll();
  link::ParamValueMessage a, b;
  check(replies.pop(a) && a.result == ParamError::kOk && a.value == 4.5f,
        "control task: a gain changes between steps");
  check(replies.pop(b) && b.result == ParamError::kOk && b.value == 800.0f && b.running == 400.0f,
        "control task: ctl.rate_hz waits for the next start");
  static FlightTelemetry snapshot;
  check(controller.parameters().get(ParamId::kAngRollKp) == 4.5f && task.ticks() == 40u &&
            telemetry.read(snapshot) && snapshot.imu_healthy,
        "control task: ticks, applies, publishes telemetry");
}

void check_state_refusal() {
  testing::TruthEstimator estimator;
  estimator.set_attitude(quaternion_from_euler({deg_to_rad(40.0f), 0.0f, 0.0f}));
  FlightController fc(estimator);
  PilotCommand cmd;
  std::uint64_t t = 1000;
  for (int i = 0; i < 600; ++i, t += 2500) {
    cmd.received_us = t;
    cmd.arm = i >= 500;
    fc.step(testing::ToyRotorPlant{}.sample(t), cmd, t);
  }
  check(fc.state() == FlightState::kDisarmed, "tilted 40 degrees: stays disarmed");
  check(fc.state_machine().arm_refusal() == ArmRefusal::kTiltTooHigh, "refusal says tilt");
}

}  // namespace

Result run() {
  g_result = {};
  check_selective_derivative();
  check_brake_once();
  check_mixer();
  control_hash_and_fixed_agreement();
  check_state_refusal();
  check_drivers();
  check_control_task_body();
  g_result.closed_loop_hash = closed_loop_flight(false);
  g_result.estimator_loop_hash = closed_loop_flight(true);
  return g_result;
}

}  // namespace swiftlet::selftest
