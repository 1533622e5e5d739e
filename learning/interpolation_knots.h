#pragma once
// Shared helpers of the interpolators: distinct sorted knots of a feature
// and the bracketing interval of a query.

#include <string>
#include <vector>

namespace marlo::learning {

// Sorted distinct values; values closer than `tolerance` are one knot.
std::vector<double> DistinctKnots(std::vector<double> values, double tolerance = 1e-9);
// Index of the knot equal to `value` within tolerance, or -1.
int FindKnot(const std::vector<double>& knots, double value, double tolerance = 1e-9);

struct Bracket {
  int lower = 0;    // knot index i with knots[i] <= x <= knots[i + 1]
  double zeta = 0;  // (x - knots[i]) / (knots[i+1] - knots[i]), in [0, 1]
};
// Refuses knots a bracket search cannot use: empty, not finite (or beyond
// kMaxModelValue), or not
// strictly increasing (std::invalid_argument naming `field` and the index).
void CheckKnots(const std::vector<double>& knots, const std::string& field);

// Clamps x to the knots' range; a single knot gives {0, 0}.
Bracket FindBracket(const std::vector<double>& knots, double x);

}  // namespace marlo::learning
