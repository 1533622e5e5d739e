#include "learning/interpolation_knots.h"

#include <algorithm>
#include <cmath>

namespace marlo::learning {

std::vector<double> DistinctKnots(std::vector<double> values, double tolerance) {
  std::sort(values.begin(), values.end());
  std::vector<double> knots;
  for (double v : values) {
    if (knots.empty() || v - knots.back() > tolerance) knots.push_back(v);
  }
  return knots;
}

int FindKnot(const std::vector<double>& knots, double value, double tolerance) {
  for (int i = 0; i < static_cast<int>(knots.size()); ++i) {
    if (std::abs(knots[i] - value) <= tolerance) return i;
  }
  return -1;
}

Bracket FindBracket(const std::vector<double>& knots, double x) {
  const int n = static_cast<int>(knots.size());
  if (n < 2 || x <= knots.front()) return {0, 0.0};
  if (x >= knots.back()) return {n - 2, 1.0};
  const int upper =
      static_cast<int>(std::upper_bound(knots.begin(), knots.end(), x) - knots.begin());
  const int lower = upper - 1;
  return {lower, (x - knots[lower]) / (knots[upper] - knots[lower])};
}

}  // namespace marlo::learning
