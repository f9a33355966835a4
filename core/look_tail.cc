// The tail of the look model's Beta marginal (core/look_tail.h).
#include "core/look_tail.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/error.h"

namespace actsee::core {
namespace {

std::string Six(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", x);
  return text;
}

}  // namespace

namespace {

// The continued fraction of the regularised incomplete beta function
// I_x(a, b) = x^a (1 - x)^b / (a B(a, b)) * BetaFraction(a, b, x), by the
// modified Lentz method; it converges fast for x < (a + 1) / (a + b + 2).
double BetaFraction(double a, double b, double x) {
  constexpr double kTiny = 1e-300;
  constexpr double kEpsilon = 1e-16;
  const double qab = a + b, qap = a + 1.0, qam = a - 1.0;
  double c = 1.0;
  double d = 1.0 - qab * x / qap;
  if (std::abs(d) < kTiny) d = kTiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= 100000; ++m) {
    const double m2 = 2.0 * m;
    double aa = m * (b - m) * x / ((qam + m2) * (a + m2));
    d = 1.0 + aa * d;
    if (std::abs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::abs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    h *= d * c;
    aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2));
    d = 1.0 + aa * d;
    if (std::abs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::abs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double step = d * c;
    h *= step;
    if (std::abs(step - 1.0) < kEpsilon) return h;
  }
  ACTSEE_DEMAND(false, "BetaTail: the continued fraction did not converge");
  return h;
}

}  // namespace

double BetaTail(double alpha, double beta, double t) {
  if (!(std::isfinite(alpha) && alpha >= 0.0 && std::isfinite(beta) && beta >= 0.0)) {
    throw InputError("BetaTail: expected finite alpha, beta >= 0, got " + Six(alpha) + ", " +
                     Six(beta));
  }
  if (!(t >= 0.0 && t <= 1.0)) throw InputError("BetaTail: t = " + Six(t) + ", expected [0, 1]");
  if (alpha == 0.0 && beta == 0.0) throw InputError("BetaTail: alpha and beta both 0");
  if (alpha == 0.0 || t >= 1.0) return 0.0;
  if (beta == 0.0 || t <= 0.0) return 1.0;
  // x^alpha (1 - x)^beta / B(alpha, beta) at x = t.
  const double front = std::exp(std::lgamma(alpha + beta) - std::lgamma(alpha) - std::lgamma(beta) +
                                alpha * std::log(t) + beta * std::log1p(-t));
  // P(X > t) = 1 - I_t(alpha, beta) = I_{1-t}(beta, alpha): whichever
  // fraction converges.
  if (t < (alpha + 1.0) / (alpha + beta + 2.0)) {
    return std::clamp(1.0 - front * BetaFraction(alpha, beta, t) / alpha, 0.0, 1.0);
  }
  return std::clamp(front * BetaFraction(beta, alpha, 1.0 - t) / beta, 0.0, 1.0);
}

double LookModelFarShare(double a, double p_u, double t) {
  const double p = std::clamp(p_u, 0.0, 1.0);
  if (a == 0.0) return t < 1.0 ? p : 0.0;  // one-hot x: x[u] = 1 with probability p_u
  if (p <= 0.0) return 0.0;
  if (p >= 1.0) return t < 1.0 ? 1.0 : 0.0;
  return BetaTail(a * p, a * (1.0 - p), t);
}

}  // namespace actsee::core
