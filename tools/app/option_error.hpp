// An option of a verb that does not fit the input it is applied to, found only once the input
// has been read (a fit order above the number of data points, a propeller speed for a hull
// without an approach command). The CLI reports it as a usage error (exit 2).
#pragma once
#include "helmsman/errors.hpp"

namespace helmsman::app {

class OptionError : public Error {
 public:
  using Error::Error;
};

}  // namespace helmsman::app
