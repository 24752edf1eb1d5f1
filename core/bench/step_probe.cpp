// core_step_probe MODE [N]: runs N calls of one workload for callgrind to count instructions
// (scripts/count-instructions.sh). Only calls inside the measure_* functions are counted there.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "swiftlet/estimation/inertial_lowpass_ahrs.h"
#include "swiftlet/estimation/madgwick.h"
#include "workloads.h"

namespace swiftlet::bench {

// noinline + external linkage so callgrind's --toggle-collect can find them by name.
__attribute__((noinline)) float measure_control_step(ControlStepWorkload& w) {
  return w.step().command[0];
}
__attribute__((noinline)) float measure_pid_float(Pid<float>& pid, const PidInput<float>& in) {
  return pid.update(in);
}
__attribute__((noinline)) float measure_pid_fixed(Pid<Q16>& pid, const PidInput<Q16>& in) {
  return pid.update(in).to_float();
}
__attribute__((noinline)) float measure_mixer(const Mixer& m, const MixerInput& in) {
  return m.mix(in).motors.command[0];
}
__attribute__((noinline)) float measure_estimator(AttitudeEstimator& e, const ImuSample& s) {
  e.update(s, 0.0025f);
  return e.attitude().w;
}
// Exactly one float divide and one square root per call: scripts/check-step-divides.sh proves
// with it that its counter sees them before it trusts a count of zero.
__attribute__((noinline)) float measure_canary(const volatile float& a, const volatile float& b) {
  return a / b + std::sqrt(a);
}

}  // namespace swiftlet::bench

int main(int argc, char** argv) {
  using namespace swiftlet;
  using namespace swiftlet::bench;
  if (argc < 2) {
    std::fprintf(stderr,
                 "usage: core_step_probe step|step-fixed|step-stub|pid-float|pid-fixed|mixer|"
                 "mixer-saturated|madgwick6|madgwick9|inertial6|inertial9|canary [N]\n");
    return 2;
  }
  const char* mode = argv[1];
  const long n = argc > 2 ? std::strtol(argv[2], nullptr, 10) : 10000;
  if (n <= 0) {
    std::fprintf(stderr, "error: N must be a positive count\n");
    return 2;
  }
  float sink = 0.0f;
  if (std::strncmp(mode, "step", 4) == 0) {
    ControlStepWorkload w(std::strcmp(mode, "step-fixed") == 0,
                          std::strcmp(mode, "step-stub") != 0);
    if (!w.armed()) return 1;
    for (long i = 0; i < n; ++i) sink += measure_control_step(w);
  } else if (std::strcmp(mode, "pid-float") == 0 || std::strcmp(mode, "pid-fixed") == 0) {
    const std::vector<PidInput<float>> inputs = pid_inputs();
    const std::vector<PidInput<Q16>> fixed = to_fixed(inputs);
    Pid<float> pf;
    Pid<Q16> pq;
    pf.configure(default_hybrid_roll());
    pq.configure(default_hybrid_roll());
    const bool is_fixed = std::strcmp(mode, "pid-fixed") == 0;
    for (long i = 0; i < n; ++i) {
      const std::size_t k = static_cast<std::size_t>(i) % inputs.size();
      sink += is_fixed ? measure_pid_fixed(pq, fixed[k]) : measure_pid_float(pf, inputs[k]);
    }
  } else if (std::strcmp(mode, "mixer") == 0) {
    Mixer m;
    m.configure({});
    for (long i = 0; i < n; ++i) {
      const float x = static_cast<float>(i % 100) * 0.01f - 0.5f;
      sink += measure_mixer(m, {0.5f, x, -0.5f * x, 0.2f * x});
    }
  } else if (std::strcmp(mode, "mixer-saturated") == 0) {
    // Every call cuts roll/pitch and yaw: the mixer's worst case.
    Mixer m;
    m.configure({});
    for (long i = 0; i < n; ++i) {
      const float x = static_cast<float>(i % 100) * 0.01f + 0.5f;
      sink += measure_mixer(m, {0.9f, x, -0.8f * x, (i % 2 == 0 ? 1.0f : -1.0f) * x});
    }
  } else if (std::strcmp(mode, "canary") == 0) {
    const volatile float a = 2.0f;
    const volatile float b = 3.0f;
    for (long i = 0; i < n; ++i) sink += measure_canary(a, b);
  } else if (std::strncmp(mode, "madgwick", 8) == 0 || std::strncmp(mode, "inertial", 8) == 0) {
    const bool mag = mode[std::strlen(mode) - 1] == '9';
    MadgwickSettings ms;
    ms.use_magnetometer = mag;
    InertialLowPassSettings is;
    is.use_magnetometer = mag;
    Madgwick madgwick(ms);
    InertialLowPassAhrs inertial(is);
    AttitudeEstimator& e = mode[0] == 'm' ? static_cast<AttitudeEstimator&>(madgwick) : inertial;
    const std::vector<ImuSample> samples = imu_samples();
    for (long i = 0; i < n; ++i) {
      sink += measure_estimator(e, samples[static_cast<std::size_t>(i) % samples.size()]);
    }
  } else {
    std::fprintf(stderr, "error: unknown mode '%s'\n", mode);
    return 2;
  }
  std::printf("%s x%ld done (%g)\n", mode, n, static_cast<double>(sink));
  return 0;
}
