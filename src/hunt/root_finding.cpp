#include "hunt/root_finding.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace dynalist::hunt {

RootResult brent_zero(const std::function<double(double)>& f, double a, double b, double fa,
                      double fb, double xtol, int max_evaluations) {
  RootResult r;
  if (fa == 0) return {a, fa, 0, true};
  if (fb == 0) return {b, fb, 0, true};
  if ((fa > 0) == (fb > 0) || std::isnan(fa) || std::isnan(fb)) {
    throw std::invalid_argument("brent_zero: f(a) and f(b) do not bracket a zero");
  }
  const double eps = std::numeric_limits<double>::epsilon();
  double c = a, fc = fa, d = b - a, e = d;
  for (r.evaluations = 0; r.evaluations < max_evaluations;) {
    if ((fb > 0) == (fc > 0)) {  // keep the zero between b and c
      c = a;
      fc = fa;
      d = e = b - a;
    }
    if (std::abs(fc) < std::abs(fb)) {  // b is the best estimate so far
      a = b;
      b = c;
      c = a;
      fa = fb;
      fb = fc;
      fc = fa;
    }
    const double tol = 2 * eps * std::abs(b) + 0.5 * xtol;
    const double m = 0.5 * (c - b);
    if (std::abs(m) <= tol || fb == 0) {
      r.x = b;
      r.fx = fb;
      r.converged = true;
      return r;
    }
    if (std::abs(e) >= tol && std::abs(fa) > std::abs(fb)) {
      double p, q;
      const double s = fb / fa;
      if (a == c) {  // secant
        p = 2 * m * s;
        q = 1 - s;
      } else {  // inverse quadratic interpolation
        const double qa = fa / fc, rb = fb / fc;
        p = s * (2 * m * qa * (qa - rb) - (b - a) * (rb - 1));
        q = (qa - 1) * (rb - 1) * (s - 1);
      }
      if (p > 0) {
        q = -q;
      } else {
        p = -p;
      }
      if (2 * p < std::min(3 * m * q - std::abs(tol * q), std::abs(e * q))) {
        e = d;
        d = p / q;
      } else {
        d = m;
        e = m;
      }
    } else {  // bisection
      d = m;
      e = m;
    }
    a = b;
    fa = fb;
    b += std::abs(d) > tol ? d : (m > 0 ? tol : -tol);
    fb = f(b);
    ++r.evaluations;
  }
  r.x = b;
  r.fx = fb;
  r.converged = false;
  return r;
}

}  // namespace dynalist::hunt
