/* The co-simulation step's plain-float arithmetic outside SUMO, compiled (see cosim/_step.pyi).
 *
 * Each function is a line-by-line port of a Python function, kept as the fallback and the reference:
 *
 *   single_track   cosim.dynamics._step_py        (the single-track model, one world step)
 *   contacts       cosim.collisions.check_contacts (gaps, contacts, time-to-collision)
 *   sectors        cosim.sensors.opponent_sectors  (TORCS's 36 opponent sectors)
 *   nearby         cosim.world.World._nearby       (body-frame positions / velocities of close vehicles)
 *   walk           cosim.geometry.Track._walk      (the local projection walk)
 *   neighbours     cosim.session.SumoSession._neighbours_py (the context subscription's vehicles)
 *   observation    cosim.observation.observation_vector (a policy's observation of built-in sensors)
 *   apf_sums       agents.apf.apf_paper's loop (the paper's sector sums)
 *   record         a frozen dataclass's __init__ (cosim.records)
 *
 * The results are bit-identical to the Python ones (tested on random and recorded inputs): the same
 * operations in the same order, contraction to FMA disabled, Python's own semantics ported where C's
 * differ (math.hypot, float % and //, min/max argument order). Inputs the port does not cover (a
 * non-finite value, a touching pair of bodies) make a function return None: the caller then runs the
 * Python version, so every edge case behaves exactly as before.
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <float.h>
#include <structmember.h>
#include <math.h>

#if defined(__GNUC__) || defined(__clang__)
#pragma STDC FP_CONTRACT OFF
#endif

/* ------------------------------------------------------------------------------------------ Python's float */

/* math.hypot(x, y) of CPython (Modules/mathmodule.c vector_norm, n = 2): not C's hypot, which rounds
 * differently in about 0.6 % of cases. */
typedef struct {
    double hi, lo;
} dl;

static inline dl dl_fast_sum(double a, double b) {
    double x = a + b;
    dl r = {x, (a - x) + b};
    return r;
}

static inline dl dl_mul(double x, double y) {
    double z = x * y;
    dl r = {z, fma(x, y, -z)};
    return r;
}

static double vector_norm2(double a, double b) {
    double vec[2], mx, x, h, scale, csum = 1.0, frac1 = 0.0, frac2 = 0.0;
    dl pr, sm;
    int max_e;
    a = fabs(a);
    b = fabs(b);
    if (isnan(a) || isnan(b)) {
        return (isinf(a) || isinf(b)) ? INFINITY : NAN;
    }
    mx = a > b ? a : b;
    if (isinf(mx)) {
        return mx;
    }
    if (mx == 0.0) {
        return mx;
    }
    vec[0] = a;
    vec[1] = b;
    frexp(mx, &max_e);
    if (max_e < -1023) {
        return DBL_MIN * vector_norm2(a / DBL_MIN, b / DBL_MIN);
    }
    scale = ldexp(1.0, -max_e);
    for (int i = 0; i < 2; i++) {
        x = vec[i] * scale;
        pr = dl_mul(x, x);
        sm = dl_fast_sum(csum, pr.hi);
        csum = sm.hi;
        frac1 += pr.lo;
        frac2 += sm.lo;
    }
    h = sqrt(csum - 1.0 + (frac1 + frac2));
    pr = dl_mul(-h, h);
    sm = dl_fast_sum(csum, pr.hi);
    csum = sm.hi;
    frac1 += pr.lo;
    frac2 += sm.lo;
    x = csum - 1.0 + (frac1 + frac2);
    h += x / (2.0 * h);
    return h / scale;
}

#define py_hypot vector_norm2

/* Python's float floor division and modulo (Objects/floatobject.c _float_div_mod), wx != 0 */
static void py_divmod(double vx, double wx, double *floordiv, double *mod) {
    double div;
    *mod = fmod(vx, wx);
    div = (vx - *mod) / wx;
    if (*mod) {
        if ((wx < 0) != (*mod < 0)) {
            *mod += wx;
            div -= 1.0;
        }
    } else {
        *mod = copysign(0.0, wx);
    }
    if (div) {
        *floordiv = floor(div);
        if (div - *floordiv > 0.5) {
            *floordiv += 1.0;
        }
    } else {
        *floordiv = copysign(0.0, vx / wx);
    }
}

static inline double py_mod(double vx, double wx) {
    double mod = fmod(vx, wx);
    if (mod) {
        if ((wx < 0) != (mod < 0)) {
            mod += wx;
        }
    } else {
        mod = copysign(0.0, wx);
    }
    return mod;
}

/* Python's min(a, b) / max(a, b): the first argument unless the second is strictly smaller / larger */
static inline double py_min(double a, double b) { return b < a ? b : a; }
static inline double py_max(double a, double b) { return b > a ? b : a; }

/* a sequence of floats (tuple or list) into buf[n]; -1 with an exception set, 1 when a value is not finite */
static int read_floats(PyObject *seq, double *buf, Py_ssize_t n) {
    PyObject *fast = PySequence_Fast(seq, "a sequence of floats is required");
    int bad = 0;
    if (fast == NULL) {
        return -1;
    }
    if (PySequence_Fast_GET_SIZE(fast) != n) {
        Py_DECREF(fast);
        PyErr_SetString(PyExc_ValueError, "sequences of unequal length");
        return -1;
    }
    PyObject **items = PySequence_Fast_ITEMS(fast);
    for (Py_ssize_t i = 0; i < n; i++) {
        double v = PyFloat_AsDouble(items[i]);
        if (v == -1.0 && PyErr_Occurred()) {
            Py_DECREF(fast);
            return -1;
        }
        buf[i] = v;
        bad |= !isfinite(v);
    }
    Py_DECREF(fast);
    return bad;
}

/* ------------------------------------------------------------------------------------------ single_track */
/* The packed VehicleParams (cosim.dynamics._packed): the scalars P_*, then n_curve, curve rpm[n], curve
 * nm[n], n_gears, ratios[n_gears]. */
enum {
    P_MASS, P_IZ, P_WB, P_LF, P_TRACK, P_RW, P_CF, P_CR, P_LONG_SLIP, P_MU, P_PEAK_LONG, P_MAX_STEER,
    P_STEER_RATE, P_ENGINE_BRAKE, P_ENGINE_INERTIA, P_WHEEL_INERTIA, P_FINAL_DRIVE, P_EFFICIENCY, P_RPM_IDLE,
    P_RPM_LAUNCH, P_RPM_DOWN, P_RPM_UP, P_RPM_RED, P_BRAKE_DECEL, P_BRAKE_BIAS, P_CD, P_AREA, P_RHO, P_ROLL,
    P_N_SCALARS
};

#define GRAVITY 9.81
#define V_KIN 2.0
#define V_DYN 5.0
#define MAX_SUBSTEP 0.025
#define SPIN_EPS 0.05

static double fiala(double stiffness, double tan_alpha, double fmax) {
    double z = stiffness * tan_alpha;
    if (z >= 3.0 * fmax) {
        return fmax;
    }
    if (z <= -3.0 * fmax) {
        return -fmax;
    }
    return z - z * fabs(z) / (3.0 * fmax) + z * z * z / (27.0 * fmax * fmax);
}

static Py_ssize_t bisect_right(const double *a, Py_ssize_t n, double x) {
    Py_ssize_t lo = 0, hi = n;
    while (lo < hi) {
        Py_ssize_t mid = (lo + hi) / 2;
        if (x < a[mid]) {
            hi = mid;
        } else {
            lo = mid + 1;
        }
    }
    return lo;
}

/* single_track(params, x, y, yaw, vx, vy, yaw_rate, gear, w0, w1, w2, w3, steer_angle, steer_cmd, accel_cmd,
 * dt) -> (x, y, yaw, vx, vy, yaw_rate, gear, rpm, (w0, w1, w2, w3), steer_angle) or None */
static PyObject *single_track(PyObject *self, PyObject *args) {
    Py_buffer pb;
    double st[12], steer_cmd, accel_cmd, dt;
    int gear_in;
    (void)self;
    if (!PyArg_ParseTuple(args, "y*ddddddidddddddd", &pb, &st[0], &st[1], &st[2], &st[3], &st[4], &st[5],
                          &gear_in, &st[6], &st[7], &st[8], &st[9], &st[10], &steer_cmd, &accel_cmd, &dt)) {
        return NULL;
    }
    const double *P = (const double *)pb.buf;
    Py_ssize_t np_ = pb.len / (Py_ssize_t)sizeof(double);
    Py_ssize_t n_curve = np_ > P_N_SCALARS ? (Py_ssize_t)P[P_N_SCALARS] : 0;
    Py_ssize_t i_gears = P_N_SCALARS + 1 + 2 * n_curve;
    if (n_curve < 1 || i_gears >= np_ || i_gears + 1 + (Py_ssize_t)P[i_gears] != np_) {
        PyBuffer_Release(&pb);
        PyErr_SetString(PyExc_ValueError, "single_track: malformed packed parameters");
        return NULL;
    }
    int bad = !(dt > 0.0 && dt < 1e6);
    for (int k = 0; k < 11; k++) {
        bad |= !isfinite(st[k]);
    }
    if (bad) {
        PyBuffer_Release(&pb);
        Py_RETURN_NONE;
    }
    const double *curve_rpm = P + P_N_SCALARS + 1, *curve_nm = curve_rpm + n_curve;
    const Py_ssize_t n_ratios = (Py_ssize_t)P[i_gears];
    const double *ratios = P + i_gears + 1;

    if (!(-1e300 < steer_cmd && steer_cmd < 1e300)) {
        steer_cmd = 0.0;
    }
    if (!(-1e300 < accel_cmd && accel_cmd < 1e300)) {
        accel_cmd = 0.0;
    }
    steer_cmd = steer_cmd > 1.0 ? 1.0 : (steer_cmd < -1.0 ? -1.0 : steer_cmd);
    accel_cmd = accel_cmd > 1.0 ? 1.0 : (accel_cmd < -1.0 ? -1.0 : accel_cmd);
    const int n = (int)(dt / MAX_SUBSTEP - 1e-9) + 1;
    const double h = dt / n;

    const double m = P[P_MASS], iz = P[P_IZ], wb = P[P_WB], lf = P[P_LF];
    const double lr = wb - lf;
    const double rw = P[P_RW];
    const double half_track = 0.5 * P[P_TRACK];
    const double fz_f = m * GRAVITY * lr / wb;
    const double fz_r = m * GRAVITY * lf / wb;
    const double fmax_f = P[P_MU] * fz_f;
    const double fmax_r = P[P_MU] * fz_r;
    const double flong_f = P[P_PEAK_LONG] * fmax_f;
    const double flong_r = P[P_PEAK_LONG] * fmax_r;
    const double cf = P[P_CF], cr = P[P_CR];
    const double cxf = P[P_LONG_SLIP] * fz_f;
    const double cxr = P[P_LONG_SLIP] * fz_r;
    const double kappa_peak_r = flong_r / cxr;
    const double drag_k = 0.5 * P[P_RHO] * P[P_CD] * P[P_AREA];
    const double f_roll = P[P_ROLL] * m * GRAVITY;
    const double throttle = accel_cmd > 0.0 ? accel_cmd : 0.0;
    const double brake = accel_cmd < 0.0 ? -accel_cmd : 0.0;
    const double f_brake = brake * m * P[P_BRAKE_DECEL];
    const double fb_f = py_min(f_brake * P[P_BRAKE_BIAS], flong_f);
    const double fb_r = py_min(f_brake * (1.0 - P[P_BRAKE_BIAS]), flong_r);
    const double delta_target = steer_cmd * P[P_MAX_STEER];
    const double ddelta = P[P_STEER_RATE] * h;
    const double rpm_idle = P[P_RPM_IDLE], rpm_redline = P[P_RPM_RED];
    const double rpm_clutch = rpm_idle + throttle * (P[P_RPM_LAUNCH] - rpm_idle);
    const double engine_drag = (1.0 - throttle) * P[P_ENGINE_BRAKE];
    const double rpm_per_rad_s = 30.0 / M_PI;

    double omega_r = 0.5 * (st[8] + st[9]);
    Py_ssize_t gear = gear_in < 1 ? 1 : gear_in;
    if (gear > n_ratios) {
        gear = n_ratios;
    }
    double rpm_w = omega_r * ratios[gear - 1] * P[P_FINAL_DRIVE] * rpm_per_rad_s;
    if (rpm_w > P[P_RPM_UP] && gear < n_ratios) {
        gear += 1;
    } else if (gear > 1 && rpm_w < P[P_RPM_DOWN] && rpm_w * ratios[gear - 2] / ratios[gear - 1] < P[P_RPM_UP]) {
        gear -= 1;
    }
    const double ratio = ratios[gear - 1] * P[P_FINAL_DRIVE];
    const double rpm_per_omega = ratio * rpm_per_rad_s;
    const double force_per_torque = ratio * P[P_EFFICIENCY] / rw;
    const double inertia_r = P[P_ENGINE_INERTIA] * ratio * ratio + 2.0 * P[P_WHEEL_INERTIA];

    double x = st[0], y = st[1], yaw = st[2], vx = st[3], vy = st[4], r = st[5], delta = st[10];
    const double fx_f = vx > 0.0 ? -fb_f : 0.0;
    const double fy_cap_f = sqrt(py_max(fmax_f * fmax_f - fx_f * fx_f, 1e-6 * fmax_f * fmax_f));
    double rpm_e, sd = sin(delta), cd = cos(delta), td = sd / cd, fx_r = 0.0;

    for (int it = 0; it < n; it++) {
        if (delta != delta_target) {
            if (delta_target > delta + ddelta) {
                delta += ddelta;
            } else if (delta_target < delta - ddelta) {
                delta -= ddelta;
            } else {
                delta = delta_target;
            }
            sd = sin(delta);
            cd = cos(delta);
            td = sd / cd;
        }
        rpm_w = omega_r * rpm_per_omega;
        rpm_e = rpm_w > rpm_clutch ? rpm_w : rpm_clutch;
        double torque;
        if (rpm_e >= rpm_redline) {
            torque = 0.0;
        } else {
            Py_ssize_t i = bisect_right(curve_rpm, n_curve, rpm_e);
            double t_full;
            if (i <= 0) {
                t_full = curve_nm[0];
            } else if (i >= n_curve) {
                t_full = curve_nm[n_curve - 1];
            } else {
                const double r0 = curve_rpm[i - 1], t0 = curve_nm[i - 1];
                t_full = t0 + (curve_nm[i] - t0) * (rpm_e - r0) / (curve_rpm[i] - r0);
            }
            torque = throttle * t_full;
        }
        if (rpm_w >= rpm_idle) {
            torque -= engine_drag;
        }
        const double f_demand = torque * force_per_torque - fb_r;

        const double v_ground = vx > 0.0 ? vx : 0.0;
        const double omega_grip_max = v_ground * (1.0 + kappa_peak_r) / rw;
        if (f_demand > flong_r || omega_r > omega_grip_max + SPIN_EPS) {
            fx_r = flong_r;
            if (omega_r < omega_grip_max) {
                omega_r = omega_grip_max;
            }
            omega_r += h * (f_demand - fx_r) * rw / inertia_r;
            if (omega_r <= omega_grip_max) {
                omega_r = v_ground * (1.0 + fx_r / cxr) / rw;
            }
        } else {
            fx_r = f_demand > -flong_r ? f_demand : -flong_r;
            if (vx <= 0.0 && fx_r < 0.0) {
                fx_r = 0.0;
            }
            omega_r = v_ground * (1.0 + fx_r / cxr) / rw;
        }
        const double fy_cap_r = sqrt(py_max(fmax_r * fmax_r - fx_r * fx_r, 1e-6 * fmax_r * fmax_r));

        const double vxe = vx > V_KIN ? vx : V_KIN;
        const double q = vy + lf * r;
        const double num = td * vxe - q;
        const double den = vxe + td * q;
        const double fy_f = fiala(cf, den > 1e-3 ? num / den : (num > 0.0 ? 1e6 : -1e6), fy_cap_f);
        const double fy_r = fiala(cr, (lr * r - vy) / vxe, fy_cap_r);

        const double f_res = vx > 0.0 ? f_roll + drag_k * vx * vx : 0.0;
        const double fy_front_body = fx_f * sd + fy_f * cd;
        const double v_now = sqrt(vx * vx + vy * vy);
        const double w_tyre = v_now <= V_KIN ? 0.0 : (v_now >= V_DYN ? 1.0 : (v_now - V_KIN) / (V_DYN - V_KIN));
        const double ax = (fx_f * cd - w_tyre * fy_f * sd + fx_r - f_res) / m + vy * r;
        const double ay = (fy_front_body + fy_r) / m - vx * r;
        const double r_dyn = r + h * (lf * fy_front_body - lr * fy_r) / iz;
        const double vy_dyn = vy + h * ay;
        vx += h * ax;
        if (vx < 0.0) {
            vx = 0.0;
        }
        const double s2 = vx * vx + vy_dyn * vy_dyn;
        if (s2 >= V_DYN * V_DYN) {
            vy = vy_dyn;
            r = r_dyn;
        } else {
            const double r_kin = vx * td / wb;
            const double vy_kin = lr * r_kin;
            if (s2 <= V_KIN * V_KIN) {
                vy = vy_kin;
                r = r_kin;
            } else {
                const double w = (sqrt(s2) - V_KIN) / (V_DYN - V_KIN);
                vy = w * vy_dyn + (1.0 - w) * vy_kin;
                r = w * r_dyn + (1.0 - w) * r_kin;
            }
        }
        const double cy = cos(yaw), sy = sin(yaw);
        x += h * (vx * cy - vy * sy);
        y += h * (vx * sy + vy * cy);
        yaw += h * r;
    }
    PyBuffer_Release(&pb);
    if (!(isfinite(x) && isfinite(y) && isfinite(yaw) && isfinite(vx) && isfinite(vy) && isfinite(r))) {
        Py_RETURN_NONE; /* the Python version decides (math.remainder of inf raises) */
    }
    rpm_w = omega_r * rpm_per_omega;
    double rpm = rpm_w > rpm_clutch ? rpm_w : rpm_clutch;
    if (rpm > rpm_redline) {
        rpm = rpm_redline;
    }
    const double spin_f = 1.0 + fx_f / cxf;
    const double d_omega = r * half_track / rw;
    const double omega_f = vx * spin_f / rw;
    return Py_BuildValue("(ddddddnd(dddd)d)", x, y, remainder(yaw, 2.0 * M_PI), vx, vy, r, gear, rpm,
                         omega_f - d_omega * spin_f, omega_f + d_omega * spin_f, omega_r - d_omega,
                         omega_r + d_omega, delta);
}

/* ------------------------------------------------------------------------------------------ contacts */
#define HALF_PI (M_PI / 2)
#define NEAR_TOUCH_M 1e-6

typedef struct {
    double x[4], y[4];
} corners4;

static corners4 box_corners(double x, double y, double yaw, double length, double width) {
    const double c = cos(yaw), s = sin(yaw), hl = 0.5 * length, hw = 0.5 * width;
    corners4 k = {{x + c * hl - s * hw, x - c * hl - s * hw, x - c * hl + s * hw, x + c * hl + s * hw},
                  {y + s * hl + c * hw, y - s * hl + c * hw, y - s * hl - c * hw, y + s * hl - c * hw}};
    return k;
}

static inline double max4(double a, double b, double c, double d) { return py_max(py_max(py_max(a, b), c), d); }
static inline double min4(double a, double b, double c, double d) { return py_min(py_min(py_min(a, b), c), d); }

static int separated(const corners4 *a, const corners4 *b, const double ax[2][2]) {
    for (int k = 0; k < 2; k++) {
        const double ux = ax[k][0], uy = ax[k][1];
        double p[4], q[4];
        for (int j = 0; j < 4; j++) {
            p[j] = a->x[j] * ux + a->y[j] * uy;
            q[j] = b->x[j] * ux + b->y[j] * uy;
        }
        if (max4(p[0], p[1], p[2], p[3]) < min4(q[0], q[1], q[2], q[3]) ||
            max4(q[0], q[1], q[2], q[3]) < min4(p[0], p[1], p[2], p[3])) {
            return 1;
        }
    }
    return 0;
}

static void axes(double yaw, double out[2][2]) {
    out[0][0] = cos(yaw);
    out[0][1] = sin(yaw);
    out[1][0] = cos(yaw + HALF_PI);
    out[1][1] = sin(yaw + HALF_PI);
}

static double corner_gap(double dx, double dy, double ca, double sa, double ahl, double ahw, double cb, double sb,
                         double bhl, double bhw) {
    const double px = ca * dx + sa * dy, py = ca * dy - sa * dx;
    const double rc = cb * ca + sb * sa, rs = sb * ca - cb * sa;
    const double ux = rc * bhl, uy = rs * bhl, vx = -rs * bhw, vy = rc * bhw;
    const double qx[4] = {px + ux + vx, px - ux + vx, px - ux - vx, px + ux - vx};
    const double qy[4] = {py + uy + vy, py - uy + vy, py - uy - vy, py + uy - vy};
    double best = INFINITY;
    for (int j = 0; j < 4; j++) {
        const double ex = (qx[j] >= 0.0 ? qx[j] : -qx[j]) - ahl;
        const double ey = (qy[j] >= 0.0 ? qy[j] : -qy[j]) - ahw;
        const double d = py_hypot(ex > 0.0 ? ex : 0.0, ey > 0.0 ? ey : 0.0);
        if (d < best) {
            best = d;
        }
    }
    return best;
}

static double rect_gap(double dx, double dy, double ca, double sa, double ahl, double ahw, double cb, double sb,
                       double bhl, double bhw) {
    const double g1 = corner_gap(dx, dy, ca, sa, ahl, ahw, cb, sb, bhl, bhw);
    const double g2 = corner_gap(-dx, -dy, cb, sb, bhl, bhw, ca, sa, ahl, ahw);
    return g1 < g2 ? g1 : g2;
}

static int contact_type(double fwd, double left, double ehl, double ehw, double ohl, double ohw) {
    const double lon = fabs(fwd) / py_max(ehl + ohl, 1e-6);
    const double lat = fabs(left) / py_max(ehw + ohw, 1e-6);
    if (lon >= lat) {
        return fwd > 0 ? 0 : 1;
    }
    return 2;
}

#define MAX_NB 4096

/* contacts(ex, ey, eyaw, elen, ewid, ego_vx, ego_vy, xs, ys, yaws, speeds, lengths, widths, margin)
 *   -> (gaps, partner indices, partner rel speeds, partner type codes, best gap, best index, ttc) or None */
static PyObject *contacts(PyObject *self, PyObject *args) {
    double ex, ey, eyaw, elen, ewid, evx, evy, margin;
    PyObject *sx, *sy, *syaw, *sspd, *slen, *swid;
    (void)self;
    if (!PyArg_ParseTuple(args, "dddddddOOOOOOd", &ex, &ey, &eyaw, &elen, &ewid, &evx, &evy, &sx, &sy, &syaw,
                          &sspd, &slen, &swid, &margin)) {
        return NULL;
    }
    Py_ssize_t n = PyObject_Length(sx);
    if (n < 0) {
        return NULL;
    }
    if (n > MAX_NB || !(isfinite(ex) && isfinite(ey) && isfinite(eyaw) && isfinite(elen) && isfinite(ewid) &&
                        isfinite(evx) && isfinite(evy) && isfinite(margin))) {
        Py_RETURN_NONE;
    }
    double *buf = PyMem_Malloc(sizeof(double) * (size_t)(7 * n + 1));
    if (buf == NULL) {
        return PyErr_NoMemory();
    }
    double *X = buf, *Y = X + n, *YAW = Y + n, *SP = YAW + n, *LN = SP + n, *WD = LN + n, *GAP = WD + n;
    PyObject *seqs[6] = {sx, sy, syaw, sspd, slen, swid};
    double *dst[6] = {X, Y, YAW, SP, LN, WD};
    int bad = 0;
    for (int k = 0; k < 6; k++) {
        int rc = read_floats(seqs[k], dst[k], n);
        if (rc < 0) {
            PyMem_Free(buf);
            return NULL;
        }
        bad |= rc;
    }
    if (bad) {
        PyMem_Free(buf);
        Py_RETURN_NONE;
    }
    PyObject *partners = PyList_New(0), *rels = PyList_New(0), *types = PyList_New(0), *gaps = NULL, *out = NULL;
    if (partners == NULL || rels == NULL || types == NULL) {
        goto fail;
    }
    double best_gap = 200.0, ttc = INFINITY;
    Py_ssize_t best_i = -1;
    const double ego_half_diag = 0.5 * py_hypot(elen, ewid);
    corners4 ec;
    int have_ec = 0;
    double eax[2][2];
    axes(eyaw, eax);
    const double eca = eax[0][0], esa = eax[0][1];
    const double ehl = fabs(0.5 * elen), ehw = fabs(0.5 * ewid);
    for (Py_ssize_t i = 0; i < n; i++) {
        const double ox = X[i], oy = Y[i], oyaw = YAW[i], olen = LN[i], owid = WD[i];
        const double dx = ox - ex, dy = oy - ey;
        const double dist = py_hypot(dx, dy);
        const double reach = ego_half_diag + 0.5 * py_hypot(olen, owid);
        const double oc = cos(oyaw), os_ = sin(oyaw);
        const double rvx = SP[i] * oc - evx, rvy = SP[i] * os_ - evy;
        double gap;
        if (dist <= reach + margin) {
            gap = dist > reach + NEAR_TOUCH_M ? 1.0 : -1.0;
            if (gap < 0.0) {
                if (!have_ec) {
                    ec = box_corners(ex, ey, eyaw, elen, ewid);
                    have_ec = 1;
                }
                corners4 oc4 = box_corners(ox, oy, oyaw, olen, owid);
                double oax[2][2];
                axes(oyaw, oax);
                if (!(separated(&ec, &oc4, eax) || separated(&ec, &oc4, oax))) {
                    gap = 0.0;
                }
            }
            if (gap != 0.0) {
                gap = rect_gap(dx, dy, eca, esa, ehl, ehw, oc, os_, fabs(0.5 * olen), fabs(0.5 * owid));
                if (gap < NEAR_TOUCH_M) { /* (nearly) touching: the Python reference definition decides */
                    Py_DECREF(partners);
                    Py_DECREF(rels);
                    Py_DECREF(types);
                    PyMem_Free(buf);
                    Py_RETURN_NONE;
                }
            }
            if (gap <= 0.0) {
                PyObject *pi = PyLong_FromSsize_t(i), *pr = PyFloat_FromDouble(py_hypot(rvx, rvy));
                PyObject *pt = PyLong_FromLong(contact_type(eca * dx + esa * dy, eca * dy - esa * dx, ehl, ehw,
                                                            fabs(0.5 * olen), fabs(0.5 * owid)));
                int err = pi == NULL || pr == NULL || pt == NULL || PyList_Append(partners, pi) ||
                          PyList_Append(rels, pr) || PyList_Append(types, pt);
                Py_XDECREF(pi);
                Py_XDECREF(pr);
                Py_XDECREF(pt);
                if (err) {
                    goto fail;
                }
            }
        } else {
            gap = dist - reach;
        }
        GAP[i] = gap;
        if (gap < best_gap) {
            best_gap = gap;
            best_i = i;
        }
        const double closing = -(dx * rvx + dy * rvy) / (1e-6 > dist ? 1e-6 : dist);
        if (closing > 1e-3) {
            const double t = gap / closing;
            if (t < ttc) {
                ttc = t;
            }
        }
    }
    gaps = PyTuple_New(n);
    if (gaps == NULL) {
        goto fail;
    }
    for (Py_ssize_t i = 0; i < n; i++) {
        PyObject *g = PyFloat_FromDouble(GAP[i]);
        if (g == NULL) {
            goto fail;
        }
        PyTuple_SET_ITEM(gaps, i, g);
    }
    out = Py_BuildValue("(NNNNdnd)", gaps, partners, rels, types, best_gap, best_i, ttc);
    PyMem_Free(buf);
    return out;
fail:
    Py_XDECREF(partners);
    Py_XDECREF(rels);
    Py_XDECREF(types);
    Py_XDECREF(gaps);
    PyMem_Free(buf);
    return NULL;
}

/* ------------------------------------------------------------------------------------------ sectors */
/* sectors(out, ego_x, ego_y, ego_yaw, xs, ys, n_sectors, sector_deg, max_range) fills out (float64,
 * n_sectors) and returns True; None (out untouched) when a value is not finite or |yaw| > 1000. */
static PyObject *sectors(PyObject *self, PyObject *args) {
    Py_buffer ob;
    double ex, ey, eyaw, sector_deg, max_range;
    PyObject *sx, *sy;
    int n_sec;
    (void)self;
    if (!PyArg_ParseTuple(args, "w*dddOOidd", &ob, &ex, &ey, &eyaw, &sx, &sy, &n_sec, &sector_deg, &max_range)) {
        return NULL;
    }
    PyObject *res = NULL;
    double *X = NULL;
    Py_ssize_t n = PyObject_Length(sx);
    if (n < 0) {
        goto done;
    }
    if (ob.len != (Py_ssize_t)sizeof(double) * n_sec || n_sec < 1) {
        PyErr_SetString(PyExc_ValueError, "sectors: out must be float64 of n_sectors");
        goto done;
    }
    if (!(isfinite(ex) && isfinite(ey) && isfinite(eyaw)) || fabs(eyaw) > 1.0e3) {
        res = Py_NewRef(Py_None);
        goto done;
    }
    X = PyMem_Malloc(sizeof(double) * (size_t)(2 * n + 1));
    if (X == NULL) {
        PyErr_NoMemory();
        goto done;
    }
    double *Y = X + n;
    int ra = read_floats(sx, X, n), rb = ra < 0 ? -1 : read_floats(sy, Y, n);
    if (ra < 0 || rb < 0) {
        goto done;
    }
    double *o = (double *)ob.buf;
    for (int k = 0; k < n_sec; k++) {
        o[k] = max_range;
    }
    const double rad_to_deg = 180.0 / M_PI;
    const double yaw_deg = eyaw * rad_to_deg;
    for (Py_ssize_t j = 0; j < n; j++) {
        const double dx = X[j] - ex, dy = Y[j] - ey;
        const double d = py_hypot(dx, dy);
        if (!(d < max_range)) {
            continue;
        }
        double car_angle = yaw_deg - atan2(dy, dx) * rad_to_deg;
        car_angle = 180.0 - py_mod(180.0 - car_angle, 360.0);
        double fdiv, fmod_;
        py_divmod(180.0 + car_angle, sector_deg, &fdiv, &fmod_);
        long i = (long)fdiv;
        if (i > n_sec - 1) {
            i = n_sec - 1;
        }
        if (i < 0) { /* cannot happen for finite inputs (car_angle in (-180, 180]); Python would index from the end */
            i += n_sec;
        }
        if (d < o[i]) {
            o[i] = d;
        }
    }
    res = Py_NewRef(Py_True);
done:
    PyMem_Free(X);
    PyBuffer_Release(&ob);
    return res;
}

/* ------------------------------------------------------------------------------------------ nearby */
/* nearby(x, y, yaw, vx, vy, gaps, xs, ys, yaws, speeds, range) -> (nearby, nearby_velocity) as in
 * World._nearby: the rows for the vehicles whose gap is below range; None when a value is not finite. */
static PyObject *nearby(PyObject *self, PyObject *args) {
    double x, y, yaw, vx, vy, range;
    PyObject *sg, *sx, *sy, *syaw, *sspd;
    (void)self;
    if (!PyArg_ParseTuple(args, "dddddOOOOOd", &x, &y, &yaw, &vx, &vy, &sg, &sx, &sy, &syaw, &sspd, &range)) {
        return NULL;
    }
    Py_ssize_t n = PyObject_Length(sg);
    if (n < 0) {
        return NULL;
    }
    double *buf = PyMem_Malloc(sizeof(double) * (size_t)(5 * n + 1));
    if (buf == NULL) {
        return PyErr_NoMemory();
    }
    double *G = buf, *X = G + n, *Y = X + n, *YAW = Y + n, *SP = YAW + n;
    PyObject *seqs[5] = {sg, sx, sy, syaw, sspd};
    double *dst[5] = {G, X, Y, YAW, SP};
    PyObject *a = NULL, *b = NULL;
    int bad = !(isfinite(x) && isfinite(y) && isfinite(yaw) && isfinite(vx) && isfinite(vy));
    for (int k = 0; k < 5; k++) {
        int rc = read_floats(seqs[k], dst[k], n);
        if (rc < 0) {
            goto fail;
        }
        bad |= k > 0 && rc; /* a gap may be inf (no reading); a position, heading or speed may not */
    }
    if (bad) {
        PyMem_Free(buf);
        Py_RETURN_NONE;
    }
    const double c = cos(yaw), s = sin(yaw);
    const double evx = vx * c - vy * s, evy = vx * s + vy * c;
    a = PyList_New(0);
    b = PyList_New(0);
    if (a == NULL || b == NULL) {
        goto fail;
    }
    for (Py_ssize_t i = 0; i < n; i++) {
        if (!(G[i] < range)) {
            continue;
        }
        const double dx = X[i] - x, dy = Y[i] - y;
        const double rvx = SP[i] * cos(YAW[i]) - evx, rvy = SP[i] * sin(YAW[i]) - evy;
        PyObject *ra = Py_BuildValue("(ddd)", dx * c + dy * s, dy * c - dx * s, G[i]);
        PyObject *rb = Py_BuildValue("(dd)", rvx * c + rvy * s, rvy * c - rvx * s);
        int err = ra == NULL || rb == NULL || PyList_Append(a, ra) || PyList_Append(b, rb);
        Py_XDECREF(ra);
        Py_XDECREF(rb);
        if (err) {
            goto fail;
        }
    }
    PyMem_Free(buf);
    PyObject *ta = PyList_AsTuple(a), *tb = PyList_AsTuple(b);
    Py_DECREF(a);
    Py_DECREF(b);
    if (ta == NULL || tb == NULL) {
        Py_XDECREF(ta);
        Py_XDECREF(tb);
        return NULL;
    }
    return Py_BuildValue("(NN)", ta, tb);
fail:
    Py_XDECREF(a);
    Py_XDECREF(b);
    PyMem_Free(buf);
    return NULL;
}

/* ------------------------------------------------------------------------------------------ walk */
/* walk(rows, i, x, y, limit) -> (i, t, e), None (did not settle) or False (run the Python walk: a value is
 * not finite): Track._walk over rows (float64 (n, 10): ax, ay, ux, uy, n0x, n0y, dx, dy, qa, cun0 per axis
 * segment). */
static PyObject *walk(PyObject *self, PyObject *args) {
    Py_buffer rb;
    Py_ssize_t i;
    double x, y;
    int limit;
    (void)self;
    if (!PyArg_ParseTuple(args, "y*nddi", &rb, &i, &x, &y, &limit)) {
        return NULL;
    }
    const double *R = (const double *)rb.buf;
    const Py_ssize_t n = rb.len / (Py_ssize_t)(10 * sizeof(double));
    int last_step = 0;
    PyObject *res = NULL;
    if (n < 1 || rb.len % (Py_ssize_t)(10 * sizeof(double)) || i < 0 || i >= n) {
        PyErr_SetString(PyExc_ValueError, "walk: rows must be float64 (n, 10) and 0 <= i < n");
        goto done;
    }
    if (!(isfinite(x) && isfinite(y))) {
        res = Py_NewRef(Py_False);
        goto done;
    }
    for (int it = 0; it < limit; it++) {
        const double *w = R + 10 * i;
        const double ax = w[0], ay = w[1], ux = w[2], uy = w[3], n0x = w[4], n0y = w[5], dx = w[6], dy = w[7];
        const double qa = w[8], cun0 = w[9];
        const double qx = x - ax, qy = y - ay;
        const double b = (qx * dy - qy * dx) - cun0;
        const double c = qx * n0y - qy * n0x;
        double t;
        if (-1e-12 < qa && qa < 1e-12) {
            t = b != 0.0 ? -c / b : 0.0;
        } else {
            const double disc = b * b - 4.0 * qa * c;
            const double den = disc >= 0.0 ? -b + sqrt(disc) : -b;
            t = den != 0.0 ? 2.0 * c / den : 0.0;
        }
        if ((0.0 <= t && t <= 1.0) || (t > 1.0 && last_step == -1) || (t < 0.0 && last_step == 1)) {
            t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
            const double rx = qx - t * ux, ry = qy - t * uy, nx = n0x + t * dx, ny = n0y + t * dy;
            res = Py_BuildValue("(ndd)", i, t, (rx * nx + ry * ny) / (nx * nx + ny * ny));
            goto done;
        }
        if (it == 0 && (t > 2.0 || t < -1.0)) {
            if (!isfinite(t)) { /* math.floor(inf) raises in Python: let it decide */
                res = Py_NewRef(Py_False);
                goto done;
            }
            double f = floor(t);
            long jump = f < -16.0 ? -16 : (f > 16.0 ? 16 : (long)f);
            i = ((i + jump) % n + n) % n;
            continue;
        }
        last_step = t > 1.0 ? 1 : -1;
        i = ((i + last_step) % n + n) % n;
    }
    res = Py_NewRef(Py_None); /* did not settle: the caller's global search (the Python walk returns None too) */
done:
    PyBuffer_Release(&rb);
    return res;
}

/* ------------------------------------------------------------------------------------------ neighbours */
/* neighbours(results, skip_id, sizes, var_position, var_angle, var_speed) -> (ids, x, y, yaw, speed, length,
 * width) as SumoSession.neighbours builds them from a context subscription's results ({id: {var: value}});
 * None when a vehicle's size is not in ``sizes`` yet (the Python version asks SUMO and caches it). */
static PyObject *neighbours(PyObject *self, PyObject *args) {
    PyObject *res, *skip, *sizes;
    long vp, va, vs;
    (void)self;
    if (!PyArg_ParseTuple(args, "O!OO!lll", &PyDict_Type, &res, &skip, &PyDict_Type, &sizes, &vp, &va, &vs)) {
        return NULL;
    }
    Py_ssize_t n = PyDict_GET_SIZE(res);
    int has_skip = PyDict_Contains(res, skip);
    if (has_skip < 0) {
        return NULL;
    }
    n -= has_skip;
    PyObject *kp = PyLong_FromLong(vp), *ka = PyLong_FromLong(va), *ks = PyLong_FromLong(vs);
    PyObject *t[7] = {NULL, NULL, NULL, NULL, NULL, NULL, NULL};
    PyObject *out = NULL;
    if (kp == NULL || ka == NULL || ks == NULL) {
        goto done;
    }
    for (int k = 0; k < 7; k++) {
        if ((t[k] = PyTuple_New(n)) == NULL) {
            goto done;
        }
    }
    const double deg_to_rad = M_PI / 180.0;
    Py_ssize_t pos = 0, i = 0;
    PyObject *vid, *r;
    while (PyDict_Next(res, &pos, &vid, &r)) {
        if (has_skip) {
            int eq = PyObject_RichCompareBool(vid, skip, Py_EQ);
            if (eq < 0) {
                goto done;
            }
            if (eq) {
                continue;
            }
        }
        PyObject *size = PyDict_GetItemWithError(sizes, vid);
        if (size == NULL) {
            if (!PyErr_Occurred()) {
                out = Py_NewRef(Py_None);
            }
            goto done;
        }
        if (!PyDict_Check(r) || i >= n) {
            PyErr_SetString(PyExc_TypeError, "neighbours: results must map ids to dicts of variables");
            goto done;
        }
        PyObject *p = PyDict_GetItemWithError(r, kp), *a = PyDict_GetItemWithError(r, ka);
        PyObject *sp = PyDict_GetItemWithError(r, ks);
        if (p == NULL || a == NULL || sp == NULL) {
            if (!PyErr_Occurred()) {
                PyErr_SetString(PyExc_KeyError, "neighbours: a subscribed variable is missing");
            }
            goto done;
        }
        double fx, fy, ang, spd, len, wid;
        if (!PyTuple_Check(p) || PyTuple_GET_SIZE(p) != 2 || !PyTuple_Check(size) || PyTuple_GET_SIZE(size) != 2) {
            out = Py_NewRef(Py_None); /* not the usual layout: the Python version reads it */
            goto done;
        }
        if (!PyArg_ParseTuple(p, "dd", &fx, &fy) || !PyArg_ParseTuple(size, "dd", &len, &wid)) {
            goto done;
        }
        ang = PyFloat_AsDouble(a);
        spd = PyFloat_AsDouble(sp);
        if (PyErr_Occurred()) {
            goto done;
        }
        const double yaw = (90.0 - ang) * deg_to_rad;
        const double half = 0.5 * len;
        const double v[6] = {fx - half * cos(yaw), fy - half * sin(yaw), yaw, spd, len, wid};
        PyTuple_SET_ITEM(t[0], i, Py_NewRef(vid));
        for (int k = 0; k < 6; k++) {
            PyObject *f = PyFloat_FromDouble(v[k]);
            if (f == NULL) {
                goto done;
            }
            PyTuple_SET_ITEM(t[k + 1], i, f);
        }
        i++;
    }
    if (i != n) {
        PyErr_SetString(PyExc_RuntimeError, "neighbours: results changed size");
        goto done;
    }
    out = PyTuple_New(7);
    if (out != NULL) {
        for (int k = 0; k < 7; k++) {
            PyTuple_SET_ITEM(out, k, t[k]);
            t[k] = NULL;
        }
    }
done:
    for (int k = 0; k < 7; k++) {
        Py_XDECREF(t[k]);
    }
    Py_XDECREF(kp);
    Py_XDECREF(ka);
    Py_XDECREF(ks);
    return out;
}

/* ------------------------------------------------------------------------------------------ records */
/* record(cls, members, *values): an instance of ``cls`` (a frozen dataclass with __slots__) whose slot
 * ``members[i]`` (member descriptors, in field order) holds ``values[i]``: what cls(*values) builds, without
 * the per-field object.__setattr__ of a frozen dataclass's __init__ (see cosim.records). */
static PyObject *record(PyObject *self, PyObject *const *args, Py_ssize_t nargs) {
    (void)self;
    if (nargs < 2 || !PyType_Check(args[0]) || !PyTuple_Check(args[1])) {
        PyErr_SetString(PyExc_TypeError, "record(cls, members, *values)");
        return NULL;
    }
    PyTypeObject *tp = (PyTypeObject *)args[0];
    PyObject *members = args[1];
    const Py_ssize_t n = PyTuple_GET_SIZE(members);
    if (nargs - 2 != n) {
        PyErr_Format(PyExc_TypeError, "record: %zd values for %zd fields", nargs - 2, n);
        return NULL;
    }
    PyObject *obj = tp->tp_alloc(tp, 0);
    if (obj == NULL) {
        return NULL;
    }
    for (Py_ssize_t i = 0; i < n; i++) {
        PyObject *d = PyTuple_GET_ITEM(members, i);
        if (!Py_IS_TYPE(d, &PyMemberDescr_Type) || PyDescr_TYPE(d) != tp) {
            Py_DECREF(obj);
            PyErr_SetString(PyExc_TypeError, "record: members must be the slots of cls");
            return NULL;
        }
        if (PyMember_SetOne((char *)obj, ((PyMemberDescrObject *)d)->d_member, args[2 + i]) < 0) {
            Py_DECREF(obj);
            return NULL;
        }
    }
    return obj;
}

/* ------------------------------------------------------------------------------------------ observation */
/* observation(out, sensors, plan) fills out (float32) with a policy's normalised observation as
 * cosim.observation.observation_vector builds it for built-in sensors: plan is a tuple of (attribute, scale,
 * count, none_is_nan): count 0 = one float attribute, else a float64 array attribute of count entries (None
 * reads NaN when none_is_nan). Each entry is float32(value / scale), the same double division and rounding
 * as numpy's. True when filled; None (out partly written) when a reading is not of that form. */
static PyObject *observation(PyObject *self, PyObject *args) {
    Py_buffer ob;
    PyObject *s, *plan;
    (void)self;
    if (!PyArg_ParseTuple(args, "w*OO!", &ob, &s, &PyTuple_Type, &plan)) {
        return NULL;
    }
    PyObject *res = NULL;
    float *o = (float *)ob.buf;
    const Py_ssize_t n = ob.len / (Py_ssize_t)sizeof(float);
    Py_ssize_t k = 0;
    if (ob.len % (Py_ssize_t)sizeof(float)) {
        PyErr_SetString(PyExc_ValueError, "observation: out must be float32");
        goto done;
    }
    for (Py_ssize_t j = 0; j < PyTuple_GET_SIZE(plan); j++) {
        PyObject *item = PyTuple_GET_ITEM(plan, j);
        PyObject *name;
        double scale;
        Py_ssize_t count;
        int none_nan;
        if (!PyArg_ParseTuple(item, "Udnp", &name, &scale, &count, &none_nan)) {
            goto done;
        }
        PyObject *v = PyObject_GetAttr(s, name);
        if (v == NULL) {
            PyErr_Clear();
            goto fallback;
        }
        if (count == 0) {
            double d = PyFloat_AsDouble(v);
            Py_DECREF(v);
            if (d == -1.0 && PyErr_Occurred()) {
                PyErr_Clear();
                goto fallback;
            }
            if (k >= n) {
                goto fallback;
            }
            o[k++] = (float)(d / scale);
            continue;
        }
        if (k + count > n) {
            Py_DECREF(v);
            goto fallback;
        }
        if (v == Py_None) {
            Py_DECREF(v);
            if (!none_nan) {
                goto fallback;
            }
            for (Py_ssize_t i = 0; i < count; i++) {
                o[k++] = (float)NAN;
            }
            continue;
        }
        Py_buffer vb;
        if (PyObject_GetBuffer(v, &vb, PyBUF_C_CONTIGUOUS | PyBUF_FORMAT) < 0) {
            PyErr_Clear();
            Py_DECREF(v);
            goto fallback;
        }
        const int ok = vb.ndim == 1 && vb.shape != NULL && vb.shape[0] == count && vb.itemsize == 8 &&
                       vb.format != NULL && vb.format[0] == 'd' && vb.format[1] == '\0';
        if (ok) {
            const double *p = (const double *)vb.buf;
            for (Py_ssize_t i = 0; i < count; i++) {
                o[k++] = (float)(p[i] / scale);
            }
        }
        PyBuffer_Release(&vb);
        Py_DECREF(v);
        if (!ok) {
            goto fallback;
        }
    }
    if (k == n) {
        res = Py_NewRef(Py_True);
        goto done;
    }
fallback:
    res = Py_NewRef(Py_None);
done:
    PyBuffer_Release(&ob);
    return res;
}

/* ------------------------------------------------------------------------------------------ apf sums */
/* apf_sums(d, sin_phi, cos_phi, range, floor, neg_eta) -> (s_sum, c_sum, n, n_invalid) or None: the loop of
 * agents.apf.apf_paper over the sector readings d (float64), sin/cos of each sector's angle (float64, same
 * length): for a reading in [0, range) inv = max(d, floor) ** neg_eta is added in order; NaN, +inf and
 * negative readings count invalid. None when floor or neg_eta is not finite, floor <= 0, or a power is not
 * finite (Python's float power then decides, raising as before). */
static PyObject *apf_sums(PyObject *self, PyObject *args) {
    Py_buffer db, sb, cb;
    double rng, floor_, neg_eta;
    (void)self;
    if (!PyArg_ParseTuple(args, "y*y*y*ddd", &db, &sb, &cb, &rng, &floor_, &neg_eta)) {
        return NULL;
    }
    PyObject *res = NULL;
    const Py_ssize_t n = db.len / (Py_ssize_t)sizeof(double);
    if (db.len % (Py_ssize_t)sizeof(double) || sb.len != db.len || cb.len != db.len) {
        PyErr_SetString(PyExc_ValueError, "apf_sums: readings, sin and cos must be float64 of one length");
        goto done;
    }
    if (!(isfinite(floor_) && floor_ > 0.0 && isfinite(neg_eta))) {
        res = Py_NewRef(Py_None);
        goto done;
    }
    const double *d = (const double *)db.buf, *sp = (const double *)sb.buf, *cp = (const double *)cb.buf;
    double s_sum = 0.0, c_sum = 0.0;
    long cnt = 0, n_invalid = 0;
    for (Py_ssize_t i = 0; i < n; i++) {
        const double x = d[i];
        if (x < rng) {
            if (x >= 0.0) {
                const double inv = pow(x > floor_ ? x : floor_, neg_eta);
                if (!isfinite(inv)) {
                    res = Py_NewRef(Py_None);
                    goto done;
                }
                s_sum += sp[i] * inv;
                c_sum += cp[i] * inv;
                cnt++;
            } else {
                n_invalid++;
            }
        } else if (x != x || x == INFINITY) {
            n_invalid++;
        }
    }
    res = Py_BuildValue("(ddll)", s_sum, c_sum, cnt, n_invalid);
done:
    PyBuffer_Release(&db);
    PyBuffer_Release(&sb);
    PyBuffer_Release(&cb);
    return res;
}

/* all_finite(array) -> bool, or None for a dtype other than float32 / float64: numpy.isfinite(a).all() */
static PyObject *all_finite(PyObject *self, PyObject *arg) {
    Py_buffer b;
    (void)self;
    if (PyObject_GetBuffer(arg, &b, PyBUF_C_CONTIGUOUS | PyBUF_FORMAT) < 0) {
        PyErr_Clear();
        Py_RETURN_NONE;
    }
    int ok = 1, known = 1;
    const Py_ssize_t n = b.itemsize > 0 ? b.len / b.itemsize : 0;
    if (b.format != NULL && b.format[0] == 'f' && b.format[1] == '\0' && b.itemsize == 4) {
        const float *p = (const float *)b.buf;
        for (Py_ssize_t i = 0; i < n && ok; i++) {
            ok = isfinite(p[i]);
        }
    } else if (b.format != NULL && b.format[0] == 'd' && b.format[1] == '\0' && b.itemsize == 8) {
        const double *p = (const double *)b.buf;
        for (Py_ssize_t i = 0; i < n && ok; i++) {
            ok = isfinite(p[i]);
        }
    } else {
        known = 0;
    }
    PyBuffer_Release(&b);
    if (!known) {
        Py_RETURN_NONE;
    }
    return PyBool_FromLong(ok);
}

static PyObject *hypot_(PyObject *self, PyObject *args) {
    double a, b;
    (void)self;
    if (!PyArg_ParseTuple(args, "dd", &a, &b)) {
        return NULL;
    }
    return PyFloat_FromDouble(py_hypot(a, b));
}

static PyMethodDef methods[] = {
    {"single_track", single_track, METH_VARARGS, "One step of the single-track model (cosim.dynamics)."},
    {"contacts", contacts, METH_VARARGS, "Gaps, contacts, time-to-collision (cosim.collisions.check_contacts)."},
    {"sectors", sectors, METH_VARARGS, "TORCS opponent sectors (cosim.sensors.opponent_sectors)."},
    {"nearby", nearby, METH_VARARGS, "Body-frame rows of the close vehicles (cosim.world)."},
    {"walk", walk, METH_VARARGS, "The local projection walk (cosim.geometry.Track._walk)."},
    {"neighbours", neighbours, METH_VARARGS, "Neighbours from a context subscription (cosim.session)."},
    {"all_finite", all_finite, METH_O, "numpy.isfinite(a).all() of a float32 / float64 array (None otherwise)."},
    {"apf_sums", apf_sums, METH_VARARGS, "The sector sums of agents.apf.apf_paper."},
    {"observation", observation, METH_VARARGS, "A policy's observation of built-in sensors (cosim.observation)."},
    {"record", (PyCFunction)(void (*)(void))record, METH_FASTCALL, "A frozen slots dataclass instance (cosim.records)."},
    {"hypot", hypot_, METH_VARARGS, "Python's math.hypot of two floats, as the other functions use it."},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "cosim._step",
                                    "The co-simulation step's arithmetic outside SUMO, compiled.", -1, methods};

PyMODINIT_FUNC PyInit__step(void) { return PyModule_Create(&module); }
