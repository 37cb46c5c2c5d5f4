#include "results/decay_fit.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace shaker::report {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kGrid = 400;  // log-spaced decay lengths between the span / 1000 and 100 spans

struct Linear {
  double c = kNaN, b = kNaN, chi2 = kInf;
};

// For a fixed decay length the model is linear in (c, b): weighted least squares.
Linear fit_linear(const std::vector<double>& f, const std::vector<double>& y, const std::vector<double>& w) {
  double s = 0, sf = 0, sff = 0, sy = 0, sfy = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    s += w[i];
    sf += w[i] * f[i];
    sff += w[i] * f[i] * f[i];
    sy += w[i] * y[i];
    sfy += w[i] * f[i] * y[i];
  }
  const double det = s * sff - sf * sf;
  if (!(det > 1e-12 * s * sff)) return {};  // the basis is flat over the points: no decay to fit
  Linear r;
  r.c = (sff * sy - sf * sfy) / det;
  r.b = (s * sfy - sf * sy) / det;
  r.chi2 = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    const double e = y[i] - r.c - r.b * f[i];
    r.chi2 += w[i] * e * e;
  }
  return r;
}

struct Model {
  double tau = kNaN, c = kNaN, b = kNaN, chi2 = kInf;
  bool interior = false;  ///< the best decay length lies inside the searched range
};

class Fitter {
 public:
  Fitter(std::vector<double> x, std::vector<double> w) : x_(std::move(x)), w_(std::move(w)) {
    const double span = *std::max_element(x_.begin(), x_.end()) - *std::min_element(x_.begin(), x_.end());
    lo_ = std::log(span / 1000), hi_ = std::log(span * 100);
    basis_.resize(kGrid);
    for (int k = 0; k < kGrid; ++k) basis_[static_cast<std::size_t>(k)] = basis(tau_at(k));
  }

  Model fit(const std::vector<double>& y) const {
    int best = -1;
    Linear lb;
    for (int k = 0; k < kGrid; ++k) {
      const Linear l = fit_linear(basis_[static_cast<std::size_t>(k)], y, w_);
      if (l.chi2 < lb.chi2) lb = l, best = k;
    }
    if (best < 0) return {};
    // Golden-section refinement of log(tau) between the grid neighbours of the best node.
    double a = std::log(tau_at(std::max(best - 1, 0))), d = std::log(tau_at(std::min(best + 1, kGrid - 1)));
    const double g = 0.5 * (std::sqrt(5.0) - 1);
    auto chi2 = [&](double lt) { return fit_linear(basis(std::exp(lt)), y, w_).chi2; };
    double b1 = d - g * (d - a), b2 = a + g * (d - a), f1 = chi2(b1), f2 = chi2(b2);
    for (int it = 0; it < 40; ++it) {
      if (f1 < f2) {
        d = b2, b2 = b1, f2 = f1, b1 = d - g * (d - a), f1 = chi2(b1);
      } else {
        a = b1, b1 = b2, f1 = f2, b2 = a + g * (d - a), f2 = chi2(b2);
      }
    }
    Model m;
    m.tau = std::exp(0.5 * (a + d));
    const Linear l = fit_linear(basis(m.tau), y, w_);
    if (l.chi2 <= lb.chi2) {
      m.c = l.c, m.b = l.b, m.chi2 = l.chi2;
    } else {
      m.tau = tau_at(best), m.c = lb.c, m.b = lb.b, m.chi2 = lb.chi2;
    }
    m.interior = best > 0 && best < kGrid - 1;
    return m;
  }

  double predict(const Model& m, double x) const { return m.c + m.b * std::exp(-x / m.tau); }

 private:
  double tau_at(int k) const { return std::exp(lo_ + (hi_ - lo_) * k / (kGrid - 1)); }
  std::vector<double> basis(double tau) const {
    std::vector<double> f(x_.size());
    for (std::size_t i = 0; i < x_.size(); ++i) f[i] = std::exp(-x_[i] / tau);
    return f;
  }
  std::vector<double> x_, w_;
  double lo_ = 0, hi_ = 0;
  std::vector<std::vector<double>> basis_;
};

// Where c + b exp(-x / tau) equals `level` within [0, x_max]; NaN where it does not (a crossing
// beyond the largest x fitted is the model's extrapolation, not the data's).
double crossing(const Model& m, double level, double x_max) {
  const double ratio = (level - m.c) / m.b;
  if (!(ratio > 0 && ratio <= 1)) return kNaN;
  const double x = -m.tau * std::log(ratio);
  return x <= x_max ? x : kNaN;
}

// A normal variate from the fully specified mt19937_64 (Box-Muller), so that the intervals do not
// depend on the standard library's distributions.
class Normal {
 public:
  explicit Normal(std::uint64_t seed) : rng_(seed) {}
  double operator()() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u1 = (static_cast<double>(rng_() >> 11) + 1) * 0x1.0p-53;  // (0, 1]
    const double u2 = static_cast<double>(rng_() >> 11) * 0x1.0p-53;
    const double r = std::sqrt(-2 * std::log(u1)), t = 2 * M_PI * u2;
    spare_ = r * std::sin(t), has_spare_ = true;
    return r * std::cos(t);
  }

 private:
  std::mt19937_64 rng_;
  double spare_ = 0;
  bool has_spare_ = false;
};

// 95 % percentile interval; undefined (NaN) samples count as +inf: a crossing beyond the data.
void percentiles(std::vector<double> v, FittedNumber& out) {
  for (double& s : v)
    if (!(s == s)) s = kInf;
  std::sort(v.begin(), v.end());
  auto at = [&](double q) { return v[static_cast<std::size_t>(std::lround(q * static_cast<double>(v.size() - 1)))]; };
  out.lo = at(0.025), out.hi = at(0.975);
}

}  // namespace

DecayFitPoint decay_fit_point(double x, const Combined& y) {
  return {x, y.value, y.has_interval() ? y.half() / 1.96 : kNaN};
}

DecayFit fit_decay(const std::vector<DecayFitPoint>& points, const DecayFitOptions& options) {
  DecayFit out;
  std::vector<double> x, y, sigma, w;
  for (const DecayFitPoint& p : points)
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.sigma) && p.sigma > 0) {
      x.push_back(p.x), y.push_back(p.y), sigma.push_back(p.sigma), w.push_back(1 / (p.sigma * p.sigma));
    }
  out.points = static_cast<int>(x.size());
  if (out.points < 4) return out;
  out.x_min = *std::min_element(x.begin(), x.end()), out.x_max = *std::max_element(x.begin(), x.end());
  if (!(out.x_max > out.x_min)) return out;
  const Fitter fitter(x, w);
  const Model m = fitter.fit(y);
  if (!m.interior) return out;
  out.ok = true;
  out.chi2_per_dof = m.chi2 / (out.points - 3);
  out.error_scale = std::max(1.0, std::sqrt(out.chi2_per_dof));
  auto fill = [&](const Model& mm, double& y0, double& tau, double& c, double& level, double& zero) {
    y0 = mm.c + mm.b, tau = mm.tau, c = mm.c;
    level = crossing(mm, options.level_fraction * y0, out.x_max), zero = crossing(mm, 0.0, out.x_max);
  };
  fill(m, out.y0.value, out.tau.value, out.asymptote.value, out.level_crossing.value, out.zero_crossing.value);

  // Parametric bootstrap: the fitted curve plus each point's error (scaled up when the scatter
  // exceeds the stated errors), refitted.
  Normal normal(options.seed);
  const int n = std::max(options.resamples, 40);
  std::vector<double> y0s, taus, cs, levels, zeros;
  std::vector<double> ys(x.size());
  for (int r = 0; r < n; ++r) {
    for (std::size_t i = 0; i < x.size(); ++i) ys[i] = fitter.predict(m, x[i]) + out.error_scale * sigma[i] * normal();
    const Model mr = fitter.fit(ys);
    if (!(mr.chi2 < kInf)) continue;
    double a, b, c, d, e;
    fill(mr, a, b, c, d, e);
    y0s.push_back(a), taus.push_back(b), cs.push_back(c), levels.push_back(d), zeros.push_back(e);
  }
  out.resamples = static_cast<int>(y0s.size());
  if (out.resamples < 40) {
    out.ok = false;
    return out;
  }
  percentiles(y0s, out.y0);
  percentiles(taus, out.tau);
  percentiles(cs, out.asymptote);
  percentiles(levels, out.level_crossing);
  percentiles(zeros, out.zero_crossing);
  return out;
}

}  // namespace shaker::report
