// The project's exception for a numerical routine that did not deliver (an integral that did not
// converge, a root that was not bracketed, a special function out of range): a status the caller
// cannot ignore, with a message naming the routine, the function it worked on, the interval and
// the reason (GSL's own where GSL reported it). Bad arguments are InvalidInput instead (types.hpp).
#pragma once

#include <stdexcept>

namespace mfstab {

class NumericalFailure : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

} // namespace mfstab
