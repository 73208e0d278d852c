"""The CasADi + Ipopt peer of coopdrive's planner: the identical OCP.

Same dynamics (eq. 11 in the same atan-free form), same RK4 step with the
Lagrange integrand as a sixth state (eq. 7, 12, 13), same comfort terms,
Mayer term (eq. 14), bounds (with the per-node speed bound of the lateral
comfort rule and the stop point), v_des per interval, N, dt, start point,
duals and Ipopt options: every field of OcpInstance the planner's NLP reads.
The centre line is the very spline coopdrive fits. SX has no table lookup
by a symbolic index, so for each shooting interval the cubic pieces around
that interval's start guess are written exactly in the truncated-power basis
    p(s) = p_0(s - k_0) + sum_j (d_j - d_{j-1}) max(0, s - k_j)^3,
which equals the C2 piecewise cubic on [k_0, k_last) and is twice
differentiable. After each solve the peer checks that every node stayed in
its interval's window; otherwise the benchmark says it is not the same
problem. (A window over the whole horizon is exact too, but costs CasADi
O(knots) per evaluation: not the peer at its best.)

The drive force enters as F_D / m, the variable change that coopdrive's
user scaling (x_scaling = 1/m on F_D) makes inside Ipopt; objective and
constraints are unscaled on both sides.

CasADi at its best (BENCHMARKS.md): SX expressions throughout, nlpsol built
once per problem outside the timed loop, only the solve call timed.
"""
import casadi as ca
import numpy as np


def spline_expr(sp, s, comp, lo, hi):
    """Segments lo..hi of the exported spline as one truncated-power expression."""
    k = sp['knots']
    c = sp[comp]
    h = s - k[lo]
    val = c['a'][lo] + h * (c['b'][lo] + h * (c['c'][lo] + h * c['d'][lo]))
    dval = c['b'][lo] + h * (2 * c['c'][lo] + 3 * h * c['d'][lo])
    for j in range(lo + 1, hi + 1):
        jump = c['d'][j] - c['d'][j - 1]
        t = ca.fmax(0, s - k[j])
        val = val + jump * t * t * t
        dval = dval + 3 * jump * t * t
    return val, dval


# The OCP's expressions, shared by this peer and coopdrive_tools.bench.acados_peer (which
# imports them): one definition of the problem both peers solve.

def windows(p):
    """(lo, hi, s_lo, s_hi) per interval: the knots around the interval's start
    guess that its spline expression carries, and the s range they are exact on."""
    sp = p['spline']
    knots = np.array(sp['knots'])
    ends = np.append(knots[1:], sp['window_end'])
    start = np.array(p['start'])
    s0 = start[4]
    out = []
    for k in range(p['N']):
        s_a, s_b = start[7 * k + 4], start[7 * (k + 1) + 4]
        margin = 8.0 + 0.15 * (s_b - s0)
        lo = max(0, int(np.searchsorted(knots, s_a - margin, side='right')) - 1)
        hi = min(len(knots) - 1, int(np.searchsorted(knots, s_b + margin, side='right')) - 1)
        out.append((lo, hi, knots[lo] if lo > 0 else -np.inf,
                    ends[hi] if hi < len(knots) - 1 else sp['window_end']))
    return out


def vehicle_rhs(v, delta, force):
    """eq. 11 in coopdrive's atan-free form, the input held over the interval: x -> dx/dt."""
    m = v['mass']
    L = v['lf'] + v['lr']
    f_roll = v['rolling'] * m * v['gravity']
    k_drag = 0.5 * v['air_density'] * v['drag_area']
    tan_d = ca.tan(delta)
    t = (v['lr'] / L) * tan_d
    inv_norm = 1 / ca.sqrt(1 + t * t)
    yaw_gain = inv_norm * tan_d / L

    def f(x):
        c, s_ = ca.cos(x[2]), ca.sin(x[2])
        vv = x[3]
        return [vv * (c - t * s_) * inv_norm, vv * (s_ + t * c) * inv_norm, vv * yaw_gain,
                (force - (f_roll + k_drag * vv * vv)) / m, vv]
    return f


def lagrange_integrand(w, spline_xy, v_des, rb_up, rb_lo):
    """The Lagrange integrand of eq. 12, 13, given s -> ((c_x, dc_x), (c_y, dc_y))."""
    def integrand(x):
        (cx, dcx), (cy, dcy) = spline_xy(x[4])
        norm = ca.sqrt(dcx * dcx + dcy * dcy)
        alpha = ((x[1] - cy) * dcx - (x[0] - cx) * dcy) / norm
        e_u = ca.fmax(0, alpha - rb_up)
        e_l = ca.fmax(0, rb_lo - alpha)
        dv = x[3] - v_des
        return (w['centre_line'] * alpha * alpha + w['offset'] * (e_u * e_u * e_u + e_l * e_l * e_l)
                + w['velocity'] * dv * dv)
    return integrand


def rk4_interval(f, integrand, xs, dt):
    """One RK4 step of [f; integrand] from [xs; 0] (eq. 7): (next 5 states, L_k)."""
    def faug(x):
        return f(x) + [integrand(x)]
    z0 = list(xs) + [0]
    k1 = faug(z0)
    k2 = faug([z0[i] + 0.5 * dt * k1[i] for i in range(5)])
    k3 = faug([z0[i] + 0.5 * dt * k2[i] for i in range(5)])
    k4 = faug([z0[i] + dt * k3[i] for i in range(5)])
    out = [z0[i] + dt / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]) for i in range(6)]
    return out[:5], out[5]


def objective_and_defects(p, wins, z):
    """The exported problem on z = [x_0, u_0, ..., x_N] (F_D scaled by 1/m):
    its objective J (Lagrange + comfort + Mayer terms), the dynamics defects
    x_{k+1} - Phi(x_k, u_k) (5 N expressions), then the input steps
    u_k - u_{k-1} [rad, N] (2 N, bounded by rate_lower / rate_upper), in
    OcpNlp's row order."""
    N, dt = p['N'], p['dt']
    v, w, sp = p['vehicle'], p['weights'], p['spline']
    m = v['mass']
    v_des_k = p.get('v_des_k') or [p['v_des']] * N  # eq. 13 with the planner's stop / slow-down ramp
    a_delta = w['steering_rate'] / dt
    a_force = w['accel_rate'] / (m * m * dt)
    prev_d, prev_f = p['u_prev'][0], p['u_prev'][1] / m  # scaled force F_D / m
    J = 0
    g = []
    steps = []
    for k in range(N):
        x = [z[7 * k + i] for i in range(5)]
        delta, fs = z[7 * k + 5], z[7 * k + 6]
        lo, hi = wins[k][0], wins[k][1]
        f = vehicle_rhs(v, delta, fs * m)
        integrand = lagrange_integrand(
            w, lambda s, lo=lo, hi=hi: (spline_expr(sp, s, 'x', lo, hi), spline_expr(sp, s, 'y', lo, hi)),
            v_des_k[k], p['rb_upper'][k], p['rb_lower'][k])
        nxt, Lk = rk4_interval(f, integrand, x, dt)
        g += [z[7 * (k + 1) + i] - nxt[i] for i in range(5)]
        dd, df = delta - prev_d, (fs - prev_f) * m
        steps += [dd, df]
        J = J + Lk + a_delta * dd * dd + a_force * df * df
        prev_d, prev_f = delta, fs
    J = J - w['distance'] * (z[7 * N + 4] - z[4])
    return J, g + steps


class Peer:
    """One OCP instance as a CasADi nlpsol, built once."""

    def __init__(self, p, jit=False, tol=None):
        """tol: Ipopt's tol instead of the exported one (the bench's untimed reference
        solve, tight enough that its objective is the problem's optimum to ~1e-10)."""
        self.p = p
        N = p['N']
        b = p['bounds']
        m = p['vehicle']['mass']
        self.N = N
        nz = 7 * N + 5
        z = ca.SX.sym('z', nz)
        self.windows = windows(p)
        J, g = objective_and_defects(p, self.windows, z)
        nlp = {'x': z, 'f': J, 'g': ca.vertcat(*g)}
        ip = p['ipopt']
        self.base_opts = {
            'ipopt.tol': ip['tol'], 'ipopt.max_iter': ip['max_iter'], 'ipopt.print_level': 0,
            'ipopt.sb': 'yes', 'ipopt.linear_solver': ip['linear_solver'],
            'ipopt.hessian_approximation': 'exact' if ip['hessian'] == 'exact' else 'limited-memory',
            'ipopt.nlp_scaling_method': 'none', 'print_time': False, 'record_time': True,
        }
        for name, val in ip['options'].items():  # the same extra options as coopdrive's
            for conv in (int, float, str):
                try:
                    self.base_opts['ipopt.' + name] = conv(val)
                    break
                except ValueError:
                    continue
        if tol is not None:
            self.base_opts.update({'ipopt.tol': tol, 'ipopt.max_iter': max(ip['max_iter'], 500)})
        if p['warm']:
            self.base_opts.update({
                'ipopt.warm_start_init_point': 'yes',
                'ipopt.warm_start_bound_push': ip['warm_start_bound_push'],
                'ipopt.warm_start_mult_bound_push': ip['warm_start_mult_bound_push'],
                'ipopt.mu_init': ip['warm_mu_init'],
            })
        if jit:  # the derivatives compiled to machine code (CasADi at its best; gcc, -O2)
            self.base_opts.update({'jit': True, 'compiler': 'shell',
                                   'jit_options': {'flags': ['-O2'], 'verbose': False}})
        self.solver = ca.nlpsol('peer', 'ipopt', nlp, self.base_opts)
        # Bounds, identical to OcpNlp::get_bounds_info (force scaled by 1/m).
        inf = np.inf
        lbx, ubx = -inf * np.ones(nz), inf * np.ones(nz)
        for kk in range(N + 1):
            if kk == 0:
                lbx[0:5] = ubx[0:5] = p['x0']
            else:
                lbx[7 * kk + 3], ubx[7 * kk + 3] = 0.0, b['max_speed']
                if p.get('max_speeds'):  # the lateral comfort bound, per node 1..N
                    ubx[7 * kk + 3] = min(b['max_speed'], p['max_speeds'][kk - 1])
                if p.get('max_s', 1e300) < 1e299 and kk <= p.get('max_s_nodes', N):  # a stop point, on nodes 1..max_s_nodes
                    ubx[7 * kk + 4] = max(p['max_s'], p['x0'][4])
            if kk < N:
                lbx[7 * kk + 5], ubx[7 * kk + 5] = -b['max_steering'], b['max_steering']
                lbx[7 * kk + 6], ubx[7 * kk + 6] = b['min_drive_force'] / m, b['max_drive_force'] / m
        self.lbx, self.ubx = lbx, ubx
        self.scale = np.ones(nz)
        self.scale[6:7 * N:7] = 1.0 / m  # z_casadi = scale * z_coopdrive
        self.x0 = np.array(p['start']) * self.scale
        # Rows: 5 N dynamics (= 0), then the 2 N input steps in their bounds.
        lbg, ubg = np.zeros(7 * N), np.zeros(7 * N)
        rl, ru = p.get('rate_lower', [-1e300] * 2), p.get('rate_upper', [1e300] * 2)
        for kk in range(N):
            for i in range(2):
                lbg[5 * N + 2 * kk + i] = rl[i] if rl[i] > -1e299 else -inf
                ubg[5 * N + 2 * kk + i] = ru[i] if ru[i] < 1e299 else inf
        self.args = {'x0': self.x0, 'lbx': lbx, 'ubx': ubx, 'lbg': lbg, 'ubg': ubg}
        if p['warm']:
            self.args['lam_g0'] = np.array(p['lambda'])
            # CasADi's lam_x = z_U - z_L; a bound multiplier scales with 1/scale.
            self.args['lam_x0'] = (np.array(p['z_upper']) - np.array(p['z_lower'])) / self.scale
    def solve(self):
        """Returns (wall ms of the solve as CasADi measures it, iterations,
        objective, converged, in_windows: every node inside its spline window)."""
        r = self.solver(**self.args)
        st = self.solver.stats()
        zsol = np.array(r['x']).ravel()
        in_windows = all(lo_s <= zsol[7 * k + 4] and zsol[7 * (k + 1) + 4] < hi_s
                         for k, (_, _, lo_s, hi_s) in enumerate(self.windows))
        return (1e3 * st['t_wall_total'], int(st['iter_count']), float(r['f']),
                bool(st['success']), in_windows)
