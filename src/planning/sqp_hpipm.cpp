#include "coopdrive/planning/sqp_hpipm.hpp"

// STL
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <new>
#include <stdexcept>

// Eigen
#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

// HPIPM (its headers carry their own extern "C")
#include <hpipm_d_ocp_qp.h>
#include <hpipm_d_ocp_qp_dim.h>
#include <hpipm_d_ocp_qp_ipm.h>
#include <hpipm_d_ocp_qp_sol.h>
#include <hpipm_d_part_cond.h>

#include "coopdrive/planning/ocp_derivatives.hpp"

namespace coopdrive {
namespace planning {

void SqpSettings::validate() const {
  auto fail = [](const std::string& what) { throw std::invalid_argument("[SqpSettings::validate] " + what); };
  if (max_iterations < 1) fail("max_iterations must be >= 1");
  if (!(tolerance > 0.0)) fail("tolerance must be > 0");
  if (!(regularisation > 0.0)) fail("regularisation must be > 0");
  if (!(armijo > 0.0 && armijo < 0.5)) fail("armijo must be in (0, 0.5)");
  if (!(backtracking > 0.0 && backtracking < 1.0)) fail("backtracking must be in (0, 1)");
  if (line_search_trials < 1) fail("line_search_trials must be >= 1");
  if (!(merit_noise >= 0.0 && merit_noise < 1e-3)) fail("merit_noise must be in [0, 1e-3)");
  if (qp_max_iterations < 1) fail("qp_max_iterations must be >= 1");
  if (!(qp_tolerance > 0.0)) fail("qp_tolerance must be > 0");
  if (qp_condensing < 0) fail("qp_condensing must be >= 0");
}

namespace {

constexpr int kNx = model::kStateDim;   // 5
constexpr int kNu = model::kInputDim;   // 2
constexpr int kB = kIntervalVars;       // 7: one interval's [x_k, u_k] in z
constexpr int kNa = kNx + kNu;          // 7: the QP's state [dx_k, du_{k-1}]
// HPIPM's dynamics multipliers pi_k belong to its Lagrangian term
// pi_k' (A x_k + B u_k + b - x_{k+1}); Ipopt's lambda_k to +lambda_k' (x_{k+1} - Phi).
constexpr double kPiSign = -1.0;
constexpr double kNoBound = 1e9;  // a masked (absent) bound's placeholder

struct AlignedBuffer {
  void* p = nullptr;
  explicit AlignedBuffer(std::size_t n) {
    p = std::aligned_alloc(64, (n + 63) / 64 * 64);
    if (p == nullptr) throw std::bad_alloc();
  }
  ~AlignedBuffer() { std::free(p); }
  AlignedBuffer(const AlignedBuffer&) = delete;
  AlignedBuffer& operator=(const AlignedBuffer&) = delete;
};

using Mat7 = Eigen::Matrix<double, 7, 7>;
using Vec7 = Eigen::Matrix<double, 7, 1>;

}  // namespace

struct SqpHpipmSolver::Impl {
  model::VehicleParams vp;
  OcpParams op;
  SqpSettings st;
  int N = 0;
  // HPIPM's problem, solution, options and workspace for one shape of QP:
  // with or without the stop point's bound on s (a masked bound cost ~1/4
  // of each QP), with or without the input-step rows (comfort rate bounds).
  struct QpSpace {
    std::vector<int> nx, nu, nbx, nbu, ng, nsbx, nsbu, nsg;
    std::unique_ptr<AlignedBuffer> dim_mem, qp_mem, sol_mem, arg_mem, ws_mem;
    d_ocp_qp_dim dim{};
    d_ocp_qp qp{};
    d_ocp_qp_sol sol{};
    d_ocp_qp_ipm_arg arg{};
    d_ocp_qp_ipm_ws ws{};
    int nb_state = 0;  // 1: v; 2: v and s
    bool rate_rows = false;  // stages 1..N-1: 2 general rows du~_k - du~_{k-1}
    // Partial condensing (sqp.qp_condensing stages per block): the IPM solves the
    // condensed QP (qp2, sol2) of N2 stages; its solution is expanded into sol.
    int N2 = 0;
    std::vector<int> block;
    std::unique_ptr<AlignedBuffer> dim2_mem, qp2_mem, sol2_mem, pc_arg_mem, pc_ws_mem;
    d_ocp_qp_dim dim2{};
    d_ocp_qp qp2{};
    d_ocp_qp_sol sol2{};
    d_part_cond_qp_arg pc_arg{};
    d_part_cond_qp_ws pc_ws{};
    bool condensed() const { return N2 > 0; }
    d_ocp_qp_dim* ipmDim() { return condensed() ? &dim2 : &dim; }
    d_ocp_qp* ipmQp() { return condensed() ? &qp2 : &qp; }
    d_ocp_qp_sol* ipmSol() { return condensed() ? &sol2 : &sol; }
  };
  std::unique_ptr<QpSpace> spaces[4];

  QpSpace& space(bool with_stop, bool with_rate) {
    std::unique_ptr<QpSpace>& sp = spaces[(with_stop ? 1 : 0) + (with_rate ? 2 : 0)];
    if (sp) return *sp;
    sp = std::make_unique<QpSpace>();
    QpSpace& Q = *sp;
    const std::size_t n1 = static_cast<std::size_t>(N) + 1;
    Q.nb_state = with_stop ? 2 : 1;
    Q.rate_rows = with_rate;
    Q.nx.assign(n1, kNa);
    Q.nu.assign(n1, kNu);
    Q.nbx.assign(n1, Q.nb_state);
    Q.nbu.assign(n1, kNu);
    Q.ng.assign(n1, with_rate ? kNu : 0);
    Q.nsbx.assign(n1, 0);
    Q.nsbu.assign(n1, 0);
    Q.nsg.assign(n1, 0);
    Q.nx[0] = 0;  // x_0 is the measured state: eliminated
    Q.nbx[0] = 0;
    Q.ng[0] = 0;  // u_0 - u_{-1}: a bound on du~_0 (u_{-1} is given)
    Q.ng[static_cast<std::size_t>(N)] = 0;
    Q.nu[static_cast<std::size_t>(N)] = 0;
    Q.nbu[static_cast<std::size_t>(N)] = 0;
    Q.dim_mem = std::make_unique<AlignedBuffer>(d_ocp_qp_dim_memsize(N));
    d_ocp_qp_dim_create(N, &Q.dim, Q.dim_mem->p);
    d_ocp_qp_dim_set_all(Q.nx.data(), Q.nu.data(), Q.nbx.data(), Q.nbu.data(), Q.ng.data(), Q.nsbx.data(),
                         Q.nsbu.data(), Q.nsg.data(), &Q.dim);
    Q.qp_mem = std::make_unique<AlignedBuffer>(d_ocp_qp_memsize(&Q.dim));
    d_ocp_qp_create(&Q.dim, &Q.qp, Q.qp_mem->p);
    Q.sol_mem = std::make_unique<AlignedBuffer>(d_ocp_qp_sol_memsize(&Q.dim));
    d_ocp_qp_sol_create(&Q.dim, &Q.sol, Q.sol_mem->p);
    const int per_block = st.qp_condensing;
    if (per_block > 1 && N > per_block) {
      Q.N2 = (N + per_block - 1) / per_block;
      Q.block.assign(static_cast<std::size_t>(Q.N2) + 1, 0);
      d_part_cond_qp_compute_block_size(N, Q.N2, Q.block.data());
      Q.dim2_mem = std::make_unique<AlignedBuffer>(d_ocp_qp_dim_memsize(Q.N2));
      d_ocp_qp_dim_create(Q.N2, &Q.dim2, Q.dim2_mem->p);
      d_part_cond_qp_compute_dim(&Q.dim, Q.block.data(), &Q.dim2);
      Q.pc_arg_mem = std::make_unique<AlignedBuffer>(d_part_cond_qp_arg_memsize(Q.N2));
      d_part_cond_qp_arg_create(Q.N2, &Q.pc_arg, Q.pc_arg_mem->p);
      d_part_cond_qp_arg_set_default(&Q.pc_arg);
      Q.pc_ws_mem = std::make_unique<AlignedBuffer>(
          d_part_cond_qp_ws_memsize(&Q.dim, Q.block.data(), &Q.dim2, &Q.pc_arg));
      d_part_cond_qp_ws_create(&Q.dim, Q.block.data(), &Q.dim2, &Q.pc_arg, &Q.pc_ws, Q.pc_ws_mem->p);
      Q.qp2_mem = std::make_unique<AlignedBuffer>(d_ocp_qp_memsize(&Q.dim2));
      d_ocp_qp_create(&Q.dim2, &Q.qp2, Q.qp2_mem->p);
      Q.sol2_mem = std::make_unique<AlignedBuffer>(d_ocp_qp_sol_memsize(&Q.dim2));
      d_ocp_qp_sol_create(&Q.dim2, &Q.sol2, Q.sol2_mem->p);
    }
    Q.arg_mem = std::make_unique<AlignedBuffer>(d_ocp_qp_ipm_arg_memsize(Q.ipmDim()));
    d_ocp_qp_ipm_arg_create(Q.ipmDim(), &Q.arg, Q.arg_mem->p);
    d_ocp_qp_ipm_arg_set_default(SPEED, &Q.arg);
    int iter_max = st.qp_max_iterations;
    double tol = st.qp_tolerance;
    d_ocp_qp_ipm_arg_set_iter_max(&iter_max, &Q.arg);
    d_ocp_qp_ipm_arg_set_tol_stat(&tol, &Q.arg);
    d_ocp_qp_ipm_arg_set_tol_eq(&tol, &Q.arg);
    d_ocp_qp_ipm_arg_set_tol_ineq(&tol, &Q.arg);
    d_ocp_qp_ipm_arg_set_tol_comp(&tol, &Q.arg);
    Q.ws_mem = std::make_unique<AlignedBuffer>(d_ocp_qp_ipm_ws_memsize(Q.ipmDim(), &Q.arg));
    d_ocp_qp_ipm_ws_create(Q.ipmDim(), &Q.arg, &Q.ws, Q.ws_mem->p);
    int idxbx[2] = {model::kV, model::kS};
    int idxbu[2] = {model::kDelta, model::kForce};
    for (int k = 0; k <= N; ++k) {
      if (k > 0) d_ocp_qp_set_idxbx(k, idxbx, &Q.qp);
      if (k < N) d_ocp_qp_set_idxbu(k, idxbu, &Q.qp);
    }
    if (with_rate) {
      // Row i of stage k: du~_k,i - du~_{k-1},i, the second being the state's tail.
      Eigen::Matrix<double, kNu, kNa> C = Eigen::Matrix<double, kNu, kNa>::Zero();
      C.rightCols<kNu>() = -Eigen::Matrix<double, kNu, kNu>::Identity();
      Eigen::Matrix<double, kNu, kNu> Dm = Eigen::Matrix<double, kNu, kNu>::Identity();
      for (int k = 1; k < N; ++k) {
        d_ocp_qp_set_C(k, C.data(), &Q.qp);
        d_ocp_qp_set_D(k, Dm.data(), &Q.qp);
      }
    }
    return Q;
  }

  // One evaluation of the NLP at the iterate.
  std::vector<std::array<double, 6>> value;
  std::vector<IntervalJacobian> jac;
  std::vector<IntervalHessian> hess;  // when evaluate() was given the multipliers
  std::vector<double> defect;  // 5 N: Phi_k - x_{k+1}
  // Scaled gradient blocks of the QP (for the merit's directional derivative).
  std::vector<Eigen::Matrix<double, kNu, 1>> r;
  std::vector<Vec7> q;
  // Multipliers of the input-step rows (NLP units, Ipopt's sign: + at the upper side), 2 N;
  // row 0's are in the bound multipliers of u_0 (its rows are bounds of du~_0 in the QP).
  std::vector<double> rate_mult;

  Impl(const model::VehicleParams& v, const OcpParams& o, const SqpSettings& s) : vp(v), op(o), st(s) {
    vp.validate();
    op.validate();
    st.validate();
    N = op.horizon_steps;
    const std::size_t n1 = static_cast<std::size_t>(N) + 1;
    value.resize(static_cast<std::size_t>(N));
    jac.resize(static_cast<std::size_t>(N));
    hess.resize(static_cast<std::size_t>(N));
    defect.resize(static_cast<std::size_t>(kNx * N));
    r.resize(static_cast<std::size_t>(N));
    q.resize(n1);
    rate_mult.assign(static_cast<std::size_t>(kNu * N), 0.0);
  }

  int state(int k) const { return kB * k; }
  int input(int k) const { return kB * k + kNx; }

  // Objective of the NLP (OcpNlp::eval_f): sum L_k + comfort + Mayer.
  double comfort(const std::vector<double>& z, const OcpInstance& in) const {
    const std::array<double, 2> a = comfortWeights(vp, op);
    double c = 0.0;
    for (int k = 0; k < N; ++k)
      for (int i = 0; i < kNu; ++i) {
        const double prev = k == 0 ? in.previous_input[static_cast<std::size_t>(i)] : z[input(k - 1) + i];
        const double d = z[input(k) + i] - prev;
        c += a[static_cast<std::size_t>(i)] * d * d;
      }
    return c;
  }
  double mayer(const std::vector<double>& z) const {
    return -op.w_distance * (z[state(N) + model::kS] - z[model::kS]);  // eq. 14
  }

  // Values, defects and Jacobians at z; returns the objective (NaN on failure).
  // With lam != nullptr also the Hessian blocks at (z, lam), from the same
  // jets (intervalSecondOrder: cheaper than the two passes).
  double evaluate(const common::ArcLengthSpline& line, const OcpInstance& in, const std::vector<double>& z,
                  const double* lam = nullptr) {
    double f = 0.0;
    for (int k = 0; k < N; ++k) {
      const std::size_t kk = static_cast<std::size_t>(k);
      const bool ok = lam != nullptr ? intervalSecondOrder(vp, op, line, in, k, z.data() + state(k), 1.0,
                                                           lam + kNx * k, value[kk], jac[kk], hess[kk])
                                     : intervalFirstOrder(vp, op, line, in, k, z.data() + state(k), value[kk], jac[kk]);
      if (!ok) return std::numeric_limits<double>::quiet_NaN();
      f += value[kk][5];
      for (int i = 0; i < kNx; ++i) defect[kk * kNx + static_cast<std::size_t>(i)] = value[kk][static_cast<std::size_t>(i)] - z[state(k + 1) + i];
    }
    return f + comfort(z, in) + mayer(z);
  }

  // Stationarity of the NLP's Lagrangian at z (after evaluate(z)), Ipopt's
  // convention f + lambda' (x_{k+1} - Phi) - z_L' (z - lb) + z_U' (z - ub),
  // in the QP's scaling (F_D / m); x_0 is fixed and left out. Inf-norm.
  double stationarity(const std::vector<double>& z, const OcpInstance& in, const std::vector<double>& lam,
                      const std::vector<double>& zl, const std::vector<double>& zu,
                      std::vector<double>& grad) const {
    std::fill(grad.begin(), grad.end(), 0.0);
    const std::array<double, 2> a = comfortWeights(vp, op);
    for (int k = 0; k < N; ++k) {
      const std::size_t kk = static_cast<std::size_t>(k);
      const double* l = lam.data() + kNx * k;
      for (int c = 0; c < kB; ++c) {
        double v = jac[kk](5, c);
        for (int i = 0; i < kNx; ++i) v -= jac[kk](i, c) * l[i];
        grad[static_cast<std::size_t>(state(k) + c)] += v;
      }
      for (int i = 0; i < kNx; ++i) grad[static_cast<std::size_t>(state(k + 1) + i)] += l[i];
      for (int i = 0; i < kNu; ++i) {
        const std::size_t ii = static_cast<std::size_t>(i);
        const double prev = k == 0 ? in.previous_input[ii] : z[static_cast<std::size_t>(input(k - 1) + i)];
        const double g = 2.0 * a[ii] * (z[static_cast<std::size_t>(input(k) + i)] - prev);
        grad[static_cast<std::size_t>(input(k) + i)] += g;
        if (k > 0) grad[static_cast<std::size_t>(input(k - 1) + i)] -= g;
      }
    }
    for (int k = 1; k < N; ++k)
      for (int i = 0; i < kNu; ++i) {
        const double l = rate_mult[static_cast<std::size_t>(kNu * k + i)];
        grad[static_cast<std::size_t>(input(k) + i)] += l;
        grad[static_cast<std::size_t>(input(k - 1) + i)] -= l;
      }
    grad[static_cast<std::size_t>(state(N) + model::kS)] -= op.w_distance;
    double worst = 0.0;
    for (std::size_t j = static_cast<std::size_t>(kNx); j < grad.size(); ++j) {
      double v = grad[j] - zl[j] + zu[j];
      if (j % kB == static_cast<std::size_t>(kB - 1) && j < static_cast<std::size_t>(kB * N)) v *= vp.mass;
      worst = std::max(worst, std::abs(v));
    }
    return worst;
  }

  // l1 merit f + nu |c|_1 at z, values only.
  double merit(const common::ArcLengthSpline& line, const OcpInstance& in, const std::vector<double>& z,
               double nu_pen) const {
    double f = 0.0, c1 = 0.0;
    for (int k = 0; k < N; ++k) {
      const std::array<double, 6> v = intervalValue(vp, op, line, in, k, z.data() + state(k));
      f += v[5];
      for (int i = 0; i < kNx; ++i) c1 += std::abs(v[static_cast<std::size_t>(i)] - z[state(k + 1) + i]);
    }
    const double m = f + comfort(z, in) + mayer(z) + nu_pen * c1;
    return std::isfinite(m) ? m : std::numeric_limits<double>::infinity();
  }
};

SqpHpipmSolver::SqpHpipmSolver(const model::VehicleParams& vehicle, const OcpParams& ocp,
                               const SqpSettings& settings)
    : impl_(std::make_unique<Impl>(vehicle, ocp, settings)) {}

SqpHpipmSolver::~SqpHpipmSolver() = default;

SqpResult SqpHpipmSolver::solve(const common::ArcLengthSpline& line, const OcpInstance& in,
                                const std::vector<double>& start, const std::vector<double>* lambda_start,
                                std::chrono::steady_clock::time_point deadline) {
  Impl& I = *impl_;
  const int N = I.N;
  const std::size_t n = static_cast<std::size_t>(kB * N + kNx);
  if (start.size() != n)
    throw std::invalid_argument("[SqpHpipmSolver::solve] start has " + std::to_string(start.size()) +
                                " values, expected " + std::to_string(n));
  if (static_cast<int>(in.rb_upper.size()) != N || static_cast<int>(in.rb_lower.size()) != N ||
      (!in.desired_speeds.empty() && static_cast<int>(in.desired_speeds.size()) != N) ||
      (!in.max_speeds.empty() && static_cast<int>(in.max_speeds.size()) != N))
    throw std::invalid_argument("[SqpHpipmSolver::solve] the instance needs N values per interval");
  const double m = I.vp.mass;
  const std::array<double, 2> scale = {1.0, m};  // u = scale . u~ (F_D in F_D / m inside the QP)
  const std::array<double, 2> a = comfortWeights(I.vp, I.op);
  const std::array<double, 2> c2 = {2.0 * a[0] * scale[0] * scale[0], 2.0 * a[1] * scale[1] * scale[1]};

  // Bounds (OcpNlp::get_bounds_info).
  const bool has_stop = std::isfinite(in.max_s);
  const double s_max = has_stop ? std::max(in.max_s, in.initial_state[model::kS]) : kNoBound;
  auto vMax = [&](int k) {  // k = 1..N
    return in.max_speeds.empty() ? I.op.max_speed
                                 : std::min(I.op.max_speed, in.max_speeds[static_cast<std::size_t>(k - 1)]);
  };
  const std::array<double, 2> u_lo = {-I.op.max_steering, I.op.min_drive_force};
  const std::array<double, 2> u_hi = {I.op.max_steering, I.op.max_drive_force};

  const bool has_rate = in.rateBounded();
  Impl::QpSpace& W = I.space(has_stop, has_rate);
  std::fill(I.rate_mult.begin(), I.rate_mult.end(), 0.0);
  SqpResult res;
  std::vector<double> z = start;
  for (int i = 0; i < kNx; ++i) z[static_cast<std::size_t>(i)] = in.initial_state[static_cast<std::size_t>(i)];
  for (int k = 0; k <= N; ++k) {
    if (k > 0) {
      double& v = z[static_cast<std::size_t>(I.state(k) + model::kV)];
      v = std::clamp(v, 0.0, vMax(k));
      if (in.stopBinds(k)) {
        double& s = z[static_cast<std::size_t>(I.state(k) + model::kS)];
        s = std::min(s, s_max);
      }
    }
    if (k < N)
      for (int i = 0; i < kNu; ++i) {
        double& u = z[static_cast<std::size_t>(I.input(k) + i)];
        u = std::clamp(u, u_lo[static_cast<std::size_t>(i)], u_hi[static_cast<std::size_t>(i)]);
      }
  }
  std::vector<double> lam(static_cast<std::size_t>(kNx * N), 0.0);
  // The dynamics' multipliers come first (the input-step rows' follow: not used to start).
  if (lambda_start != nullptr && lambda_start->size() >= lam.size())
    std::copy(lambda_start->begin(), lambda_start->begin() + static_cast<std::ptrdiff_t>(lam.size()), lam.begin());
  std::vector<double> lam_qp(lam.size()), dz(n, 0.0), trial(n);
  double nu_pen = 0.0;

  Mat7 D = Mat7::Identity();
  D(kB - 1, kB - 1) = m;
  std::vector<double> zl(n, 0.0), zu(n, 0.0), grad(n, 0.0);
  // The bound multipliers of the QP just solved, as the NLP's (Ipopt's units).
  auto boundMultipliers = [&]() {
    double lo[kNa], hi[kNa];
    for (int k = 0; k <= N; ++k) {
      if (k < N) {
        d_ocp_qp_sol_get_lam_lbu(k, &W.sol, lo);
        d_ocp_qp_sol_get_lam_ubu(k, &W.sol, hi);
        for (int i = 0; i < kNu; ++i) {
          zl[static_cast<std::size_t>(I.input(k) + i)] = lo[i] / scale[static_cast<std::size_t>(i)];
          zu[static_cast<std::size_t>(I.input(k) + i)] = hi[i] / scale[static_cast<std::size_t>(i)];
        }
      }
      if (k > 0) {
        d_ocp_qp_sol_get_lam_lbx(k, &W.sol, lo);
        d_ocp_qp_sol_get_lam_ubx(k, &W.sol, hi);
        zl[static_cast<std::size_t>(I.state(k) + model::kV)] = lo[0];
        zu[static_cast<std::size_t>(I.state(k) + model::kV)] = hi[0];
        if (has_stop) zu[static_cast<std::size_t>(I.state(k) + model::kS)] = in.stopBinds(k) ? hi[1] : 0.0;
      }
      if (has_rate && k > 0 && k < N) {
        d_ocp_qp_sol_get_lam_lg(k, &W.sol, lo);
        d_ocp_qp_sol_get_lam_ug(k, &W.sol, hi);
        for (int i = 0; i < kNu; ++i)
          I.rate_mult[static_cast<std::size_t>(kNu * k + i)] = (hi[i] - lo[i]) / scale[static_cast<std::size_t>(i)];
      }
    }
  };
  double f = 0.0;
  bool full_step = false;  // the last iteration took the QP's full step (its multipliers hold at z)
  for (int it = 0; it < I.st.max_iterations; ++it) {
    // After a full step the KKT test may end the solve here: the Hessian
    // waits for it. Otherwise it comes with the first derivatives.
    const bool with_hessian = !full_step;
    f = I.evaluate(line, in, z, with_hessian ? lam.data() : nullptr);
    if (!std::isfinite(f)) {
      res.status = "invalid_number_detected";
      break;
    }
    // Converged at the iterate itself (after a full step): the KKT conditions
    // hold to the tolerance, with the last QP's multipliers. Saves the QP that
    // would only confirm it.
    if (full_step) {
      double defect_inf = 0.0;
      for (double c : I.defect) defect_inf = std::max(defect_inf, std::abs(c));
      if (defect_inf <= I.st.tolerance &&
          I.stationarity(z, in, lam, zl, zu, grad) <= I.st.tolerance) {
        res.converged = true;
        res.status = "converged";
        break;
      }
    }
    // ---- the QP: stage cost, dynamics and bounds in (du~_k, [dx_k, du~_{k-1}])
    for (int k = 0; k <= N; ++k) {
      const std::size_t kk = static_cast<std::size_t>(k);
      Vec7& qk = I.q[kk];
      qk.setZero();
      if (k == N) {
        Mat7 QN = I.st.regularisation * Mat7::Identity();
        qk(model::kS) = -I.op.w_distance;
        d_ocp_qp_set_Q(k, QN.data(), &W.qp);
        d_ocp_qp_set_q(k, qk.data(), &W.qp);
      } else {
        const double* xu = z.data() + I.state(k);
        Mat7 H = D * (with_hessian ? I.hess[kk] : intervalHessian(I.vp, I.op, line, in, k, xu, 1.0, lam.data() + kNx * k)) * D;
        // Positive definite for the Riccati recursion: H + reg I if that is
        // (a Cholesky test, ~1/10 of an eigendecomposition), else H projected
        // with its eigenvalues floored at reg.
        Mat7 Hs = H;
        Hs.diagonal().array() += I.st.regularisation;
        if (Eigen::LLT<Mat7>(Hs).info() == Eigen::Success) {
          H = Hs;
        } else {
          Eigen::SelfAdjointEigenSolver<Mat7> es(H);
          const Vec7 ev = es.eigenvalues().cwiseMax(I.st.regularisation);
          H = es.eigenvectors() * ev.asDiagonal() * es.eigenvectors().transpose();
        }
        const Eigen::Matrix<double, 1, 7> g = I.jac[kk].row(5) * D;  // scaled gradient of L_k
        std::array<double, 2> du;
        for (int i = 0; i < kNu; ++i) {
          const std::size_t ii = static_cast<std::size_t>(i);
          const double prev = k == 0 ? in.previous_input[ii] : z[static_cast<std::size_t>(I.input(k - 1) + i)];
          du[ii] = (z[static_cast<std::size_t>(I.input(k) + i)] - prev) / scale[ii];
        }
        Eigen::Matrix<double, kNu, kNu> R = H.bottomRightCorner<kNu, kNu>();
        Eigen::Matrix<double, kNu, 1>& rk = I.r[kk];
        for (int i = 0; i < kNu; ++i) {
          const std::size_t ii = static_cast<std::size_t>(i);
          R(i, i) += c2[ii];
          rk(i) = g(kNx + i) + c2[ii] * du[ii];
        }
        d_ocp_qp_set_R(k, R.data(), &W.qp);
        d_ocp_qp_set_r(k, rk.data(), &W.qp);
        if (k > 0) {
          Mat7 Q = Mat7::Zero();
          Q.topLeftCorner<kNx, kNx>() = H.topLeftCorner<kNx, kNx>();
          Eigen::Matrix<double, kNu, kNa> S = Eigen::Matrix<double, kNu, kNa>::Zero();
          S.leftCols<kNx>() = H.block<kNu, kNx>(kNx, 0);
          for (int i = 0; i < kNu; ++i) {
            const std::size_t ii = static_cast<std::size_t>(i);
            Q(kNx + i, kNx + i) = c2[ii];
            S(i, kNx + i) = -c2[ii];
            qk(kNx + i) = -c2[ii] * du[ii];
          }
          qk.head<kNx>() = g.head<kNx>().transpose();
          d_ocp_qp_set_Q(k, Q.data(), &W.qp);
          d_ocp_qp_set_S(k, S.data(), &W.qp);
          d_ocp_qp_set_q(k, qk.data(), &W.qp);
        }
        // Dynamics: [dx_{k+1}; du~_k] = [Jx dx_k + Ju~ du~_k + c_k; du~_k].
        Eigen::Matrix<double, kNa, kNu> B = Eigen::Matrix<double, kNa, kNu>::Zero();
        B.topRows<kNx>() = I.jac[kk].block<kNx, kNu>(0, kNx) * D.bottomRightCorner<kNu, kNu>();
        B.bottomRows<kNu>().setIdentity();
        Vec7 b = Vec7::Zero();
        for (int i = 0; i < kNx; ++i) b(i) = I.defect[kk * kNx + static_cast<std::size_t>(i)];
        d_ocp_qp_set_B(k, B.data(), &W.qp);
        d_ocp_qp_set_b(k, b.data(), &W.qp);
        if (k > 0) {
          Mat7 A = Mat7::Zero();
          A.topLeftCorner<kNx, kNx>() = I.jac[kk].block<kNx, kNx>(0, 0);
          d_ocp_qp_set_A(k, A.data(), &W.qp);
        }
        double lbu[2], ubu[2];
        for (int i = 0; i < kNu; ++i) {
          const std::size_t ii = static_cast<std::size_t>(i);
          const double u = z[static_cast<std::size_t>(I.input(k) + i)];
          lbu[i] = (u_lo[ii] - u) / scale[ii];
          ubu[i] = (u_hi[ii] - u) / scale[ii];
          if (has_rate && k == 0) {  // u_0 - u_{-1} in [rate_lower, rate_upper]: a bound of du~_0
            const double step = u - in.previous_input[ii];
            if (std::isfinite(in.rate_lower[ii])) lbu[i] = std::max(lbu[i], (in.rate_lower[ii] - step) / scale[ii]);
            if (std::isfinite(in.rate_upper[ii])) ubu[i] = std::min(ubu[i], (in.rate_upper[ii] - step) / scale[ii]);
            // A previous input outside its own box and a step bound that cannot reach it:
            // the box wins (the rate row is then violated by the least possible).
            if (lbu[i] > ubu[i]) {
              if (in.previous_input[ii] < u_lo[ii]) ubu[i] = lbu[i];
              else lbu[i] = ubu[i];
            }
          }
        }
        d_ocp_qp_set_lbu(k, lbu, &W.qp);
        d_ocp_qp_set_ubu(k, ubu, &W.qp);
        if (has_rate && k > 0) {
          double lg[2], ug[2], lgm[2], ugm[2];
          for (int i = 0; i < kNu; ++i) {
            const std::size_t ii = static_cast<std::size_t>(i);
            const double step = z[static_cast<std::size_t>(I.input(k) + i)] - z[static_cast<std::size_t>(I.input(k - 1) + i)];
            lgm[i] = std::isfinite(in.rate_lower[ii]) ? 1.0 : 0.0;
            ugm[i] = std::isfinite(in.rate_upper[ii]) ? 1.0 : 0.0;
            lg[i] = lgm[i] != 0.0 ? (in.rate_lower[ii] - step) / scale[ii] : -kNoBound;
            ug[i] = ugm[i] != 0.0 ? (in.rate_upper[ii] - step) / scale[ii] : kNoBound;
          }
          d_ocp_qp_set_lg(k, lg, &W.qp);
          d_ocp_qp_set_ug(k, ug, &W.qp);
          d_ocp_qp_set_lg_mask(k, lgm, &W.qp);
          d_ocp_qp_set_ug_mask(k, ugm, &W.qp);
        }
      }
      if (k > 0) {
        const double v = z[static_cast<std::size_t>(I.state(k) + model::kV)];
        const double s = z[static_cast<std::size_t>(I.state(k) + model::kS)];
        // s has an upper bound only (a stop point): its lower side is masked
        // out, and its upper side on the nodes it does not bind (max_s_nodes).
        const bool binds = in.stopBinds(k);
        double lbx[2] = {-v, -kNoBound}, ubx[2] = {vMax(k) - v, binds ? s_max - s : kNoBound};
        double lmask[2] = {1.0, 0.0}, umask[2] = {1.0, binds ? 1.0 : 0.0};
        d_ocp_qp_set_lbx(k, lbx, &W.qp);
        d_ocp_qp_set_ubx(k, ubx, &W.qp);
        if (has_stop) {
          d_ocp_qp_set_lbx_mask(k, lmask, &W.qp);
          d_ocp_qp_set_ubx_mask(k, umask, &W.qp);
        }
      }
    }
    {
      // After a full step the last QP's slacks and multipliers are those of
      // this QP at a zero step: HPIPM starts from them (primal zero).
      int warm = full_step ? 2 : 0;
      if (warm) {
        static const std::vector<double> zero(256, 0.0);  // >= the widest condensed stage
        d_ocp_qp_sol* s = W.ipmSol();
        const int n_stages = W.condensed() ? W.N2 : N;
        for (int k = 0; k <= n_stages; ++k) {
          if (k < n_stages) d_ocp_qp_sol_set_u(k, const_cast<double*>(zero.data()), s);
          if (k > 0) d_ocp_qp_sol_set_x(k, const_cast<double*>(zero.data()), s);
        }
      }
      d_ocp_qp_ipm_arg_set_warm_start(&warm, &W.arg);
    }
    if (W.condensed()) d_part_cond_qp_cond(&W.qp, &W.qp2, &W.pc_arg, &W.pc_ws);
    d_ocp_qp_ipm_solve(W.ipmQp(), W.ipmSol(), &W.arg, &W.ws);
    if (W.condensed()) d_part_cond_qp_expand_sol(&W.qp, &W.qp2, &W.sol2, &W.sol, &W.pc_arg, &W.pc_ws);
    int qp_status = 0, qp_iter = 0;
    d_ocp_qp_ipm_get_status(&W.ws, &qp_status);
    d_ocp_qp_ipm_get_iter(&W.ws, &qp_iter);
    res.qp_iterations += qp_iter;
    ++res.iterations;
    // 0: converged; 1: max iterations (its iterate is still a usable descent step).
    if (qp_status != 0 && qp_status != 1) {
      res.status = "qp_failed: hpipm status " + std::to_string(qp_status);
      break;
    }
    // ---- the step, the QP's multipliers, and the merit's directional derivative
    double step_inf = 0.0, defect_inf = 0.0, c1 = 0.0, lam_inf = 0.0, dphi = 0.0;
    double buf[kNa];
    bool finite = true;
    for (int k = 0; k <= N; ++k) {
      const std::size_t kk = static_cast<std::size_t>(k);
      if (k < N) {
        d_ocp_qp_sol_get_u(k, &W.sol, buf);
        for (int i = 0; i < kNu; ++i) {
          step_inf = std::max(step_inf, std::abs(buf[i]));
          dz[static_cast<std::size_t>(I.input(k) + i)] = buf[i] * scale[static_cast<std::size_t>(i)];
          dphi += I.r[kk](i) * buf[i];
        }
        double pi[kNa];
        d_ocp_qp_sol_get_pi(k, &W.sol, pi);
        for (int i = 0; i < kNx; ++i) {
          const double l = kPiSign * pi[i];
          lam_qp[kk * kNx + static_cast<std::size_t>(i)] = l;
          lam_inf = std::max(lam_inf, std::abs(l));
          const double c = I.defect[kk * kNx + static_cast<std::size_t>(i)];
          defect_inf = std::max(defect_inf, std::abs(c));
          c1 += std::abs(c);
        }
      }
      if (k > 0) {
        d_ocp_qp_sol_get_x(k, &W.sol, buf);
        for (int i = 0; i < kNx; ++i) {
          step_inf = std::max(step_inf, std::abs(buf[i]));
          dz[static_cast<std::size_t>(I.state(k) + i)] = buf[i];
        }
        for (int i = 0; i < kNa; ++i) dphi += I.q[kk](i) * buf[i];
      }
    }
    for (double v : dz) finite = finite && std::isfinite(v);
    if (!finite || !std::isfinite(lam_inf)) {
      res.status = "qp_failed: non-finite step";
      break;
    }
    boundMultipliers();
    if (step_inf <= I.st.tolerance && defect_inf <= I.st.tolerance) {
      for (std::size_t i = 0; i < n; ++i) z[i] += dz[i];
      lam = lam_qp;
      res.converged = true;
      res.status = "converged";
      break;
    }
    // ---- line search on the l1 merit function f + nu |c|_1 (Armijo, backtracking)
    nu_pen = std::max(nu_pen, 1.1 * lam_inf + 1e-8);
    const double phi0 = f + nu_pen * c1;
    const double slope = dphi - nu_pen * c1;  // directional derivative along a linearised-feasible step
    double alpha = 1.0;
    bool accepted = false;
    double phi_full = 0.0;
    for (int t = 0; t < I.st.line_search_trials; ++t) {
      for (std::size_t i = 0; i < n; ++i) trial[i] = z[i] + alpha * dz[i];
      const double phi = I.merit(line, in, trial, nu_pen);
      if (t == 0) phi_full = phi;
      if (phi <= phi0 + I.st.armijo * alpha * std::min(slope, 0.0)) {
        accepted = true;
        break;
      }
      alpha *= I.st.backtracking;
    }
    // Near the solution the merit's change drowns in rounding and in the QP's
    // own tolerance (measured: +1.7e-14 on -6.01, +8.8e-9 on 0.161 at a
    // standstill): the full step is taken when it raises the merit by no more
    // than merit_noise (relative); the next iteration's KKT test decides.
    if (!accepted && phi_full <= phi0 + I.st.merit_noise * (1.0 + std::abs(phi0))) {
      alpha = 1.0;
      for (std::size_t i = 0; i < n; ++i) trial[i] = z[i] + dz[i];
      accepted = true;
    }
    if (!accepted) {
      res.status = "line_search_failed";
      break;
    }
    z.swap(trial);
    for (std::size_t i = 0; i < lam.size(); ++i) lam[i] += alpha * (lam_qp[i] - lam[i]);
    full_step = alpha == 1.0;
    if (std::chrono::steady_clock::now() >= deadline) {
      res.status = "time_budget_exceeded";
      break;
    }
  }
  if (res.status.empty()) res.status = "maximum_iterations_exceeded";
  // The objective at the returned point; the bound multipliers of the last QP.
  res.objective = I.merit(line, in, z, 0.0);
  res.z = std::move(z);
  // Ipopt's row layout (OcpNlp): the dynamics, then the input steps.
  lam.resize(static_cast<std::size_t>((kNx + kNu) * N), 0.0);
  if (has_rate)
    for (std::size_t j = static_cast<std::size_t>(kNu); j < I.rate_mult.size(); ++j)
      lam[static_cast<std::size_t>(kNx * N) + j] = I.rate_mult[j];
  res.lambda = std::move(lam);
  res.z_lower = std::move(zl);
  res.z_upper = std::move(zu);
  return res;
}

}  // namespace planning
}  // namespace coopdrive
