// The stable-domain verdict of one state read from a scene, from a program that links the installed
// mfstab: the scene through mfstab::solver, the verdict through mfstab::analysis (both on mfstab::core).
#include <mfstab/scene.hpp>
#include <mfstab/stability.hpp>

#include <iostream>

int main() {
  const mfstab::Scene scene = mfstab::Scene::from_string("[state]\nlambda1 = 1.1\nlambda2 = 0.9\n");
  const double lambda1 = scene.number("state.lambda1", 1.0);
  const double lambda2 = scene.number("state.lambda2", 1.0);
  const mfstab::StateAnalyser<2> analyser(mfstab::DiscretisationSpec{},
                                          mfstab::PaperHyperelastic{});
  const mfstab::StateResult<2> r = analyser.analyse(mfstab::plane_stretch(lambda1, lambda2));
  std::cout << "verdict at (" << lambda1 << ", " << lambda2 << "): " << to_string(r.verdict)
            << (mfstab::in_stable_domain(r.verdict) ? ", inside" : ", outside")
            << " the stable domain\n";
}
