#include "number_text.hpp"

#include <sstream>

namespace hexapod::detail {

std::string number(double value) {
  std::ostringstream s;
  s.precision(10);
  s << value;
  return s.str();
}

}  // namespace hexapod::detail
