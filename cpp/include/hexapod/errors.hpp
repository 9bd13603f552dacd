#pragma once
// Set-up path errors. The real-time path never throws; it returns a Status.

#include <stdexcept>
#include <string>

namespace hexapod {

/// Thrown while building a model from bad parameters; the message names the field and the value.
class InvalidGeometry : public std::invalid_argument {
 public:
  explicit InvalidGeometry(const std::string& message) : std::invalid_argument(message) {}
};

/// Thrown by set-up calls given bad evaluation options (workspace grid, sampling); names the field.
class InvalidOptions : public std::invalid_argument {
 public:
  explicit InvalidOptions(const std::string& message) : std::invalid_argument(message) {}
};

}  // namespace hexapod
