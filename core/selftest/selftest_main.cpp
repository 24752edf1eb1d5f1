#include <cstdio>

#include "selftest.h"

int main() {
  const swiftlet::selftest::Result r = swiftlet::selftest::run();
  std::printf("control_hash=0x%08lx\n", static_cast<unsigned long>(r.control_hash));
  std::printf("closed_loop_hash=0x%08lx\n", static_cast<unsigned long>(r.closed_loop_hash));
  std::printf("estimator_loop_hash=0x%08lx\n", static_cast<unsigned long>(r.estimator_loop_hash));
  std::printf("selftest: %d checks, %d failures\n", r.checks, r.failures);
  return r.failures == 0 ? 0 : 1;
}
