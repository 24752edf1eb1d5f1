#include "swiftlet/sim/experiments.h"

#include <algorithm>
#include <cmath>

#include "swiftlet/math/angle.h"
#include "swiftlet/math/euler.h"
#include "swiftlet/sim/scripted_pilot.h"
#include "swiftlet/sim/simulation.h"

namespace swiftlet::sim {

namespace {

constexpr double kTakeOff = 3.0;     // s of flight before the first segment
constexpr double kCrashTilt = 60.0;  // deg: beyond this a run counts as crashed

Vehicle configured(const Vehicle& v, const Controller& c) {
  Vehicle out = v;
  for (const auto& [name, value] : c.params) out.parameters[name] = value;
  return out;
}

double arm_length(const Vehicle& v, bool along_y) {
  double l = 0.0;
  for (const Rotor& r : v.rotors)
    l = std::max(l, static_cast<double>(std::fabs(along_y ? r.y : r.x)));
  return l;
}

double differential_effort(const MotorOutputs& m) {
  const double mean = (m.command[0] + m.command[1] + m.command[2] + m.command[3]) / 4.0;
  double e = 0.0;
  for (float c : m.command) e += (c - mean) * (c - mean);
  return e;
}

// Flies `sim` with the pilot for `seconds`, appending the true attitude to the series.
struct Recorder {
  Simulation& sim;
  ScriptedPilot& pilot;
  Series roll, pitch;
  Trace* trace = nullptr;
  double effort = 0.0;
  bool crashed = false;
  bool airborne_expected = false;

  void fly(double seconds) {
    pilot.fly(seconds, [&] {
      const BodyState& st = sim.model().state();
      const EulerZyx e = euler_from_quaternion(st.attitude);
      const double t = sim.time();
      roll.t.push_back(t);
      roll.y.push_back(rad_to_deg(e.roll));
      pitch.t.push_back(t);
      pitch.y.push_back(rad_to_deg(e.pitch));
      const double d = differential_effort(sim.motors());
      effort += d / static_cast<double>(sim.control_rate_hz());
      const float tilt = rad_to_deg(tilt_angle(st.attitude));
      if (tilt > kCrashTilt || (airborne_expected && sim.model().on_ground()) ||
          sim.controller().state() == FlightState::kDisarmed) {
        crashed = true;
      }
      if (trace != nullptr) {
        const float max_angle = sim.controller().parameters().get(ParamId::kCtlMaxAngle);
        trace->t.push_back(t);
        trace->roll.push_back(rad_to_deg(e.roll));
        trace->pitch.push_back(rad_to_deg(e.pitch));
        trace->roll_sp.push_back(pilot.cmd.roll * max_angle);
        trace->pitch_sp.push_back(pilot.cmd.pitch * max_angle);
        trace->effort.push_back(d);
      }
    });
  }
};

SimConfig config_for(std::uint64_t seed, const ExperimentSettings& s) {
  SimConfig c;
  c.seed = seed;
  c.mount = s.mount;
  return c;
}

// One experiment flight: the simulation, its pilot and the recorder, armed and airborne (or
// spinning on the rig) once take_off() returns.
struct Flight {
  Flight(const Vehicle& v, const SimConfig& cfg, const ExperimentSettings& s,
         const std::string& label, bool keep_trace)
      : sim(v, cfg), pilot(sim), rec{sim, pilot, {}, {}, keep_trace ? &trace : nullptr} {
    pilot.altitude = s.mount == Mount::kRig ? 1.0f : 1.5f;
    trace.label = label;
    pilot.arm();
    rec.fly(kTakeOff);
    rec.airborne_expected = s.mount == Mount::kFree;
    max_angle = sim.controller().parameters().get(ParamId::kCtlMaxAngle);
  }
  Simulation sim;
  ScriptedPilot pilot;
  Trace trace;
  Recorder rec;
  float max_angle = 30.0f;
};

void set_stick(PilotCommand& cmd, char axis, double deg, float max_angle) {
  const float stick = static_cast<float>(deg) / max_angle;
  cmd.roll = axis == 'r' ? stick : 0.0f;
  cmd.pitch = axis == 'p' ? stick : 0.0f;
}

}  // namespace

std::vector<Controller> default_controllers() {
  return {{"classical", {{"ctl.law", 0}}},
          {"hybrid", {{"ctl.law", 1}}},
          {"betaflight", {{"ctl.law", 2}}}};
}

std::vector<AgitationRun> run_agitation(const Vehicle& v, const Controller& c, std::uint64_t seed,
                                        const ExperimentSettings& s, std::vector<Trace>* traces) {
  const Vehicle vc = configured(v, c);
  SimConfig cfg = config_for(seed, s);
  // Schedule: after arming (1.25 s) and take-off, 6 s segments: hold the attitude 2 s, impulse,
  // observe 3 s, back to level 1 s.
  struct Segment {
    char axis;
    double holding;
    double t_impulse;
  };
  std::vector<Segment> plan;
  const double start = 1.25 + kTakeOff;
  const double ly = arm_length(v, true), lx = arm_length(v, false);
  for (double holding : s.holding_angles) {
    for (char axis : {'r', 'p'}) {
      const double t = start + 6.0 * static_cast<double>(plan.size()) + 2.0;
      plan.push_back({axis, holding, t});
      // Roll: down on the right side (+y); pitch: down on the front (+x), a nose-down torque.
      const Vec3 point = axis == 'r' ? Vec3{0.0f, static_cast<float>(ly), 0.0f}
                                     : Vec3{static_cast<float>(lx), 0.0f, 0.0f};
      cfg.impulses.push_back(
          {t, s.impulse_duration, {0.0f, 0.0f, static_cast<float>(s.impulse_force)}, point});
    }
  }
  Flight f(vc, cfg, s, c.name + "/seed" + std::to_string(seed), traces != nullptr);
  Recorder& rec = f.rec;
  ScriptedPilot& pilot = f.pilot;
  const float max_angle = f.max_angle;
  std::vector<AgitationRun> out;
  for (const Segment& seg : plan) {
    const double effort0 = rec.effort;
    set_stick(pilot.cmd, seg.axis, seg.holding, max_angle);
    rec.fly(5.0);
    set_stick(pilot.cmd, seg.axis, 0.0, max_angle);
    rec.fly(1.0);
    AgitationRun r;
    r.controller = c.name;
    r.seed = seed;
    r.axis = seg.axis;
    r.holding_deg = seg.holding;
    r.impulse_nms = s.impulse_force * s.impulse_duration * (seg.axis == 'r' ? ly : lx);
    r.m = disturbance_metrics(seg.axis == 'r' ? rec.roll : rec.pitch, seg.t_impulse,
                              seg.t_impulse + 3.0);
    r.peak_per_impulse = r.m.peak / (1e3 * r.impulse_nms);
    r.effort = rec.effort - effort0;
    r.crashed = rec.crashed;
    out.push_back(r);
  }
  if (traces != nullptr) traces->push_back(std::move(f.trace));
  return out;
}

std::vector<StepRun> run_steps(const Vehicle& v, const Controller& c, std::uint64_t seed,
                               const ExperimentSettings& s, std::vector<Trace>* traces) {
  Flight f(configured(v, c), config_for(seed, s), s, c.name + "/seed" + std::to_string(seed),
           traces != nullptr);
  Recorder& rec = f.rec;
  ScriptedPilot& pilot = f.pilot;
  Simulation& sim = f.sim;
  const float max_angle = f.max_angle;
  std::vector<StepRun> out;
  for (char axis : {'r', 'p'}) {
    for (double a : s.step_amplitudes) {
      const double t0 = sim.time();
      const Series& series = axis == 'r' ? rec.roll : rec.pitch;
      double y0 = 0.0;
      int n = 0;
      for (std::size_t i = series.t.size(); i-- > 0 && series.t[i] > t0 - 0.5;) {
        y0 += series.y[i];
        ++n;
      }
      y0 = n > 0 ? y0 / n : 0.0;
      set_stick(pilot.cmd, axis, a, max_angle);
      rec.fly(2.5);
      set_stick(pilot.cmd, axis, 0.0, max_angle);
      rec.fly(2.5);
      StepRun r;
      r.controller = c.name;
      r.seed = seed;
      r.axis = axis;
      r.amplitude_deg = a;
      r.m = step_metrics(series, t0, t0 + 2.5, y0, a);
      r.crashed = rec.crashed;
      out.push_back(r);
    }
    if (s.rapid_changes) {
      // "Rapid set-point changes" (the seed paper): eight reversals of +-10 deg every 0.25 s.
      for (int k = 0; k < 8; ++k) {
        const double a = k % 2 == 0 ? 10.0 : -10.0;
        const double t0 = sim.time();
        set_stick(pilot.cmd, axis, a, max_angle);
        rec.fly(0.25);
        StepRun r;
        r.controller = c.name;
        r.seed = seed;
        r.axis = axis;
        r.amplitude_deg = 20.0;  // each reversal moves the set-point by 20 deg
        r.rapid = true;
        r.m = step_metrics(axis == 'r' ? rec.roll : rec.pitch, t0, t0 + 0.25, -a, a);
        r.crashed = rec.crashed;
        out.push_back(r);
      }
      set_stick(pilot.cmd, axis, 0.0, max_angle);
      rec.fly(2.0);
    }
  }
  if (traces != nullptr) traces->push_back(std::move(f.trace));
  return out;
}

double tuning_cost(const Vehicle& v, const Controller& c, std::uint64_t seed,
                   const ExperimentSettings& s) {
  ExperimentSettings lean = s;
  lean.step_amplitudes = {10.0, -10.0};
  lean.holding_angles = {0.0};
  lean.rapid_changes = false;
  double cost = 0.0;
  const std::vector<StepRun> steps = run_steps(v, c, seed, lean, nullptr);
  for (const StepRun& r : steps)
    cost += (r.crashed ? 100.0 : r.m.iae / std::fabs(r.amplitude_deg)) /
            static_cast<double>(steps.size());
  const std::vector<AgitationRun> hits = run_agitation(v, c, seed, lean, nullptr);
  for (const AgitationRun& r : hits)
    cost += (r.crashed ? 100.0 : r.m.iae / 5.0) / static_cast<double>(hits.size());
  return cost;
}

std::vector<std::vector<std::string>> tunable_gains(const Controller& c) {
  const auto law = c.params.count("ctl.law") ? static_cast<int>(c.params.at("ctl.law")) : 1;
  if (law == 2) {
    return {{"ang.roll.kp", "ang.pitch.kp"},   {"bf.roll.kp", "bf.pitch.kp"},
            {"bf.roll.ki", "bf.pitch.ki"},     {"bf.roll.kd", "bf.pitch.kd"},
            {"bf.roll.dmax", "bf.pitch.dmax"}, {"bf.kff"}};
  }
  std::vector<std::vector<std::string>> g = {{"ang.roll.kp", "ang.pitch.kp"},
                                             {"ang.roll.kd", "ang.pitch.kd"},
                                             {"rate.roll.kp", "rate.pitch.kp"},
                                             {"rate.roll.ki", "rate.pitch.ki"},
                                             {"rate.roll.kd", "rate.pitch.kd"}};
  if (law == 1) g.push_back({"brake.roll.kb", "brake.pitch.kb"});
  return g;
}

TuneResult tune(const Vehicle& v, const Controller& start, int budget, const ExperimentSettings& s,
                const std::function<void(int, double)>& progress) {
  const auto groups = tunable_gains(start);
  auto base_value = [&](const std::string& name) {
    if (start.params.count(name)) return start.params.at(name);
    if (v.parameters.count(name)) return v.parameters.at(name);
    return static_cast<double>(param_def(find_param(name.c_str())).default_value);
  };
  auto controller_at = [&](const std::vector<double>& log2x) {
    Controller c = start;
    for (std::size_t g = 0; g < groups.size(); ++g) {
      for (const std::string& name : groups[g]) {
        const ParamDef& d = param_def(find_param(name.c_str()));
        const double value = base_value(name) * std::exp2(log2x[g]);
        c.params[name] = std::clamp(value, static_cast<double>(d.min), static_cast<double>(d.max));
      }
    }
    return c;
  };
  TuneResult r;
  std::vector<double> x(groups.size(), 0.0);
  constexpr std::uint64_t kTuneSeed = 1000;  // evaluation runs use other seeds
  double best = tuning_cost(v, controller_at(x), kTuneSeed, s);
  r.initial_cost = best;
  r.evaluations = 1;
  if (progress) progress(r.evaluations, best);
  double step = 1.0;
  while (r.evaluations < budget && step >= 1.0 / 16.0) {
    bool improved = false;
    for (std::size_t i = 0; i < x.size() && r.evaluations < budget; ++i) {
      for (double sign : {+1.0, -1.0}) {
        std::vector<double> trial = x;
        trial[i] += sign * step;
        const double cost = tuning_cost(v, controller_at(trial), kTuneSeed, s);
        ++r.evaluations;
        if (progress) progress(r.evaluations, std::min(cost, best));
        if (cost < best) {
          best = cost;
          x = trial;
          improved = true;
          break;
        }
        if (r.evaluations >= budget) break;
      }
    }
    if (!improved) step *= 0.5;
  }
  r.final_cost = best;
  r.tuned = controller_at(x);
  for (std::size_t g = 0; g < groups.size(); ++g) r.multipliers[groups[g][0]] = std::exp2(x[g]);
  return r;
}

}  // namespace swiftlet::sim
