// The mode order (segment 1) and the print order (segment 3) of METHOD.md.
#include "numeric/root_order.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numeric>

namespace dynalist::numeric {

namespace {

// Negative imaginary part first, then real, then imaginary ascending.
bool within_modulus_before(cdouble a, cdouble b) {
  const bool an = a.imag() < 0.0, bn = b.imag() < 0.0;
  if (an != bn) return an;
  if (a.real() != b.real()) return a.real() < b.real();
  return a.imag() < b.imag();
}

std::vector<int> identity(std::size_t n) {
  std::vector<int> p(n);
  std::iota(p.begin(), p.end(), 0);
  return p;
}

}  // namespace

double formatted_modulus_key(cdouble z) {
  const double m = std::abs(z);
  if (!std::isfinite(m) || m == 0.0) return m;
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.9e", m);
  return std::strtod(buf, nullptr);
}

// The same number without formatting (the sweep orders its twin trucks' near-double roots at
// every speed, and a snprintf and strtod per root were a few per cent of it). The key is the
// real number K 10^(e-9), K the ten-digit integer nearest m 10^(9-e); strtod returns the double
// nearest that number, and so does one multiplication or division of the exact K by the exact
// power of ten (10^p is exact up to p = 22). K is read off q, m 10^(9-e) rounded once: since
// K + 1/2 is a double (q < 2^34) and rounding is monotone, q lies on the same side of every
// half as the exact product, or on it. Only q exactly on a half leaves the side (and a decimal
// tie's even rule) open; there, and outside the powers' exact range, the formatted key decides.
double modulus_key(cdouble z) {
  const double m = std::abs(z);
  if (!std::isfinite(m) || m == 0.0) return m;
  static constexpr double power[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                       1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                       1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
  int e = static_cast<int>(std::floor(std::log10(m)));
  auto scaled = [&](int ex) {  // m 10^(9 - ex), one rounding
    const int p = 9 - ex;
    return p >= 0 ? m * power[p] : m / power[-p];
  };
  if (e < -13 || e > 31) return formatted_modulus_key(z);
  double q = scaled(e);
  if (q < 1e9 && e > -13) q = scaled(--e);
  if (q >= 1e10 && e < 31) q = scaled(++e);
  const double k = std::nearbyint(q);
  if (!(q >= 1e9 && q < 1e10) || q - std::trunc(q) == 0.5) {
    return formatted_modulus_key(z);
  }
  const int p = e - 9;
  return p >= 0 ? k * power[p] : k / power[-p];
}

std::vector<int> mode_order(const std::vector<cdouble>& roots) {
  std::vector<int> p = identity(roots.size());
  // Each modulus once (a hypot), not per comparison: the same numbers, so the same order.
  std::vector<double> moduli(roots.size());
  for (std::size_t i = 0; i < roots.size(); ++i) moduli[i] = std::abs(roots[i]);
  auto mod = [&](int i) { return moduli[static_cast<std::size_t>(i)]; };
  std::stable_sort(p.begin(), p.end(), [&](int a, int b) { return mod(a) < mod(b); });
  // Runs of equal modulus (relative 1e-10 to the run's first member), then sort each run.
  constexpr double tol = 1e-10;
  std::size_t start = 0;
  while (start < p.size()) {
    std::size_t end = start + 1;
    const double m0 = mod(p[start]);
    while (end < p.size() && mod(p[end]) - m0 <= tol * m0) ++end;
    std::sort(p.begin() + static_cast<std::ptrdiff_t>(start),
              p.begin() + static_cast<std::ptrdiff_t>(end), [&](int a, int b) {
                return within_modulus_before(roots[static_cast<std::size_t>(a)],
                                             roots[static_cast<std::size_t>(b)]);
              });
    start = end;
  }
  return p;
}

// Keys are only formatted where two moduli are close enough to round to the same ten
// digits: the rounding is monotone, so moduli further apart than its relative spacing (1e-9,
// at most) are already in key order. Sorting by modulus first and then each run of close
// moduli by key gives the order a sort by key alone would, at a few snprintf calls instead of
// one per root (the sweep orders its roots at every speed).
std::vector<int> print_order(const std::vector<cdouble>& roots) {
  const std::size_t n = roots.size();
  std::vector<int> p = identity(n);
  std::vector<double> mod(n), key(n);
  // The moduli only sort and find the runs of close ones; within a run the keys (exact) decide.
  // A square root of the squared modulus is within an ulp of the hypot, and a run boundary is
  // a relative 4e-9 apart, where two keys are already in the moduli's order: the same result
  // as hypots, without one per root (the sweep orders its roots at every speed). Squares that
  // could underflow or overflow take the hypot.
  for (std::size_t i = 0; i < n; ++i) {
    const double n2 = std::norm(roots[i]);
    mod[i] = n2 > 1e-290 && n2 < 1e290 ? std::sqrt(n2) : std::abs(roots[i]);
  }
  // Sorts [first, last) by key, formatting each member's key once.
  auto sort_by_key = [&](std::vector<int>::iterator first, std::vector<int>::iterator last) {
    for (auto it = first; it != last; ++it) {
      key[static_cast<std::size_t>(*it)] = modulus_key(roots[static_cast<std::size_t>(*it)]);
    }
    std::sort(first, last, [&](int a, int b) {
      const auto ua = static_cast<std::size_t>(a), ub = static_cast<std::size_t>(b);
      if (key[ua] != key[ub]) return key[ua] > key[ub];
      return within_modulus_before(roots[ua], roots[ub]);
    });
  };
  bool finite = true;
  for (const double m : mod) finite = finite && std::isfinite(m);
  if (!finite) {  // NaN has no place in a sort by modulus: every key, as formatted
    sort_by_key(p.begin(), p.end());
    return p;
  }
  std::sort(p.begin(), p.end(), [&](int a, int b) {
    return mod[static_cast<std::size_t>(a)] > mod[static_cast<std::size_t>(b)];
  });
  constexpr double close = 4e-9;  // four times the keys' largest relative spacing
  std::size_t start = 0;
  while (start < n) {
    std::size_t end = start + 1;
    while (end < n &&
           mod[static_cast<std::size_t>(p[end - 1])] - mod[static_cast<std::size_t>(p[end])] <=
               close * mod[static_cast<std::size_t>(p[end - 1])]) {
      ++end;
    }
    if (end - start > 1) {
      sort_by_key(p.begin() + static_cast<std::ptrdiff_t>(start),
                  p.begin() + static_cast<std::ptrdiff_t>(end));
    }
    start = end;
  }
  return p;
}

void sort_print_order(std::vector<cdouble>& roots) {
  const std::vector<int> p = print_order(roots);
  std::vector<cdouble> sorted;
  sorted.reserve(roots.size());
  for (int i : p) sorted.push_back(roots[static_cast<std::size_t>(i)]);
  roots.swap(sorted);
}

}  // namespace dynalist::numeric
