#include "mfstab/arpack_eigen.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

// ARPACK's Fortran 77 entry points (gfortran: every argument by reference, the hidden lengths of
// the character arguments appended).
extern "C" {
void dsaupd_(int* ido, const char* bmat, const int* n, const char* which, const int* nev,
             const double* tol, double* resid, const int* ncv, double* v, const int* ldv,
             int* iparam, int* ipntr, double* workd, double* workl, const int* lworkl, int* info,
             std::size_t, std::size_t);
void dseupd_(const int* rvec, const char* howmny, int* select, double* d, double* z, const int* ldz,
             const double* sigma, const char* bmat, const int* n, const char* which, const int* nev,
             const double* tol, double* resid, const int* ncv, double* v, const int* ldv,
             int* iparam, int* ipntr, double* workd, double* workl, const int* lworkl, int* info,
             std::size_t, std::size_t, std::size_t);
void dnaupd_(int* ido, const char* bmat, const int* n, const char* which, const int* nev,
             const double* tol, double* resid, const int* ncv, double* v, const int* ldv,
             int* iparam, int* ipntr, double* workd, double* workl, const int* lworkl, int* info,
             std::size_t, std::size_t);
void dneupd_(const int* rvec, const char* howmny, int* select, double* dr, double* di, double* z,
             const int* ldz, const double* sigmar, const double* sigmai, double* workev,
             const char* bmat, const int* n, const char* which, const int* nev, const double* tol,
             double* resid, const int* ncv, double* v, const int* ldv, int* iparam, int* ipntr,
             double* workd, double* workl, const int* lworkl, int* info, std::size_t, std::size_t,
             std::size_t);
}

namespace mfstab {

ArpackResult arpack_shift_invert(int n, int nev, double sigma, const LinearOperator& op,
                                 bool symmetric, double tolerance, int max_iterations) {
  if (nev < 1 || nev >= n - 1)
    throw std::invalid_argument("number of modes " + std::to_string(nev) + ": allowed 1 to " +
                                std::to_string(n - 2) + " for " + std::to_string(n) + " unknowns");
  int ido = 0, info = 0;
  const int ncv = std::min(n, std::max(2 * nev + 1, 20));
  const int ldv = n;
  std::vector<double> resid(n), v(static_cast<std::size_t>(n) * ncv), workd(3 * n);
  int iparam[11] = {}, ipntr[14] = {};
  iparam[0] = 1; // exact shifts
  iparam[2] = max_iterations;
  iparam[6] = 1; // mode 1: OP x = lambda x with OP supplied (the shift-invert is inside OP)
  const int lworkl = symmetric ? ncv * (ncv + 8) : 3 * ncv * ncv + 6 * ncv;
  std::vector<double> workl(lworkl);
  const char* bmat = "I";
  const char* which = "LM";
  // deterministic starting vector (info = 1 uses resid)
  for (int i = 0; i < n; ++i)
    resid[i] = std::sin(1.0 + 0.7 * i) + 1.5;
  info = 1;
  while (true) {
    if (symmetric)
      dsaupd_(&ido, bmat, &n, which, &nev, &tolerance, resid.data(), &ncv, v.data(), &ldv, iparam,
              ipntr, workd.data(), workl.data(), &lworkl, &info, 1, 2);
    else
      dnaupd_(&ido, bmat, &n, which, &nev, &tolerance, resid.data(), &ncv, v.data(), &ldv, iparam,
              ipntr, workd.data(), workl.data(), &lworkl, &info, 1, 2);
    if (ido == -1 || ido == 1)
      op(&workd[ipntr[0] - 1], &workd[ipntr[1] - 1]);
    else
      break;
  }
  if (info < 0 || info > 1)
    throw std::runtime_error(std::string(symmetric ? "dsaupd" : "dnaupd") +
                             " failed, info = " + std::to_string(info));
  ArpackResult r;
  r.iterations = iparam[2];
  r.converged = iparam[4];
  const int rvec = 1;
  std::vector<int> select(ncv);
  std::vector<std::complex<double>> nu;
  Eigen::MatrixXcd z;
  if (symmetric) {
    std::vector<double> d(nev), zz(static_cast<std::size_t>(n) * nev);
    dseupd_(&rvec, "A", select.data(), d.data(), zz.data(), &ldv, &sigma, bmat, &n, which, &nev,
            &tolerance, resid.data(), &ncv, v.data(), &ldv, iparam, ipntr, workd.data(),
            workl.data(), &lworkl, &info, 1, 1, 2);
    if (info != 0) throw std::runtime_error("dseupd failed, info = " + std::to_string(info));
    z = Eigen::Map<Eigen::MatrixXd>(zz.data(), n, nev).cast<std::complex<double>>();
    for (double x : d)
      nu.emplace_back(x, 0.0);
  } else {
    std::vector<double> dr(nev + 1), di(nev + 1), zz(static_cast<std::size_t>(n) * (nev + 1)),
        workev(3 * ncv);
    const double zero = 0.0;
    dneupd_(&rvec, "A", select.data(), dr.data(), di.data(), zz.data(), &ldv, &sigma, &zero,
            workev.data(), bmat, &n, which, &nev, &tolerance, resid.data(), &ncv, v.data(), &ldv,
            iparam, ipntr, workd.data(), workl.data(), &lworkl, &info, 1, 1, 2);
    if (info != 0) throw std::runtime_error("dneupd failed, info = " + std::to_string(info));
    const int found = iparam[4];
    z.resize(n, found);
    // real eigenvectors in columns; a complex pair (di[j] > 0, di[j+1] < 0) is stored as its real
    // and imaginary parts in columns j and j + 1
    for (int j = 0; j < found; ++j) {
      const Eigen::Map<Eigen::VectorXd> c(&zz[static_cast<std::size_t>(j) * n], n);
      nu.emplace_back(dr[j], di[j]);
      if (di[j] > 0.0 && j + 1 <= nev) {
        const Eigen::Map<Eigen::VectorXd> c2(&zz[static_cast<std::size_t>(j + 1) * n], n);
        z.col(j) = c.cast<std::complex<double>>() +
                   std::complex<double>(0, 1) * c2.cast<std::complex<double>>();
        if (j + 1 < found) {
          nu.emplace_back(dr[j + 1], di[j + 1]);
          z.col(j + 1) = z.col(j).conjugate();
          ++j;
        }
      } else {
        z.col(j) = c.cast<std::complex<double>>();
      }
    }
  }
  // In mode 1 the eupd routines return the eigenvalues of OP, nu = 1 / (lambda - sigma).
  std::vector<int> order(nu.size());
  std::iota(order.begin(), order.end(), 0);
  std::vector<std::complex<double>> lambda(nu.size());
  for (std::size_t j = 0; j < nu.size(); ++j)
    lambda[j] = sigma + 1.0 / nu[j];
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return std::abs(lambda[a] - sigma) < std::abs(lambda[b] - sigma);
  });
  r.vectors.resize(n, static_cast<Eigen::Index>(order.size()));
  for (std::size_t j = 0; j < order.size(); ++j) {
    r.lambda.push_back(lambda[order[j]]);
    r.vectors.col(j) = z.col(order[j]).normalized();
  }
  return r;
}

} // namespace mfstab
