// polynomial_fit_test.cpp — the least-squares polynomial of a window of points by QR
// (rlw/geometry/polynomial_fit.hpp; thesis eq. 5.7–5.10, 6.43–6.46).
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "../support/allocation_counter.hpp"
#include "rlw/core/random.hpp"
#include "rlw/geometry/polynomial_fit.hpp"

namespace rlw {
namespace {

Eigen::Vector3d quadraticAt(double t) { return {1.0 + 2.0 * t - 0.5 * t * t, -3.0 + 0.25 * t * t, 7.0 - t}; }

TEST(PolynomialFit, ReproducesAPolynomialOfItsOrderExactly) {
  // Non-uniform parameters, far from zero (the fit must not depend on where t starts).
  std::vector<double> t;
  std::vector<Eigen::Vector3d> p;
  for (int j = 0; j < 33; ++j) {
    t.push_back(1000.0 + 0.5 * j + 0.1 * (j % 3));
    p.push_back(quadraticAt(t.back()));
  }
  const double at = t[16];
  const Result<PolynomialFitValue> fit = fitPolynomial(p, t, 2, at);
  ASSERT_TRUE(fit.ok());
  EXPECT_LT((fit->value - quadraticAt(at)).norm(), 1e-8);
  const Eigen::Vector3d derivative(2.0 - at, 0.5 * at, -1.0);
  EXPECT_LT((fit->derivative - derivative).norm(), 1e-9);
}

TEST(PolynomialFit, IsTheLeastSquaresSolutionOfEq646) {
  // Noisy points: the QR answer equals (AᵀA)⁻¹Aᵀb computed independently, in the thesis' column
  // order [t^n … t 1] of eq. 6.45.
  Random rng(5);
  std::vector<double> t;
  std::vector<Eigen::Vector3d> p;
  for (std::size_t j = 0; j <= 32; ++j) {
    t.push_back(static_cast<double>(j));
    p.push_back(quadraticAt(0.1 * static_cast<double>(j)) +
                Eigen::Vector3d(rng.symmetric(0.05), rng.symmetric(0.05), rng.symmetric(0.05)));
  }
  for (const double at : {0.0, 16.0, 32.0, 7.5}) {
    Eigen::MatrixXd a(33, 3);
    Eigen::MatrixXd b(33, 3);
    for (std::size_t j = 0; j <= 32; ++j) {
      const auto row = static_cast<Eigen::Index>(j);
      a.row(row) << t[j] * t[j], t[j], 1.0;
      b.row(row) = p[j].transpose();
    }
    const Eigen::MatrixXd x = (a.transpose() * a).inverse() * a.transpose() * b;  // eq. 6.46
    const Eigen::Vector3d value = (x.row(0) * at * at + x.row(1) * at + x.row(2)).transpose();
    const Eigen::Vector3d slope = (2.0 * x.row(0) * at + x.row(1)).transpose();
    const Result<PolynomialFitValue> fit = fitPolynomial(p, t, 2, at);
    ASSERT_TRUE(fit.ok());
    EXPECT_LT((fit->value - value).norm(), 1e-10) << at;
    EXPECT_LT((fit->derivative - slope).norm(), 1e-10) << at;
  }
}

TEST(PolynomialFit, SmoothsNoiseByTheExpectedFactor) {
  // The central value of a quadratic fit through 33 equidistant points has the noise variance
  // times the (0,0) element of (AᵀA)⁻¹ of the centred Vandermonde matrix.
  Eigen::MatrixXd a(33, 3);
  for (int j = 0; j <= 32; ++j) a.row(j) << 1.0, j - 16.0, (j - 16.0) * (j - 16.0);
  const double gain2 = (a.transpose() * a).inverse()(0, 0);
  Random rng(9);
  double sum2 = 0.0;
  const int trials = 4000;
  std::vector<double> t(33);
  std::vector<Eigen::Vector3d> p(33);
  for (int k = 0; k < trials; ++k) {
    for (std::size_t j = 0; j <= 32; ++j) {
      t[j] = static_cast<double>(j);
      p[j] = Eigen::Vector3d(rng.normal(0.0, 1.0), 0.0, 0.0);
    }
    sum2 += std::pow(fitPolynomial(p, t, 2, 16.0)->value.x(), 2);
  }
  EXPECT_NEAR(sum2 / trials, gain2, 0.1 * gain2);  // ≈ 0.0835: noise down by a factor 3.5
}

TEST(PolynomialFit, RefusesWhatDoesNotDetermineThePolynomial) {
  std::vector<Eigen::Vector3d> p(3, Eigen::Vector3d::Ones());
  std::vector<double> t{1.0, 1.0, 1.0};
  EXPECT_EQ(fitPolynomial(p, t, 2, 1.0).error().kind(), ErrorKind::kInvalidArgument);  // one distinct t
  EXPECT_TRUE(fitPolynomial(p, t, 0, 1.0).ok());
  EXPECT_FALSE(fitPolynomial(std::span(p).first(2), std::span(t).first(2), 2, 1.0).ok());  // too few
  EXPECT_FALSE(fitPolynomial(p, std::span(t).first(2), 1, 1.0).ok());                       // mismatched
  EXPECT_FALSE(fitPolynomial(p, t, 6, 1.0).ok());                                           // order
  std::vector<double> nan_t{0.0, std::nan(""), 2.0};
  EXPECT_FALSE(fitPolynomial(p, nan_t, 1, 1.0).ok());
}

TEST(PolynomialFit, DoesNotAllocate) {
  std::vector<double> t(33);
  std::vector<Eigen::Vector3d> p(33);
  for (std::size_t j = 0; j <= 32; ++j) {
    t[j] = 0.5 * static_cast<double>(j);
    p[j] = quadraticAt(t[j]);
  }
  const test::AllocationCounter allocations;
  double sum = 0.0;
  for (int k = 0; k < 100; ++k) sum += fitPolynomial(p, t, 2, 8.0)->value.x();
  EXPECT_EQ(allocations.count(), 0U);
  EXPECT_TRUE(std::isfinite(sum));
}

}  // namespace
}  // namespace rlw
