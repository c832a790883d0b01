#pragma once
/// \file QualityStats.hh
/// Mesh quality summary as the evaluator reports it (evaluate.py: mean, numpy.std, min, max,
/// count < 0.2, count < 0). Sums replay numpy's summation order (pairwise, chunked), so the
/// numbers are deterministic and bit-identical to numpy's on the same values (std up to an
/// ulp if the compiler fuses d*d + r into an fma, e.g. -march=native with -ffp-contract=fast).
#include <hexcut/Quality/ScaledJacobian.hh>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

namespace hexcut {

struct QualityStats {
  std::size_t count = 0;
  double avg = 0, std = 0; ///< std: population standard deviation (numpy.std, ddof=0)
  double min = +std::numeric_limits<double>::infinity();
  double max = -std::numeric_limits<double>::infinity();
  std::size_t below_0_2 = 0; ///< value < 0.2
  std::size_t inverted = 0;  ///< value < 0
  /// value > 1e29: Verdict's answer for a hex with a zero-length edge (a collapsed, unusable
  /// hex, however high the number reads; it also lifts max and avg)
  std::size_t degenerate = 0;
};

namespace detail {

/// numpy's pairwise_sum (umath loops): 8-way unrolled blocks of <= 128, halves split on a
/// multiple of 8. Reproducing it exactly keeps our avg/std equal to the evaluator's bits.
template <class F>
inline double pairwise_sum(const double* _a, std::size_t _n, const F& _f) {
  if (_n < 8) {
    double res = 0.;
    for (std::size_t i = 0; i < _n; ++i) res += _f(_a[i]);
    return res;
  }
  if (_n <= 128) {
    double r[8];
    for (int j = 0; j < 8; ++j) r[j] = _f(_a[j]);
    std::size_t i = 8;
    for (; i < _n - (_n % 8); i += 8)
      for (int j = 0; j < 8; ++j) r[j] += _f(_a[i + j]);
    double res = ((r[0] + r[1]) + (r[2] + r[3])) + ((r[4] + r[5]) + (r[6] + r[7]));
    for (; i < _n; ++i) res += _f(_a[i]);
    return res;
  }
  std::size_t n2 = _n / 2;
  n2 -= n2 % 8;
  return pairwise_sum(_a, n2, _f) + pairwise_sum(_a + n2, _n - n2, _f);
}

/// numpy's add.reduce feeds the pairwise kernel in buffer-sized chunks (8192) and adds the
/// chunk sums left to right, starting from 0.
template <class F>
inline double numpy_sum(const double* _a, std::size_t _n, const F& _f) {
  constexpr std::size_t chunk = 8192;
  double res = 0.;
  for (std::size_t i = 0; i < _n; i += chunk) res += pairwise_sum(_a + i, std::min(chunk, _n - i), _f);
  return res;
}

inline void json_number(std::string& _s, double _v) {
  if (!std::isfinite(_v)) { // JSON has no inf/nan; an empty set's min/max land here
    _s += "null";
    return;
  }
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.17g", _v);
  _s += buf;
}

} // namespace detail

inline QualityStats quality_stats_from_values(const std::vector<double>& _values) {
  QualityStats s;
  s.count = _values.size();
  if (_values.empty()) return s;
  const double* a = _values.data();
  const double n = double(s.count);
  s.avg = detail::numpy_sum(a, s.count, [](double x) { return x; }) / n;
  const double mean = s.avg;
  s.std = std::sqrt(detail::numpy_sum(a, s.count, [mean](double x) {
                      const double d = x - mean;
                      return d * d;
                    }) / n);
  for (double v : _values) {
    if (v < s.min) s.min = v;
    if (v > s.max) s.max = v;
    if (v < 0.2) ++s.below_0_2;
    if (v < 0.0) ++s.inverted;
    if (ScaledJacobian::is_degenerate(v)) ++s.degenerate;
  }
  return s;
}

/// Each element of _hexes_points gives 8 points (anything Metric::evaluate accepts).
template <class Metric = ScaledJacobian, class Range>
QualityStats quality_stats(const Range& _hexes_points) {
  std::vector<double> values;
  for (const auto& h : _hexes_points) values.push_back(Metric::evaluate(h));
  return quality_stats_from_values(values);
}

/// numpy.histogram(values, bins, range=(lo, hi)): equal-width bins, the last one closed on
/// the right, values outside [lo, hi] (and NaN) not counted.
inline std::vector<std::size_t> histogram(const std::vector<double>& _values, std::size_t _bins = 10,
                                          double _lo = -1.0, double _hi = 1.0) {
  std::vector<std::size_t> h(_bins, 0);
  if (_bins == 0 || !(_hi > _lo)) return h;
  const double step = (_hi - _lo) / double(_bins);
  // edges as numpy.linspace makes them; the volatile keeps -ffp-contract from fusing
  // lo + i*step into an fma, which would move an edge by an ulp and a value across it
  std::vector<double> edge(_bins + 1);
  for (std::size_t i = 0; i < _bins; ++i) {
    volatile double off = double(i) * step;
    edge[i] = _lo + off;
  }
  edge[_bins] = _hi;
  for (double v : _values) {
    if (!(v >= _lo && v <= _hi)) continue;
    std::size_t i = v == _hi ? _bins - 1 : std::size_t((v - _lo) / step);
    if (i >= _bins) i = _bins - 1;
    // the division may round across an edge: settle against the edges themselves
    if (i > 0 && v < edge[i]) --i;
    else if (i + 1 < _bins && v >= edge[i + 1]) ++i;
    ++h[i];
  }
  return h;
}

/// {"avg":..,"std":..,"min":..,"max":..,"below_0_2":..,"inverted":..,"degenerate":..,"count":..}, reals with
/// 17 significant digits (round-trip exact); non-finite reals (empty input) as null.
inline std::string to_json(const QualityStats& _s) {
  std::string j = "{\"avg\":";
  detail::json_number(j, _s.avg);
  j += ",\"std\":";
  detail::json_number(j, _s.std);
  j += ",\"min\":";
  detail::json_number(j, _s.min);
  j += ",\"max\":";
  detail::json_number(j, _s.max);
  j += ",\"below_0_2\":" + std::to_string(_s.below_0_2);
  j += ",\"inverted\":" + std::to_string(_s.inverted);
  j += ",\"degenerate\":" + std::to_string(_s.degenerate);
  j += ",\"count\":" + std::to_string(_s.count) + "}";
  return j;
}

} // namespace hexcut
