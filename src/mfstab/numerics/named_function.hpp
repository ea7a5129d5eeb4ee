// A real function of one real variable and the name error messages give it: what the numerics
// wrappers (quadrature, root, minimum) take.
#pragma once

#include <functional>
#include <string>

namespace mfstab {

struct NamedFunction {
  std::string name;
  std::function<double(double)> f;
};

} // namespace mfstab
