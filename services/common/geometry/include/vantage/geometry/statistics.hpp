#pragma once

#include <vector>

namespace vantage {

// The median of the values (the mean of the middle two for an even count); 0 for none.
double Median(std::vector<double> values);

}  // namespace vantage
