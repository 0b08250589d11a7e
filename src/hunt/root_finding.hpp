// Bracketed root finding (Brent's method: inverse quadratic interpolation and secant steps,
// falling back to bisection, so it never leaves the bracket and converges at least as fast
// as bisection).
#pragma once

#include <functional>

namespace dynalist::hunt {

struct RootResult {
  double x = 0;
  double fx = 0;
  int evaluations = 0;
  bool converged = false;
};

// A zero of f in [a, b] given fa = f(a), fb = f(b) of opposite signs (or one of them 0), to
// an interval of width <= xtol. Throws std::invalid_argument if the signs do not bracket.
RootResult brent_zero(const std::function<double(double)>& f, double a, double b, double fa,
                      double fb, double xtol, int max_evaluations = 200);

}  // namespace dynalist::hunt
