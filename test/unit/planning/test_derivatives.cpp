#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "coopdrive/planning/ocp_derivatives.hpp"
#include "coopdrive/planning/ocp_nlp.hpp"
#include "coopdrive/planning/planner.hpp"
#include "../planning_support.hpp"

using namespace coopdrive;
using namespace coopdrive::planning;

// Compares the TNLP's exact first and second derivatives with central finite
// differences at a perturbed point of the S-curve where the boundary penalty
// is active on some intervals.
class Derivatives : public ::testing::Test {
 protected:
  void SetUp() override {
    cfg_ = test::plannerConfig();
    cfg_.ocp.horizon_steps = 12;
    path_ = test::road("s_curve");
    const State x0{60.0, 0.3, 0.05, 12.0, 60.0};
    z_ = initialSolution(cfg_.vehicle, cfg_.ocp, *path_, x0, 13.0, 1.5);
    std::mt19937 rng(7);
    std::normal_distribution<double> n(0.0, 1.0);
    const ShootingLayout L{cfg_.ocp.horizon_steps};
    for (int k = 1; k <= L.steps; ++k) {
      z_[L.state(k) + 0] += 0.8 * n(rng);  // up to ~2 m off the centre line
      z_[L.state(k) + 1] += 0.8 * n(rng);
      z_[L.state(k) + 2] += 0.05 * n(rng);
      z_[L.state(k) + 3] += 0.5 * n(rng);
      z_[L.state(k) + 4] += 0.5 * n(rng);
    }
    for (int k = 0; k < L.steps; ++k) {
      z_[L.input(k) + 0] += 0.05 * n(rng);
      z_[L.input(k) + 1] += 300.0 * n(rng);
    }
    inst_.initial_state = x0;
    inst_.previous_input = {0.01, 200.0};
    inst_.desired_speed = 13.0;
    std::vector<double> s(L.steps);
    for (int k = 0; k < L.steps; ++k) s[k] = z_[L.state(k) + 4];
    fillBoundaries(*path_, cfg_.vehicle, cfg_.ocp, s, inst_);
    nlp_ = new OcpNlp(cfg_.vehicle, cfg_.ocp, path_->centreLine(), inst_, z_, nullptr);
    nlp_->get_nlp_info(n_, m_, nnz_j_, nnz_h_, style_);
  }

  double f(const std::vector<double>& z) {
    double v = 0;
    EXPECT_TRUE(nlp_->eval_f(n_, z.data(), true, v));
    return v;
  }
  std::vector<double> g(const std::vector<double>& z) {
    std::vector<double> out(m_);
    EXPECT_TRUE(nlp_->eval_g(n_, z.data(), true, m_, out.data()));
    return out;
  }
  std::vector<double> gradLagrangian(const std::vector<double>& z, double sigma,
                                     const std::vector<double>& lambda) {
    // sigma grad f + J^T lambda, from the analytic first derivatives.
    std::vector<double> gf(n_);
    EXPECT_TRUE(nlp_->eval_grad_f(n_, z.data(), true, gf.data()));
    std::vector<Ipopt::Index> r(nnz_j_), c(nnz_j_);
    std::vector<double> v(nnz_j_);
    nlp_->eval_jac_g(n_, nullptr, false, m_, nnz_j_, r.data(), c.data(), nullptr);
    EXPECT_TRUE(nlp_->eval_jac_g(n_, z.data(), true, m_, nnz_j_, nullptr, nullptr, v.data()));
    for (auto& x : gf) x *= sigma;
    for (int e = 0; e < nnz_j_; ++e) gf[c[e]] += v[e] * lambda[r[e]];
    return gf;
  }

  PlannerConfig cfg_;
  std::shared_ptr<const common::ReferencePath> path_;
  OcpInstance inst_;
  std::vector<double> z_;
  Ipopt::SmartPtr<OcpNlp> nlp_;
  Ipopt::Index n_ = 0, m_ = 0, nnz_j_ = 0, nnz_h_ = 0;
  Ipopt::TNLP::IndexStyleEnum style_;
};

TEST_F(Derivatives, PenaltyIsActiveAtTheTestPoint) {
  const ShootingLayout L{cfg_.ocp.horizon_steps};
  int active = 0;
  for (int k = 1; k < L.steps; ++k) {
    const double a = lateralDeviation(path_->centreLine(), z_[L.state(k)], z_[L.state(k) + 1],
                                      z_[L.state(k) + 4]);
    active += (a > inst_.rb_upper[k] || a < inst_.rb_lower[k]);
  }
  EXPECT_GE(active, 2);
}

TEST_F(Derivatives, GradientMatchesFiniteDifferences) {
  std::vector<double> grad(n_);
  ASSERT_TRUE(nlp_->eval_grad_f(n_, z_.data(), true, grad.data()));
  for (int i = 0; i < n_; ++i) {
    const double h = 1e-6 * std::max(1.0, std::abs(z_[i]));
    std::vector<double> a = z_, b = z_;
    a[i] += h;
    b[i] -= h;
    const double fd = (f(a) - f(b)) / (2 * h);
    EXPECT_NEAR(grad[i], fd, 1e-5 * std::max(1.0, std::abs(fd))) << "variable " << i;
  }
}

TEST_F(Derivatives, JacobianMatchesFiniteDifferences) {
  std::vector<Ipopt::Index> r(nnz_j_), c(nnz_j_);
  std::vector<double> v(nnz_j_);
  ASSERT_TRUE(nlp_->eval_jac_g(n_, nullptr, false, m_, nnz_j_, r.data(), c.data(), nullptr));
  ASSERT_TRUE(nlp_->eval_jac_g(n_, z_.data(), true, m_, nnz_j_, nullptr, nullptr, v.data()));
  std::vector<std::vector<double>> dense(m_, std::vector<double>(n_, 0.0));
  for (int e = 0; e < nnz_j_; ++e) dense[r[e]][c[e]] += v[e];
  for (int i = 0; i < n_; ++i) {
    const double h = 1e-6 * std::max(1.0, std::abs(z_[i]));
    std::vector<double> a = z_, b = z_;
    a[i] += h;
    b[i] -= h;
    const std::vector<double> ga = g(a), gb = g(b);
    for (int j = 0; j < m_; ++j) {
      const double fd = (ga[j] - gb[j]) / (2 * h);
      // Entries outside the sparsity pattern must be zero: checked here too.
      EXPECT_NEAR(dense[j][i], fd, 1e-5 * std::max(1.0, std::abs(fd))) << "g" << j << " / z" << i;
    }
  }
}

TEST_F(Derivatives, HessianMatchesFiniteDifferencesOfTheGradient) {
  std::mt19937 rng(11);
  std::normal_distribution<double> nd(0.0, 1.0);
  std::vector<double> lambda(m_);
  for (auto& l : lambda) l = nd(rng);
  const double sigma = 0.7;
  std::vector<Ipopt::Index> r(nnz_h_), c(nnz_h_);
  std::vector<double> v(nnz_h_);
  ASSERT_TRUE(nlp_->eval_h(n_, nullptr, false, sigma, m_, nullptr, false, nnz_h_, r.data(), c.data(), nullptr));
  ASSERT_TRUE(nlp_->eval_h(n_, z_.data(), true, sigma, m_, lambda.data(), true, nnz_h_, nullptr, nullptr, v.data()));
  std::vector<std::vector<double>> H(n_, std::vector<double>(n_, 0.0));
  for (int e = 0; e < nnz_h_; ++e) {
    ASSERT_GE(r[e], c[e]) << "Ipopt wants the lower triangle";
    H[r[e]][c[e]] += v[e];
    if (r[e] != c[e]) H[c[e]][r[e]] += v[e];
  }
  for (int i = 0; i < n_; ++i) {
    const double h = 1e-5 * std::max(1.0, std::abs(z_[i]));
    std::vector<double> a = z_, b = z_;
    a[i] += h;
    b[i] -= h;
    const std::vector<double> ga = gradLagrangian(a, sigma, lambda), gb = gradLagrangian(b, sigma, lambda);
    for (int j = 0; j < n_; ++j) {
      const double fd = (ga[j] - gb[j]) / (2 * h);
      EXPECT_NEAR(H[j][i], fd, 2e-4 * std::max(1.0, std::abs(fd))) << "H(" << j << "," << i << ")";
    }
  }
}

// The SQP's one-pass evaluation (values and Jacobian from the Hessian's jets)
// equals the first-order AutoDiff pass and the Hessian on every interval.
TEST_F(Derivatives, SecondOrderPassEqualsFirstOrderPassAndHessian) {
  const ShootingLayout L{cfg_.ocp.horizon_steps};
  std::mt19937 rng(11);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int k = 0; k < L.steps; ++k) {
    const double lambda[5] = {n(rng), n(rng), n(rng), n(rng), n(rng)};
    std::array<double, 6> v1{}, v2{};
    IntervalJacobian j1, j2;
    IntervalHessian h2;
    ASSERT_TRUE(intervalFirstOrder(cfg_.vehicle, cfg_.ocp, path_->centreLine(), inst_, k, z_.data() + L.state(k), v1, j1));
    ASSERT_TRUE(intervalSecondOrder(cfg_.vehicle, cfg_.ocp, path_->centreLine(), inst_, k, z_.data() + L.state(k),
                                    0.7, lambda, v2, j2, h2));
    for (int r = 0; r < 6; ++r) {
      EXPECT_NEAR(v2[r], v1[r], 1e-11 * std::max(1.0, std::abs(v1[r]))) << "interval " << k << " value " << r;
      for (int c = 0; c < kIntervalVars; ++c)
        EXPECT_NEAR(j2(r, c), j1(r, c), 1e-11 * std::max(1.0, std::abs(j1(r, c))))
            << "interval " << k << " d" << r << "/d" << c;
    }
    const IntervalHessian h = intervalHessian(cfg_.vehicle, cfg_.ocp, path_->centreLine(), inst_, k,
                                              z_.data() + L.state(k), 0.7, lambda);
    EXPECT_EQ((h2 - h).cwiseAbs().maxCoeff(), 0.0) << "interval " << k;
  }
  // A non-finite point is reported, as by the first-order pass.
  std::vector<double> bad = z_;
  bad[L.state(1) + 3] = std::numeric_limits<double>::quiet_NaN();
  std::array<double, 6> v{};
  IntervalJacobian j;
  IntervalHessian h;
  const double lambda[5] = {0, 0, 0, 0, 0};
  EXPECT_FALSE(intervalSecondOrder(cfg_.vehicle, cfg_.ocp, path_->centreLine(), inst_, 1, bad.data() + L.state(1),
                                   1.0, lambda, v, j, h));
}
