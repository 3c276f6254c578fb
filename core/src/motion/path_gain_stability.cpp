#include "redlab/motion/path_gain_stability.h"

#include <cmath>

#include "redlab/text/number_format.h"

namespace redlab {

double rungeKutta4StabilityBound() {
  // p(x) = x^3 - 4 x^2 + 12 x - 24 is increasing (p' = 3 x^2 - 8 x + 12 > 0) with one real
  // root between 2 and 3 (p(2) = -8, p(3) = 3), so Newton's method from 3 converges to it.
  static const double bound = [] {
    double x = 3.0;
    for (int i = 0; i < 50; ++i) {
      const double p = ((x - 4.0) * x + 12.0) * x - 24.0;
      const double slope = (3.0 * x - 8.0) * x + 12.0;
      const double next = x - p / slope;
      if (next == x)
        break;
      x = next;
    }
    return x;
  }();
  return bound;
}

double pathGainStabilityBound(Integrator integrator) {
  return integrator == Integrator::Euler ? 2.0 : rungeKutta4StabilityBound();
}

double pathGainStep(const TrajectoryPlan& plan) {
  return plan.pathGain * plan.period / plan.intervals;
}

std::string pathGainProblem(const TrajectoryPlan& plan) {
  if (plan.path.type == PathType::Line || plan.intervals <= 0)
    return {};
  const double step = pathGainStep(plan);
  const double bound = pathGainStabilityBound(plan.integrator);
  // A NaN step is not "stable" either; !(step < bound) refuses it too.
  if (step < bound)
    return {};
  return "K_p\u00b7\u0394t = " + formatNumber(step) + " \u2265 " + formatNumber(bound) +
         "; lower path_gain or raise N";
}

}  // namespace redlab
