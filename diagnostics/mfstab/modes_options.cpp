#include "mfstab/modes_options.hpp"

#include "mfstab/method_options.hpp"

#include <limits>

namespace mfstab {

ModesRequest read_modes_request(const OptionSource& s) {
  const FiniteBodyRequest d;
  ModesRequest r;
  FiniteBodyRequest& b = r.body;
  b.spec = read_discretisation(s, 2);
  b.spacing_given = s.given(option::spacing); // else a mesh's is its mean edge length
  b.material = read_material(s);
  b.mesh = s.text(option::mesh, "");
  b.scene = s.text(option::scene, "");
  // n x n cells; make_finite_body allows 3 to 2000
  b.lattice = int(s.integer(option::lattice, d.lattice, std::numeric_limits<int>::min(),
                            std::numeric_limits<int>::max()));
  b.fix = s.choice(option::fix, d.fix);
  b.lambda1 = s.number(option::body_lambda1, d.lambda1, Interval::any());
  b.lambda2 = s.number(option::body_lambda2, d.lambda2, Interval::any());
  r.modes.modes = int(s.integer(option::modes, r.modes.modes, 1, 10000));
  r.modes.solver = s.choice(option::solver, r.modes.solver);
  r.modes.validate();
  return r;
}

void require_one_body(const OptionSource& s, const FiniteBodyRequest& b) {
  if (int(!b.mesh.empty()) + int(b.lattice != 0) + int(!b.scene.empty()) != 1)
    throw InvalidInput("give one of " + s.spelling(option::mesh) + " FILE, " +
                       s.spelling(option::lattice) + " N, " + s.spelling(option::scene) + " FILE");
}

} // namespace mfstab
