#include "learning/interpolation_knots.h"

#include "learning/regressor.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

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

void CheckKnots(const std::vector<double>& knots, const std::string& field) {
  if (knots.empty()) throw std::invalid_argument(field + " is empty");
  for (std::size_t i = 0; i < knots.size(); ++i) {
    if (!std::isfinite(knots[i]) || std::abs(knots[i]) > kMaxModelValue) {
      throw std::invalid_argument(field + "[" + std::to_string(i) +
                                  "] is not a finite number within +-1e9");
    }
    if (i > 0 && !(knots[i] > knots[i - 1])) {
      throw std::invalid_argument(field + "[" + std::to_string(i) +
                                  "] = " + std::to_string(knots[i]) + " does not follow " +
                                  std::to_string(knots[i - 1]) +
                                  ": knots must increase strictly (sorted, no duplicates)");
    }
  }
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
