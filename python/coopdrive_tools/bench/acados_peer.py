"""The acados peer of coopdrive's planner: the identical OCP as casadi_peer.py.

Same multiple-shooting OCP as coopdrive_tools.bench.casadi_peer (dynamics of eq. 11 in the
same atan-free form, one RK4 step per interval integrating the Lagrange
integrand alongside, comfort terms, Mayer term, bounds, v_des per interval,
per-node speed bound, stop point, x_0 fixed), generated and solved with
acados: SQP with an exact Hessian and HPIPM, either converged (tolerances
1e-8) or as SQP-RTI (one SQP iteration per call).

Formulation in acados' terms
  * DISCRETE dynamics: the RK4 step itself. The state is augmented with the
    previous input, x = [x, y, psi, v, s, delta_prev, F_prev/m] (7 states),
    so that the comfort terms a_delta (delta_k - delta_{k-1})^2 +
    a_force (F_k - F_{k-1})^2 are stage-local; x_0[5:7] = u_prev is fixed with
    x_0.  u = [delta, F_D/m] (the same 1/m scaling as the CasADi peer).
  * EXTERNAL stage cost = the RK4-integrated Lagrange term L_k (evaluated a
    second time inside the cost function, the dynamics only return the
    state) + the comfort terms; EXTERNAL terminal cost -W_s s_N. The constant
    +W_s s_0 is added back when the objective is reported.
  * The centre-line spline differs per interval: each stage gets its window
    (the one casadi_peer computes from the start guess) as acados parameters,
    in the same truncated-power basis, padded to a fixed number of terms with
    zero jumps: [a_x, b_x, c_x, d_x, a_y, b_y, c_y, d_y of the first segment,
    its knot, (knot_j, jump_x_j, jump_y_j) per term, v_des_k, rb_upper_k,
    rb_lower_k].
  * Input steps (comfort): rate_lower <= u_k - x_k[5:7] <= rate_upper on
    stages 0..N-1, a linear general constraint (C, D); the force's row in F/m.
    A side without a bound gets +-1e6 (rad, m/s^2: never active).
  * Bounds: delta, F_D/m on u_0..u_{N-1}; 0 <= v <= min(max_speed,
    max_speeds[k-1]) on nodes 1..N (set per stage at run time); s <= max_s on
    nodes 1..max_s_nodes when there is a stop point (that shape has s as a bounded state;
    acados bounds are two-sided, so its lower bound is s_0 - 1e4, never active).

Solver settings (each the fastest variant measured on the bench problems)
  * hessian_approx EXACT, regularize_method CONVEXIFY (Verschueren et al.
    2017, Alg. 6: convexifies the stage Hessians only as far as the QP needs).
    MIRROR and PROJECT floor every eigenvalue of each stage block at 1e-4
    (fixed in this acados, no reg_epsilon option); the stage blocks here have
    near-zero eigenvalues, so that perturbs the Newton step and costs an
    extra SQP iteration on most warm cases (linear tail 3e-8 -> 2e-10 instead
    of 8e-6 -> 4e-12); NO_REGULARIZE and PROJECT_REDUC_HESS take CONVEXIFY's
    iterations but their QPs were slower (measured without condensing).
  * qp_solver PARTIAL_CONDENSING_HPIPM with qp_solver_cond_N = ceil(N/10):
    faster than FULL_CONDENSING_HPIPM and than no condensing at N = 25, 50,
    100 (FULL: about even at N = 25, 1.15x slower at N = 50, 1.6-1.8x at 100).
  * nlp tolerances (stat, eq, ineq, comp) 1e-8, max 200 SQP iterations,
    full steps (globalization FIXED_STEP), HPIPM mode BALANCE.
  * Time steps are 1: this acados multiplies each stage cost by its time step;
    the dynamics are discrete (dt is inside the RK4 expression), so Ts = 1
    keeps the stage cost exactly L_k + comfort.
  * Warm start: x, u from p['start']; pi from p['lambda'] with pi = -lambda
    (this acados' Lagrangian is f + pi'(Phi(x_k, u_k) - x_{k+1}), Ipopt's is
    f + lambda'(x_{k+1} - Phi)); the augmented states' multipliers are the
    exact ones for the start (2 a (u_k - u_{k+1})); bound multipliers from
    p['z_lower'], p['z_upper']. Cold starts: p['start'] with zero multipliers.

The objective that solve() reports is not acados' internal cost: it is the
exported problem's objective J(z) evaluated at acados' solution by a separate
CasADi expression written like casadi_peer's J (from the exported spline
directly, not from the packed parameters).

Generated code is built once per shape (N, padded window terms, stop point
or not, SQP or SQP-RTI, vehicle/weights/dt) under build_dir and reused for
every problem of that shape; parameters, bounds and the initial guess are
set per problem at run time. Only acados' solve is timed (time_tot).

The acados wheel ships libacados/libhpipm/libblasfeo without RUNPATH; this
module preloads them (ctypes, RTLD_GLOBAL) from the wheel's install/lib, so
no LD_LIBRARY_PATH is needed. Run it with the acados venv:
    .venv/acados/bin/python coopdrive_tools.bench.acados_peer --problems out/bench/problems.json
"""
import argparse
import ctypes
import hashlib
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

import numpy as np

# ----------------------------------------------------------------------------
# Locating the wheel's acados (install/ inside the `acados` package).
import acados as _acados_pkg  # noqa: E402  (the comma-deps-acados wheel)

ACADOS_DIR = _acados_pkg.DIR
ACADOS_LIB_DIR = _acados_pkg.LIB_DIR
os.environ['ACADOS_SOURCE_DIR'] = ACADOS_DIR           # include/, lib/, bin/t_renderer
os.environ['ACADOS_PYTHON_INTERFACE_PATH'] = _acados_pkg.TEMPLATE_DIR  # acados_layout.json
os.environ['TERA_PATH'] = _acados_pkg.TERA_PATH
_PRELOADED = [ctypes.CDLL(os.path.join(ACADOS_LIB_DIR, lib), mode=ctypes.RTLD_GLOBAL)
              for lib in ('libblasfeo.so', 'libhpipm.so', 'libqpOASES_e.so.3.1', 'libacados.so')]

import casadi as ca  # noqa: E402  (the CasADi the wheel vendors)
from acados.acados_template import AcadosModel, AcadosOcp, AcadosOcpSolver  # noqa: E402

# The OCP's expressions: one definition, shared with the CasADi peer.
from coopdrive_tools.bench.casadi_peer import (lagrange_integrand, objective_and_defects,  # noqa: E402
                                               rk4_interval, vehicle_rhs, windows as _windows)

DEFAULT_BUILD_DIR = os.path.join(tempfile.gettempdir(), 'coopdrive_acados_peer')
REGULARIZE = 'CONVEXIFY'
QP_SOLVER = 'PARTIAL_CONDENSING_HPIPM'
TERM_BUCKET = 4      # window terms padded up to a multiple of this (fewer shapes)
S_LOWER_MARGIN = 1e4


def _has_stop(p):
    return bool(p.get('max_s', 1e300) < 1e299)


RATE_NONE = 1e6   # an input-step side without a bound (rad, m/s^2)


def _rates(p):
    """The input-step bounds in acados' units ([rad, F_D/m]), +-RATE_NONE for none."""
    m = p['vehicle']['mass']
    rl, ru = p.get('rate_lower', [-1e300] * 2), p.get('rate_upper', [1e300] * 2)
    lo = [rl[0] if rl[0] > -1e299 else -RATE_NONE, rl[1] / m if rl[1] > -1e299 else -RATE_NONE]
    hi = [ru[0] if ru[0] < 1e299 else RATE_NONE, ru[1] / m if ru[1] < 1e299 else RATE_NONE]
    return lo, hi


# ----------------------------------------------------------------------------
# The independent objective J(z) of the exported problem (casadi_peer's J).

def objective_function(p, windows):
    """CasADi Function z -> (J, g) on casadi_peer's vector z (F_D scaled by 1/m)."""
    z = ca.SX.sym('z', 7 * p['N'] + 5)
    J, g = objective_and_defects(p, windows, z)
    return ca.Function('J', [z], [J, ca.vertcat(*g)])


# ----------------------------------------------------------------------------
# The acados OCP (one per shape).

def _cond_n(N):
    """Partial condensing horizon: blocks of about 10 stages (fastest at N = 25, 50, 100)."""
    return max(1, -(-N // 10))


def _n_param(nt):
    return 9 + 3 * nt + 3


def _stage_params(p, window, nt):
    """The packed parameter vector of one stage (see the module docstring)."""
    sp = p['spline']
    knots = sp['knots']
    lo, hi = window[0], window[1]
    out = [sp['x'][c][lo] for c in 'abcd'] + [sp['y'][c][lo] for c in 'abcd'] + [knots[lo]]
    terms = [(knots[j], sp['x']['d'][j] - sp['x']['d'][j - 1], sp['y']['d'][j] - sp['y']['d'][j - 1])
             for j in range(lo + 1, hi + 1)]
    if len(terms) > nt:
        raise ValueError('window of %d terms, shape has %d' % (len(terms), nt))
    terms += [(knots[hi], 0.0, 0.0)] * (nt - len(terms))
    for t in terms:
        out += list(t)
    return out + [0.0, 0.0, 0.0]   # v_des_k, rb_upper_k, rb_lower_k: set by the caller


def _build_ocp(name, N, dt, v, w, b, nt, has_stop, rti, export_dir, rates):
    m = v['mass']
    x = ca.SX.sym('x', 7)
    u = ca.SX.sym('u', 2)
    prm = ca.SX.sym('p', _n_param(nt))
    xs = [x[i] for i in range(5)]
    delta, fs = u[0], u[1]

    def spline_xy(s):
        h = s - prm[8]
        res = []
        for off in (0, 4):
            a, bb, c, d = prm[off], prm[off + 1], prm[off + 2], prm[off + 3]
            val = a + h * (bb + h * (c + h * d))
            dval = bb + h * (2 * c + 3 * h * d)
            for j in range(nt):
                kj = prm[9 + 3 * j]
                jump = prm[9 + 3 * j + 1 + off // 4]
                t = ca.fmax(0, s - kj)
                val = val + jump * t * t * t
                dval = dval + 3 * jump * t * t
            res.append((val, dval))
        return res

    pv = 9 + 3 * nt
    f = vehicle_rhs(v, delta, fs * m)
    integrand = lagrange_integrand(w, spline_xy, prm[pv], prm[pv + 1], prm[pv + 2])
    nxt, Lk = rk4_interval(f, integrand, xs, dt)
    a_delta = w['steering_rate'] / dt
    a_force = w['accel_rate'] / (m * m * dt)
    dd, df = delta - x[5], (fs - x[6]) * m
    stage_cost = Lk + a_delta * dd * dd + a_force * df * df

    model = AcadosModel()
    model.name = name
    model.x, model.u, model.p = x, u, prm
    model.disc_dyn_expr = ca.vertcat(*nxt, u[0], u[1])
    model.cost_expr_ext_cost = stage_cost
    model.cost_expr_ext_cost_0 = stage_cost
    model.cost_expr_ext_cost_e = -w['distance'] * x[4]

    ocp = AcadosOcp()
    ocp.model = model
    ocp.dims.N = N
    ocp.cost.cost_type = ocp.cost.cost_type_0 = ocp.cost.cost_type_e = 'EXTERNAL'
    ocp.parameter_values = np.zeros(_n_param(nt))
    c = ocp.constraints
    c.x0 = np.zeros(7)
    c.idxbu = np.array([0, 1])
    c.lbu = np.array([-b['max_steering'], b['min_drive_force'] / m])
    c.ubu = np.array([b['max_steering'], b['max_drive_force'] / m])
    idxbx = [3, 4] if has_stop else [3]
    c.idxbx = c.idxbx_e = np.array(idxbx)
    c.lbx = c.lbx_e = np.zeros(len(idxbx))
    c.ubx = c.ubx_e = np.full(len(idxbx), b['max_speed'])
    rl, ru = rates   # _rates(p): the input-step bounds, part of the shape
    c.C = np.hstack([np.zeros((2, 5)), -np.eye(2)])
    c.D = np.eye(2)
    c.lg = np.array(rl)
    c.ug = np.array(ru)
    o = ocp.solver_options
    # This acados scales each stage cost by its time step ("scaling" = Ts). The
    # dynamics are discrete (dt is inside the RK4 expression), so Ts = 1 keeps the
    # stage cost exactly L_k + comfort, as in the exported problem.
    o.tf = float(N)
    o.integrator_type = 'DISCRETE'
    o.hessian_approx = 'EXACT'
    o.regularize_method = REGULARIZE
    o.qp_solver = QP_SOLVER
    if QP_SOLVER.startswith('PARTIAL'):
        o.qp_solver_cond_N = _cond_n(N)
    o.nlp_solver_type = 'SQP_RTI' if rti else 'SQP'
    o.nlp_solver_max_iter = 200
    o.nlp_solver_tol_stat = o.nlp_solver_tol_eq = 1e-8
    o.nlp_solver_tol_ineq = o.nlp_solver_tol_comp = 1e-8
    o.qp_solver_iter_max = 100
    o.print_level = 0
    ocp.code_export_directory = export_dir
    return ocp


_SOLVERS = {}   # shape key -> (AcadosOcpSolver, build seconds or 0 when reused)


def _shape(p, rti):
    N = p['N']
    need = max(hi - lo for lo, hi, _, _ in _windows(p))
    nt = max(TERM_BUCKET, -(-need // TERM_BUCKET) * TERM_BUCKET)
    const = {'N': N, 'dt': p['dt'], 'vehicle': p['vehicle'], 'weights': p['weights'],
             'bounds': p['bounds'], 'nt': nt, 'stop': _has_stop(p), 'rti': bool(rti),
             'reg': REGULARIZE, 'qp': QP_SOLVER, 'cond_N': _cond_n(N), 'rates': _rates(p), 'version': 4}
    digest = hashlib.sha1(json.dumps(const, sort_keys=True).encode()).hexdigest()[:10]
    name = 'coop_N%d_t%d_%s_%s_%s' % (N, nt, 'stop' if const['stop'] else 'free',
                                      'rti' if rti else 'sqp', digest)
    return name, nt, const


def get_solver(p, rti=False, build_dir=DEFAULT_BUILD_DIR, verbose=False):
    """The acados solver for p's shape: generated and compiled once, then reused."""
    name, nt, const = _shape(p, rti)
    if name in _SOLVERS:
        return _SOLVERS[name][0], nt, 0.0
    export_dir = os.path.join(os.path.abspath(build_dir), name)
    json_file = os.path.join(export_dir, name + '.json')
    lib = os.path.join(export_dir, 'libacados_ocp_solver_%s.so' % name)
    ocp = _build_ocp(name, const['N'], const['dt'], const['vehicle'], const['weights'],
                     const['bounds'], nt, const['stop'], rti, export_dir, const['rates'])
    t0 = time.time()
    if not (os.path.isfile(lib) and os.path.isfile(json_file)):
        if os.path.isdir(export_dir):
            shutil.rmtree(export_dir)
        os.makedirs(export_dir)
        cwd = os.getcwd()
        os.chdir(export_dir)   # acados writes some files relative to cwd
        try:
            AcadosOcpSolver.generate(ocp, json_file=json_file)
            env = dict(os.environ)
            env['LDFLAGS'] = '-Wl,-rpath-link,%s' % ACADOS_LIB_DIR   # libqpOASES_e.so.3.1 at link time
            r = subprocess.run(['make', 'ocp_shared_lib'], cwd=export_dir, env=env,
                               capture_output=True, text=True)
            with open(os.path.join(export_dir, 'build.log'), 'w') as fh:
                fh.write(r.stdout + r.stderr)
            if r.returncode != 0 or not os.path.isfile(lib):
                raise RuntimeError('building %s failed, see %s/build.log:\n%s' % (name, export_dir, r.stderr[-3000:]))
        finally:
            os.chdir(cwd)
        build_s = time.time() - t0
    else:
        build_s = 0.0
    with open(os.devnull, 'w') as devnull:   # the wrapper prints 'acados was compiled without OpenMP.'
        old = os.dup(1)
        sys.stdout.flush()
        os.dup2(devnull.fileno(), 1)
        try:
            solver = AcadosOcpSolver(ocp, json_file=json_file, build=False, generate=False, verbose=verbose)
        finally:
            sys.stdout.flush()
            os.dup2(old, 1)
            os.close(old)
    _SOLVERS[name] = (solver, build_s)
    return solver, nt, build_s


class AcadosPeer:
    """One OCP instance on an acados solver of its shape (built once per shape)."""

    def __init__(self, p, rti=False, build_dir=DEFAULT_BUILD_DIR, init_bound_multipliers=True):
        self.p = p
        self.rti = rti
        N = self.N = p['N']
        m = p['vehicle']['mass']
        b = p['bounds']
        self.windows = _windows(p)
        self.solver, self.nt, self.build_s = get_solver(p, rti, build_dir)
        self.shape = _shape(p, rti)[0]
        self.J = objective_function(p, self.windows)
        self.W_s = p['weights']['distance']
        # Per-stage data.
        self.params = [np.array(_stage_params(p, self.windows[k], self.nt)) for k in range(N)]
        v_des_k = p.get('v_des_k') or [p['v_des']] * N
        for k in range(N):
            self.params[k][9 + 3 * self.nt:] = [v_des_k[k], p['rb_upper'][k], p['rb_lower'][k]]
        self.params.append(self.params[-1].copy())   # terminal cost does not use it
        self.has_stop = _has_stop(p)
        self.ubx = []
        self.lbx = []
        for kk in range(1, N + 1):
            ub_v = b['max_speed']
            if p.get('max_speeds'):
                ub_v = min(b['max_speed'], p['max_speeds'][kk - 1])
            if self.has_stop:
                self.lbx.append(np.array([0.0, p['x0'][4] - S_LOWER_MARGIN]))
                # The stop binds nodes 1..max_s_nodes (a red's latest end inside
                # the horizon); beyond them the s bound is as far as the lower one.
                binds = kk <= p.get('max_s_nodes', N)
                s_ub = max(p['max_s'], p['x0'][4]) if binds else p['x0'][4] + S_LOWER_MARGIN
                self.ubx.append(np.array([ub_v, s_ub]))
            else:
                self.lbx.append(np.array([0.0]))
                self.ubx.append(np.array([ub_v]))
        self.x0 = np.array(list(p['x0']) + [p['u_prev'][0], p['u_prev'][1] / m])
        # Initial guess from p['start'] (z = [x_0, u_0, ..., x_N], F_D in N).
        z = np.array(p['start'], dtype=float)
        self.scale = np.ones(7 * N + 5)
        self.scale[6:7 * N:7] = 1.0 / m
        zs = z * self.scale
        self.u_init = [zs[7 * k + 5:7 * k + 7].copy() for k in range(N)]
        self.x_init = []
        for k in range(N + 1):
            prev = self.x0[5:7] if k == 0 else self.u_init[k - 1]
            self.x_init.append(np.concatenate([zs[7 * k:7 * k + 5], prev]))
        self.x_init[0] = self.x0.copy()
        # Multipliers. This acados' discrete-dynamics residual is Phi(x_k, u_k) - x_{k+1}
        # with the Lagrangian f + pi'(Phi - x_{k+1}) (checked: from Ipopt's optimal
        # (z, lam_g) the first SQP iteration is already stationary with pi = -lam_g,
        # not with +lam_g). Ipopt's lambda belongs to g = x_{k+1} - Phi: pi = -lambda.
        self.pi_init = [np.zeros(7) for _ in range(N)]
        self.lam_init = None
        self.rate_mult = np.zeros((N, 2))   # Ipopt's multipliers of the input-step rows, acados' units
        if p['warm']:
            lam = np.array(p['lambda'])
            if len(lam) == 7 * N:
                self.rate_mult = lam[5 * N:].reshape(N, 2) * np.array([1.0, m])
            a_delta = p['weights']['steering_rate'] / p['dt']
            a_force_s = p['weights']['accel_rate'] / p['dt']   # a_force m^2 on F/m
            for k in range(N):
                self.pi_init[k][:5] = -lam[5 * k:5 * k + 5]
                if k + 1 < N:
                    # The augmented components x_{k+1}[5:7] = u_k enter only stage k+1's
                    # comfort term: stationarity in x_{k+1}[5:7] gives
                    # pi = d l_{k+1} / d prev = -2 a (u_{k+1} - u_k).
                    # The input-step row of stage k+1 (u_{k+1} - prev) adds -mu there.
                    du = self.u_init[k + 1] - self.u_init[k]
                    self.pi_init[k][5] = -2 * a_delta * du[0] - self.rate_mult[k + 1][0]
                    self.pi_init[k][6] = -2 * a_force_s * du[1] - self.rate_mult[k + 1][1]
            if init_bound_multipliers and 'z_lower' in p:
                self.lam_init = self._bound_multipliers(np.array(p['z_lower']), np.array(p['z_upper']))

    def _bound_multipliers(self, zl, zu):
        """acados lam per stage, [lbu lbx lg ubu ubx ug] order, from Ipopt's z_L, z_U
        (a bound multiplier scales with 1/scale) and the input-step rows' multipliers."""
        N = self.N
        zl, zu = zl / self.scale, zu / self.scale
        out = []
        for k in range(N + 1):
            lb, ub = [], []
            if k < N:
                lb += list(zl[7 * k + 5:7 * k + 7])
                ub += list(zu[7 * k + 5:7 * k + 7])
            if k == 0:   # x_0 fixed: all 7 states bounded; its multipliers are left at zero
                lb += [0.0] * 7
                ub += [0.0] * 7
            else:
                idx = [3, 4] if self.has_stop else [3]
                lb += [zl[7 * k + i] for i in idx]
                ub += [zu[7 * k + i] for i in idx]
            if k < N:
                mu = self.rate_mult[k]
                lb += list(np.maximum(0.0, -mu))
                ub += list(np.maximum(0.0, mu))
            out.append(np.array(lb + ub))
        return out

    def _load(self):
        """Set this problem's parameters, bounds and initial guess (untimed)."""
        s = self.solver
        N = self.N
        s.reset()
        s.constraints_set(0, 'lbx', self.x0)
        s.constraints_set(0, 'ubx', self.x0)
        for k in range(N + 1):
            s.set(k, 'p', self.params[k])
            s.set(k, 'x', self.x_init[k])
            if k >= 1:
                s.constraints_set(k, 'lbx', self.lbx[k - 1])
                s.constraints_set(k, 'ubx', self.ubx[k - 1])
            if k < N:
                s.set(k, 'u', self.u_init[k])
                s.set(k, 'pi', self.pi_init[k])
            if self.lam_init is not None:
                s.set(k, 'lam', self.lam_init[k])

    def z(self):
        """acados' iterate as casadi_peer's z (F_D / m)."""
        s = self.solver
        z = np.zeros(7 * self.N + 5)
        for k in range(self.N + 1):
            z[7 * k:7 * k + 5] = s.get(k, 'x')[:5]
            if k < self.N:
                z[7 * k + 5:7 * k + 7] = s.get(k, 'u')
        return z

    def solve(self):
        """Returns (acados time_tot in ms, SQP iterations, objective J at acados'
        solution, converged). For SQP-RTI: one iteration from the start."""
        self._load()
        status = self.solver.solve()
        s = self.solver
        ms = 1e3 * float(s.get_stats('time_tot')[0])
        it = 1 if self.rti else int(s.get_stats('sqp_iter')[0])
        zsol = self.z()
        J, g = self.J(zsol)
        g = np.array(g).ravel()[:5 * self.N]   # the dynamics rows (the input steps follow)
        self.last = {
            'status': int(status), 'z': zsol, 'defect': float(np.max(np.abs(g))),
            'acados_cost': float(s.get_cost()) + self.W_s * zsol[4],
            'residuals': [float(r) for r in s.get_residuals()],
            'in_windows': all(lo_s <= zsol[7 * k + 4] and zsol[7 * (k + 1) + 4] < hi_s
                              for k, (_, _, lo_s, hi_s) in enumerate(self.windows)),
        }
        converged = (status == 0) if not self.rti else (status in (0, 2))
        return ms, it, float(J), bool(converged)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--problems', required=True, help='problems.json from planner_bench --export')
    ap.add_argument('--rti', action='store_true', help='SQP-RTI: one SQP iteration per call')
    ap.add_argument('--reps', type=int, default=20)
    ap.add_argument('--out', help='write results as JSON here')
    ap.add_argument('--build-dir', default=DEFAULT_BUILD_DIR)
    ap.add_argument('--cases', nargs='*', help='only these problem names')
    ap.add_argument('--drop-first', action='store_true', help='one more solve per case, the first not counted')
    a = ap.parse_args(argv)
    with open(a.problems) as f:
        problems = json.load(f)
    if a.cases:
        problems = [p for p in problems if p['name'] in a.cases]
    results = {}
    for p in problems:
        peer = AcadosPeer(p, rti=a.rti, build_dir=a.build_dir)
        runs = [peer.solve() for _ in range(max(1, a.reps) + (1 if a.drop_first else 0))]
        if a.drop_first:
            runs = runs[1:]
        ms = float(np.median([r[0] for r in runs]))
        _, it, obj, ok = runs[-1]
        same = all(r[1] == it and r[2] == obj for r in runs)
        results[p['name']] = {
            'ms_median': ms, 'ms_min': float(min(r[0] for r in runs)), 'ms_all': [r[0] for r in runs],
            'iterations': it,
            'objective': obj, 'converged': ok, 'status': peer.last['status'],
            'in_windows': peer.last['in_windows'], 'defect': peer.last['defect'],
            'acados_cost_plus_Ws_s0': peer.last['acados_cost'], 'residuals': peer.last['residuals'],
            'repeatable': same, 'shape': peer.shape, 'build_s': peer.build_s, 'rti': a.rti,
        }
        if a.rti:
            state = 'RTI step ok' if ok else 'RTI step FAILED (status %d)' % peer.last['status']
            state += ', dynamics defect %.1e' % peer.last['defect']
        else:
            state = 'converged' if ok else 'NOT converged (status %d)' % peer.last['status']
        print('%-22s %9.3f ms %4d it  %.12f  %s%s' % (
            p['name'], ms, it, obj, state,
            '' if peer.last['in_windows'] else '  LEFT SPLINE WINDOWS'), flush=True)
    if a.out:
        with open(a.out, 'w') as f:
            json.dump(results, f, indent=1)


if __name__ == '__main__':
    main()
