// S(e) = min(1, max(0, 10 / ((|e - c| |e + c| sigma) + 1) * 5)), hand-computed:
//   roll  (c = 3, sigma = 0.2):   e = 20: X = 17*23*0.2 = 78.2,  S = 50/79.2  = 0.631313
//                                 e = 30: X = 27*33*0.2 = 178.2, S = 50/179.2 = 0.279018
//                                 e = 0, 3, 10: X + 1 = 2.8, 1, 19.2 <= 50 -> S = 1
//   pitch (c = 5, sigma = 0.067): e = 30: X = 25*35*0.067 = 58.625, S = 50/59.625 = 0.838574
//                                 e = 0, 3, 10, 20: X + 1 = 2.675, 2.072, 6.025, 26.125 -> S = 1
#include "swiftlet/control/selective_derivative.h"

#include <gtest/gtest.h>

namespace swiftlet {
namespace {

SelectiveDerivativeSettings roll_paper() { return {true, 3.0f, 0.2f, 10.0f, 5.0f}; }
SelectiveDerivativeSettings pitch_paper() { return {true, 5.0f, 0.067f, 10.0f, 5.0f}; }

struct Case {
  float error;
  float expected;
};

template <typename T>
void expect_cases(const SelectiveDerivativeSettings& s, std::initializer_list<Case> cases,
                  float tol) {
  SelectiveDerivative<T> sd;
  sd.configure(s);
  for (const Case& c : cases) {
    EXPECT_NEAR(to_float(sd.factor(T(c.error))), c.expected, tol) << "e = " << c.error;
    EXPECT_NEAR(to_float(sd.factor(T(-c.error))), c.expected, tol) << "e = " << -c.error;
  }
}

TEST(SelectiveDerivative, RollPaperValues) {
  expect_cases<float>(roll_paper(), {{0, 1}, {3, 1}, {10, 1}, {20, 0.631313f}, {30, 0.279018f}},
                      1e-5f);
}

TEST(SelectiveDerivative, PitchPaperValues) {
  expect_cases<float>(pitch_paper(), {{0, 1}, {3, 1}, {10, 1}, {20, 1}, {30, 0.838574f}}, 1e-5f);
}

TEST(SelectiveDerivative, FixedPointAgrees) {
  // Q15.16: X quantises sigma and the products; 5e-4 bounds the resulting S error.
  expect_cases<Q16>(roll_paper(), {{0, 1}, {3, 1}, {10, 1}, {20, 0.631313f}, {30, 0.279018f}},
                    5e-4f);
  expect_cases<Q16>(pitch_paper(), {{0, 1}, {20, 1}, {30, 0.838574f}}, 5e-4f);
}

TEST(SelectiveDerivative, ConstantsAreParameters) {
  // numerator 10, gain 0.5 (k = 5): roll e = 0 -> 5/2.8 clips to 1; e = 10 -> 5/19.2 = 0.260417;
  // e = 3 -> 5/1 clips to 1; e = 20 -> 5/79.2 = 0.063131.
  expect_cases<float>({true, 3.0f, 0.2f, 10.0f, 0.5f},
                      {{0, 1}, {3, 1}, {10, 0.260417f}, {20, 0.063131f}}, 1e-5f);
  // A negative product clips to 0 (the max(0, .) of the formula).
  expect_cases<float>({true, 3.0f, 0.2f, -10.0f, 5.0f}, {{0, 0}, {10, 0}}, 0.0f);
}

TEST(SelectiveDerivative, DisabledIsOne) {
  SelectiveDerivativeSettings s = roll_paper();
  s.enabled = false;  // yaw default, classical PID
  expect_cases<float>(s, {{0, 1}, {30, 1}, {1000, 1}}, 0.0f);
}

TEST(SelectiveDerivative, NeverLeavesUnitInterval) {
  SelectiveDerivative<float> sd;
  sd.configure(roll_paper());
  for (float e = -720; e <= 720; e += 0.25f) {
    const float s = sd.factor(e);
    EXPECT_GE(s, 0.0f);
    EXPECT_LE(s, 1.0f);
  }
}

}  // namespace
}  // namespace swiftlet
