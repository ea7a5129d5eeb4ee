// mfstab kernel: one kernel in one code's convention at a support-to-spacing ratio: its
// normalisation by quadrature, Swegle's sign of W'' at the neighbour, and the minimum of its
// Fourier transform (Dehnen & Aly 2012). The computation is kernel_report (analysis/).
//
//   mfstab kernel cubic --convention pysph --hdx 1.3
//   mfstab kernel wendland-c2 --convention sphinxsys --hdx 1.3 --dimension 3
//   mfstab kernel spiky --convention lammps --support 2.01 --output spiky.json
#include "command.hpp"
#include "kernel_output.hpp"
#include "output.hpp"

#include "mfstab/kernel_report.hpp"

#include <iostream>

namespace mfstab::cli {

namespace {

class KernelCommand : public Command {
public:
  KernelCommand(CLI::App& app, Invocation inv)
      : Command(app.add_subcommand("kernel", "a kernel's normalisation, Swegle's sign of W'' at "
                                             "the neighbour and the minimum of its Fourier "
                                             "transform, in a production code's convention"),
                inv) {
    app_->add_option("name", kernel_,
                     "the weight: quartic | cubic | wendland-c2 | wendland-c4 | wendland-c6 | "
                     "spiky")
        ->required();
    app_->add_option("--convention", convention_,
                     "whose h, support and constant: mfstab (h = R0, the support radius) | pysph "
                     "| sphinxsys (h the smoothing length, support 2h) | lammps (h = radius_i + "
                     "radius_j, the support radius)")
        ->capture_default_str();
    auto* support = app_->add_option(
        "--support", support_,
        "support radius over the particle spacing, R0/dx (dimensionless; LAMMPS's h/dx, "
        "2 hdx for PySPH and SPHinXsys; default: the convention's own, see --hdx)");
    auto* hdx = app_->add_option(
        "--hdx", hdx_,
        "h/dx in the convention's h (dimensionless; default: mfstab 2, pysph 1.3 as in its "
        "solid examples, sphinxsys 1.3, lammps 2.01)");
    support->excludes(hdx);
    app_->add_option("--dimension", dimension_, "1 | 2 | 3")->capture_default_str();
    app_->add_option("--spacing", spacing_, "particle spacing dx in m (sets h and R0 in m)")
        ->capture_default_str();
    app_->add_option("--output", output_, "JSON file of the report (optional)");
  }

  int run() override {
    KernelReportRequest request;
    request.weight = parse_enum<WeightKind>(kernel_, "weight");
    request.code = parse_enum<KernelCode>(convention_, "--convention");
    if (dimension_ < 1 || dimension_ > 3)
      throw InvalidInput("--dimension = " + std::to_string(dimension_) + ": allowed are 1, 2, 3");
    request.dim = dimension_;
    const KernelConvention& convention = kernel_convention(request.code, request.weight);
    convention.normalisation(dimension_); // a dimension the code lacks: InvalidInput
    if (app_->count("--support") > 0) {
      if (!(support_ > 0.0))
        throw InvalidInput("--support = " + num(support_) +
                           ": must be > 0 (the support radius over the spacing, R0/dx)");
      request.support_ratio = support_;
    } else {
      const double h_over_dx = app_->count("--hdx") > 0 ? hdx_ : convention.default_h_over_dx;
      if (!(h_over_dx > 0.0))
        throw InvalidInput("--hdx = " + num(h_over_dx) + ": must be > 0 (h over the spacing)");
      request.support_ratio = convention.support_in_h * h_over_dx;
    }
    if (!(spacing_ > 0.0)) throw InvalidInput("--spacing = " + num(spacing_) + " m: must be > 0");
    request.spacing = spacing_;
    const KernelReport report = kernel_report(request);
    std::cout << kernel_report_text(report);
    if (!output_.empty()) {
      nlohmann::json j = provenance(invocation_.argc, invocation_.argv);
      j.update(kernel_report_json(report));
      write_file_atomically(output_, j.dump(2) + "\n");
      std::cout << "wrote " << output_ << "\n";
    }
    return 0;
  }

private:
  std::string kernel_;
  std::string convention_ = "mfstab";
  double support_ = 0.0;
  double hdx_ = 0.0;
  int dimension_ = 2;
  double spacing_ = 1.0e-3;
  std::string output_;
};

} // namespace

std::unique_ptr<Command> add_kernel_command(CLI::App& app, Invocation inv) {
  return std::make_unique<KernelCommand>(app, inv);
}

} // namespace mfstab::cli
