// Google Benchmark harness for the flight core's per-tick costs on the host. For counts that
// repeat exactly on a noisy machine, see scripts/count-instructions.sh (callgrind).
#include <benchmark/benchmark.h>

#include "swiftlet/estimation/inertial_lowpass_ahrs.h"
#include "swiftlet/estimation/madgwick.h"
#include "workloads.h"

namespace swiftlet::bench {
namespace {

void BM_ControlStep(benchmark::State& state) {
  ControlStepWorkload w(state.range(0) != 0, state.range(1) != 0);
  if (!w.armed()) state.SkipWithError("workload failed to arm");
  for (auto _ : state) benchmark::DoNotOptimize(w.step());
}
BENCHMARK(BM_ControlStep)
    ->Args({0, 1})
    ->Args({1, 1})
    ->Args({0, 0})
    ->ArgNames({"fixed_point", "real_estimator"});

template <typename Filter, bool kMag>
void BM_Estimator(benchmark::State& state) {
  typename std::conditional_t<std::is_same_v<Filter, Madgwick>, MadgwickSettings,
                              InertialLowPassSettings>
      s;
  s.use_magnetometer = kMag;
  Filter f(s);
  const std::vector<ImuSample> samples = imu_samples();
  std::size_t i = 0;
  for (auto _ : state) {
    f.update(samples[i], 0.0025f);
    benchmark::DoNotOptimize(f.attitude());
    i = i + 1 == samples.size() ? 0 : i + 1;
  }
}
BENCHMARK(BM_Estimator<Madgwick, false>)->Name("BM_Estimator/madgwick_6axis");
BENCHMARK(BM_Estimator<Madgwick, true>)->Name("BM_Estimator/madgwick_9axis");
BENCHMARK(BM_Estimator<InertialLowPassAhrs, false>)->Name("BM_Estimator/inertial_6axis");
BENCHMARK(BM_Estimator<InertialLowPassAhrs, true>)->Name("BM_Estimator/inertial_9axis");

template <typename T>
void BM_HybridPid(benchmark::State& state) {
  Pid<T> pid;
  pid.configure(default_hybrid_roll());
  const std::vector<PidInput<float>> inputs = pid_inputs();
  std::vector<PidInput<T>> typed;
  if constexpr (std::is_same_v<T, float>) {
    typed = inputs;
  } else {
    typed = to_fixed(inputs);
  }
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(pid.update(typed[i]));
    i = i + 1 == typed.size() ? 0 : i + 1;
  }
}
BENCHMARK(BM_HybridPid<float>)->Name("BM_HybridPid/float");
BENCHMARK(BM_HybridPid<Q16>)->Name("BM_HybridPid/fixed_q16");

void BM_Mixer(benchmark::State& state) {
  Mixer m;
  m.configure({});
  float x = 0.0f;
  for (auto _ : state) {
    x = x > 0.5f ? -0.5f : x + 0.01f;
    benchmark::DoNotOptimize(m.mix({0.5f, x, -x * 0.5f, x * 0.2f}));
  }
}
BENCHMARK(BM_Mixer);

}  // namespace
}  // namespace swiftlet::bench
