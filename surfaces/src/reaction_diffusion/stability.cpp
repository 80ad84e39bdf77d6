// Homogeneous steady states, their Jacobians and the Turing growth-rate curve.

#include "texgen/surfaces/reaction_diffusion/stability.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

namespace texgen::surfaces::rd {
namespace {

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", v);
  return buffer;
}

/// Finds a positive root of (f, g) = 0 by damped Newton from (a, b) with a numerical
/// Jacobian. Returns false when it does not converge to a finite positive state.
bool newton_steady_state(const Reaction& r, double& a, double& b) {
  for (int iteration = 0; iteration < 200; ++iteration) {
    double f = 0.0, g = 0.0;
    react(r, r.beta, a, b, f, g);
    if (std::abs(f) + std::abs(g) < 1e-14) return a > 0.0 && b > 0.0;
    const double ha = 1e-7 * std::max(1.0, std::abs(a)), hb = 1e-7 * std::max(1.0, std::abs(b));
    double fa1 = 0.0, ga1 = 0.0, fb1 = 0.0, gb1 = 0.0;
    react(r, r.beta, a + ha, b, fa1, ga1);
    react(r, r.beta, a, b + hb, fb1, gb1);
    const double j11 = (fa1 - f) / ha, j21 = (ga1 - g) / ha;
    const double j12 = (fb1 - f) / hb, j22 = (gb1 - g) / hb;
    const double det = j11 * j22 - j12 * j21;
    if (!std::isfinite(det) || det == 0.0) return false;
    double da = -(j22 * f - j12 * g) / det, db = -(-j21 * f + j11 * g) / det;
    double step = 1.0;
    while ((a + step * da <= 0.0 || b + step * db <= 0.0) && step > 1e-6) step *= 0.5;
    a += step * da;
    b += step * db;
    if (!std::isfinite(a) || !std::isfinite(b)) return false;
  }
  return false;
}

/// Largest real part of the eigenvalues of [[A, B], [C, D]].
double largest_real_eigenvalue(double A, double B, double C, double D) {
  const double half_trace = 0.5 * (A + D);
  const double disc = 0.25 * (A - D) * (A - D) + B * C;
  return disc >= 0.0 ? half_trace + std::sqrt(disc) : half_trace;
}

}  // namespace

double growth_rate(const Stability& s, const Reaction& r, double k2) {
  return largest_real_eigenvalue(s.fa - k2 * r.diffusion_a, s.fb, s.ga, s.gb - k2 * r.diffusion_b);
}

Stability analyse_stability(const Reaction& r) {
  Stability s;
  double a = 0.0, b = 0.0;
  bool found = false;
  switch (r.model) {
    case ReactionModel::turk:
      if (r.beta < 16.0) {
        b = 16.0 - r.beta;
        a = 16.0 / b;
        found = true;
      }
      break;
    case ReactionModel::meinhardt:
      a = 1.0 + r.sigma;
      b = a * a;
      found = newton_steady_state(r, a, b);
      break;
    case ReactionModel::gray_scott: {
      // a b = F + k and F(1 - a) = (F + k) b: F a² - F a + (F + k)² = 0, the low-a root.
      const double fk = r.feed + r.kill;
      const double disc = r.feed > 0.0 ? 1.0 - 4.0 * fk * fk / r.feed : -1.0;
      if (disc >= 0.0) {
        a = 0.5 * (1.0 - std::sqrt(disc));
        b = fk / a;
        found = a > 0.0;
      }
      break;
    }
  }
  if (!found) {
    s.failure = r.model == ReactionModel::gray_scott
                    ? "no homogeneous state besides (a, b) = (1, 0): F < 4(F + k)^2 = " +
                          number(4.0 * (r.feed + r.kill) * (r.feed + r.kill))
                    : "no homogeneous steady state with positive concentrations";
    return s;
  }
  s.has_steady_state = true;
  s.a = a;
  s.b = b;
  // Central-difference Jacobian: every model's terms are smooth polynomials or rationals.
  const double ha = 1e-6 * std::max(1.0, std::abs(a)), hb = 1e-6 * std::max(1.0, std::abs(b));
  double f1, g1, f2, g2;
  react(r, r.beta, a + ha, b, f1, g1);
  react(r, r.beta, a - ha, b, f2, g2);
  s.fa = (f1 - f2) / (2 * ha);
  s.ga = (g1 - g2) / (2 * ha);
  react(r, r.beta, a, b + hb, f1, g1);
  react(r, r.beta, a, b - hb, f2, g2);
  s.fb = (f1 - f2) / (2 * hb);
  s.gb = (g1 - g2) / (2 * hb);
  const double trace = s.fa + s.gb, det = s.fa * s.gb - s.fb * s.ga;
  s.stable_without_diffusion = trace < 0.0 && det > 0.0;
  const double cross = r.diffusion_b * s.fa + r.diffusion_a * s.gb;
  const double turing = cross * cross - 4.0 * r.diffusion_a * r.diffusion_b * det;
  if (!s.stable_without_diffusion) {
    s.failure = "the homogeneous state (" + number(a) + ", " + number(b) +
                ") is unstable without diffusion (trace " + number(trace) + ", det " + number(det) +
                "; Turing needs trace < 0 and det > 0)";
    return s;
  }
  if (cross <= 0.0 || turing <= 0.0) {
    s.failure = "no Turing instability: needs Db*fa + Da*gb > 0 (is " + number(cross) +
                ") and (Db*fa + Da*gb)^2 > 4*Da*Db*det (" + number(cross * cross) + " vs " +
                number(4.0 * r.diffusion_a * r.diffusion_b * det) + ")";
    return s;
  }
  // The unstable band of k² lies around k²_c = cross / (2 Da Db); scan it, then refine.
  const double center = cross / (2.0 * r.diffusion_a * r.diffusion_b);
  double best_k2 = center, best = growth_rate(s, r, center);
  const int samples = 4000;
  for (int i = 1; i <= samples; ++i) {
    const double k2 = 4.0 * center * i / samples;
    const double rate = growth_rate(s, r, k2);
    if (rate > best) best = rate, best_k2 = k2;
  }
  double lo = std::max(0.0, best_k2 - 4.0 * center / samples),
         hi = best_k2 + 4.0 * center / samples;
  for (int i = 0; i < 100; ++i) {  // golden section on the unimodal peak
    const double m1 = hi - 0.618033988749895 * (hi - lo), m2 = lo + 0.618033988749895 * (hi - lo);
    if (growth_rate(s, r, m1) < growth_rate(s, r, m2))
      lo = m1;
    else
      hi = m2;
  }
  best_k2 = 0.5 * (lo + hi);
  s.growth_rate = growth_rate(s, r, best_k2);
  s.turing_unstable = s.growth_rate > 0.0;
  s.wavenumber = std::sqrt(best_k2);
  s.wavelength = 2.0 * std::numbers::pi / s.wavenumber;
  if (!s.turing_unstable)
    s.failure = "no wavenumber grows (largest growth rate " + number(s.growth_rate) + ")";
  return s;
}

int dominant_sphere_degree(const Stability& s, const Reaction& r, double radius) {
  int best = 1;
  double best_rate = -1e300;
  const int max_degree = static_cast<int>(4.0 * s.wavenumber * radius) + 4;
  for (int l = 1; l <= max_degree; ++l) {
    const double rate = growth_rate(s, r, l * (l + 1.0) / (radius * radius));
    if (rate > best_rate) best_rate = rate, best = l;
  }
  return best;
}

nlohmann::json Stability::to_json() const {
  nlohmann::json j;
  j["steady_state"] = has_steady_state ? nlohmann::json{a, b} : nlohmann::json(nullptr);
  j["jacobian"] = {{fa, fb}, {ga, gb}};
  j["stable_without_diffusion"] = stable_without_diffusion;
  j["turing_unstable"] = turing_unstable;
  j["wavenumber"] = wavenumber;
  j["growth_rate"] = growth_rate;
  j["wavelength"] = wavelength;
  if (!failure.empty()) j["failure"] = failure;
  return j;
}

}  // namespace texgen::surfaces::rd
