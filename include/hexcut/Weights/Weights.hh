#pragma once
/// \file Weights.hh
/// The paper's two weights as policies with one spelling, so the core reads `w.lambda()` and
/// `w.a()` whatever kind it holds:
///  - lambda: weight of |N Np| (distance of a path node to the curve) in the A* heuristic;
///  - a: base of the distance penalty a^(-dis) in the advancing-front face score.
namespace hexcut {

/// The paper's values, fixed at compile time.
struct DefaultWeights {
  static constexpr double lambda_v = 3.0;
  static constexpr double a_v = 3.0;
  static constexpr double lambda() { return lambda_v; }
  static constexpr double a() { return a_v; }
};

/// Other compile-time weights: FixedWeightsT<5, 2> is lambda = 5, a = 2; FixedWeightsT<15, 25, 10>
/// is lambda = 1.5, a = 2.5 (C++17 has no double template parameters).
template <int LambdaNum, int ANum, int Den = 1>
struct FixedWeightsT {
  static_assert(Den > 0, "FixedWeightsT: denominator must be positive");
  static constexpr double lambda_v = double(LambdaNum) / Den;
  static constexpr double a_v = double(ANum) / Den;
  static constexpr double lambda() { return lambda_v; }
  static constexpr double a() { return a_v; }
};

/// Weights chosen at run time (the command line's --lambda and --a).
struct RuntimeWeights {
  double lambda_v = 3.0;
  double a_v = 3.0;
  double lambda() const { return lambda_v; }
  double a() const { return a_v; }
};

} // namespace hexcut
