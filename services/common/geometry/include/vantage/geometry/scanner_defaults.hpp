#pragma once

namespace vantage {

// The scanner's height above the floor (z = 0 in the mission frame) when a caller does not say: the mast of the
// simulated FARO Focus-class scanner on the Volta-class base. The mission service always sends its own (this same
// default unless the mission sets one), so the planner, registration and the agent agree on it.
inline constexpr double kDefaultScannerHeightM = 1.4;

}  // namespace vantage
