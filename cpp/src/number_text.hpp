#pragma once
// Numbers in set-up error messages: enough digits to tell values apart, no trailing zeros.

#include <string>

namespace hexapod::detail {

/// A number as text for error messages (10 significant digits).
std::string number(double value);

}  // namespace hexapod::detail
