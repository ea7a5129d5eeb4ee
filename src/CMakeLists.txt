# Core library: weights, kernels, materials, arrangements, finite-element mapping, internal force,
# atoms, and the I/O (io/: Gmsh and VTK files, atomic files, programs started without a shell).
add_library(mfstab_core
  mfstab/io/atomic_file.cpp
  mfstab/io/gmsh_reader.cpp
  mfstab/io/process.cpp
  mfstab/io/vtk_reader.cpp
  mfstab/io/vtk_writer.cpp
  mfstab/input_checks.cpp
  mfstab/option_source.cpp
  mfstab/method_options.cpp
  mfstab/line_fit.cpp
  mfstab/weight_function.cpp
  mfstab/material.cpp
  mfstab/cauchy_born.cpp
  mfstab/material_stability.cpp
  mfstab/particle_model.cpp
  mfstab/neighbour_search.cpp
  mfstab/finite_element_mapping.cpp
  mfstab/mesh_unfolding.cpp
  mfstab/arrangement.cpp
  mfstab/discretisation.cpp
  mfstab/reference_stencil.cpp
  mfstab/internal_force.cpp
  mfstab/internal_force_assembly.cpp
  mfstab/sparse_tangent.cpp
  mfstab/atoms.cpp
  mfstab/j2_plasticity.cpp
  mfstab/j2_point.cpp
  mfstab/hencky.cpp
  mfstab/history_material.cpp
  mfstab/sph_kernel.cpp
  mfstab/ulsph_settings.cpp
  mfstab/ulsph_patch.cpp
  mfstab/ulsph_scheme.cpp
  mfstab/tl_scheme.cpp
  mfstab/kernel_convention.cpp
  mfstab/numerics/gsl_status.cpp
  mfstab/numerics/quadrature.cpp
  mfstab/numerics/bessel.cpp
  mfstab/numerics/bracketed_root.cpp
  mfstab/numerics/bracketed_minimum.cpp)
add_library(mfstab::core ALIAS mfstab_core)
set_target_properties(mfstab_core PROPERTIES EXPORT_NAME core) # mfstab::core when installed
target_include_directories(mfstab_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(mfstab_core PUBLIC Eigen3::Eigen PRIVATE OpenMP::OpenMP_CXX PkgConfig::GSL $<BUILD_INTERFACE:mfstab_warnings>)
