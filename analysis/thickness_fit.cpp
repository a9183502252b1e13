#include "analysis/thickness_fit.hpp"

#include <gsl/gsl_blas.h>
#include <gsl/gsl_multifit_nlinear.h>
#include <gsl/gsl_vector.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace sandpile {
namespace {

// Residuals r_i = (model(w_i) - theta_i) / sigma_i and their Jacobian, for GSL.
int residuals(const gsl_vector* p, void* data, gsl_vector* r) {
  const auto& points = *static_cast<const std::vector<ThicknessPoint>*>(data);
  const double theta_0 = gsl_vector_get(p, 0), alpha = gsl_vector_get(p, 1), k = gsl_vector_get(p, 2);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double model = theta_0 * (1.0 + alpha * std::exp(-k * points[i].thickness));
    gsl_vector_set(r, i, (model - points[i].angle) / points[i].error);
  }
  return GSL_SUCCESS;
}

int jacobian(const gsl_vector* p, void* data, gsl_matrix* J) {
  const auto& points = *static_cast<const std::vector<ThicknessPoint>*>(data);
  const double theta_0 = gsl_vector_get(p, 0), alpha = gsl_vector_get(p, 1), k = gsl_vector_get(p, 2);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double w = points[i].thickness, decay = std::exp(-k * w), s = points[i].error;
    gsl_matrix_set(J, i, 0, (1.0 + alpha * decay) / s);
    gsl_matrix_set(J, i, 1, theta_0 * decay / s);
    gsl_matrix_set(J, i, 2, -theta_0 * alpha * w * decay / s);
  }
  return GSL_SUCCESS;
}

}  // namespace

ThicknessFit fit_thickness_law(const std::vector<ThicknessPoint>& points) {
  if (points.size() < 4) throw std::invalid_argument("the thickness law has 3 parameters: give at least 4 points");
  for (const ThicknessPoint& q : points) {
    if (!(q.error > 0.0)) throw std::invalid_argument("every angle needs a positive standard error");
  }
  // Start: theta_0 from the thickest container, k from the span, alpha from the thinnest.
  auto [thin, thick] = std::minmax_element(points.begin(), points.end(),
                                           [](const auto& a, const auto& b) { return a.thickness < b.thickness; });
  const double k0 = 3.0 / std::max(thick->thickness - thin->thickness, 1e-12);
  const double theta0 = thick->angle;
  const double alpha0 = std::max(thin->angle / theta0 - 1.0, 1e-3) * std::exp(k0 * thin->thickness);
  double start[3] = {theta0, alpha0, k0};

  gsl_multifit_nlinear_fdf fdf;
  fdf.f = residuals;
  fdf.df = jacobian;
  fdf.fvv = nullptr;
  fdf.n = points.size();
  fdf.p = 3;
  fdf.params = const_cast<std::vector<ThicknessPoint>*>(&points);
  gsl_multifit_nlinear_parameters parameters = gsl_multifit_nlinear_default_parameters();
  gsl_multifit_nlinear_workspace* work =
      gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &parameters, points.size(), 3);
  gsl_vector_view x0 = gsl_vector_view_array(start, 3);
  gsl_multifit_nlinear_init(&x0.vector, &fdf, work);
  int info = 0;
  const int status = gsl_multifit_nlinear_driver(500, 1e-10, 1e-10, 1e-10, nullptr, nullptr, &info, work);

  ThicknessFit fit;
  if (status == GSL_SUCCESS) {
    const gsl_vector* p = gsl_multifit_nlinear_position(work);
    gsl_matrix* covariance = gsl_matrix_alloc(3, 3);
    gsl_multifit_nlinear_covar(gsl_multifit_nlinear_jac(work), 0.0, covariance);
    double chi = 0.0;
    gsl_blas_ddot(gsl_multifit_nlinear_residual(work), gsl_multifit_nlinear_residual(work), &chi);
    fit.theta_0 = gsl_vector_get(p, 0);
    fit.alpha = gsl_vector_get(p, 1);
    fit.k = gsl_vector_get(p, 2);
    fit.theta_0_error = std::sqrt(gsl_matrix_get(covariance, 0, 0));
    fit.alpha_error = std::sqrt(gsl_matrix_get(covariance, 1, 1));
    fit.k_error = std::sqrt(gsl_matrix_get(covariance, 2, 2));
    fit.chi_squared = chi;
    fit.degrees_of_freedom = int(points.size()) - 3;
    fit.iterations = gsl_multifit_nlinear_niter(work);
    for (const ThicknessPoint& q : points) fit.relative_excess.push_back((q.angle - fit.theta_0) / fit.theta_0);
    gsl_matrix_free(covariance);
  }
  gsl_multifit_nlinear_free(work);
  if (status != GSL_SUCCESS) {
    throw std::runtime_error(std::string("the thickness-law fit did not converge: ") + gsl_strerror(status));
  }
  return fit;
}

std::vector<ThicknessPoint> read_thickness_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::vector<ThicknessPoint> points;
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream s(line);
    ThicknessPoint q;
    if (!(s >> q.thickness >> q.angle >> q.error)) {
      if (number == 1) continue;  // a header
      throw std::runtime_error(path + ":" + std::to_string(number) + ": expected three numbers w, theta, error");
    }
    if (!(q.error > 0.0)) throw std::runtime_error(path + ":" + std::to_string(number) + ": the error must be positive");
    points.push_back(q);
  }
  return points;
}

}  // namespace sandpile
