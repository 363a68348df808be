/* exoter_core.world._step_kernel: one physics step of the wheel-soil model (soil.py) for every
 * wheel and of the joint drives (drives.py) for every drive, in one call.
 *
 * This is the compiled form of soil.WheelSoilModel.step_wheel, ground.Ground.at (straight
 * grounds, and bent ones with centreline.Centreline.project) and drives.DriveBank.update: the same equations in the same order of floating-
 * point operations, so a run gives the same numbers to the last bit as the Python code
 * (tests/test_step_kernel.py compares them). The rules that keep it so:
 *   - compiled with -ffp-contract=off (no fused multiply-add), no -ffast-math;
 *   - the operations are written as Python evaluates them (left to right);
 *   - exp, expm1, acos, sqrt, pow, sin, cos, atan2 are the C library's, which CPython's math
 *     module and float ** call; Python's float %, min and max are written as CPython
 *     evaluates them (py_mod, py_min, py_max); hypot is CPython's own correctly rounded
 *     algorithm (mathmodule.c vector_norm: compensated sum of the scaled squares and one differential correction of
 *     the square root), re-written below, because the C library's hypot differs from it in
 *     the last bit for about 0.1 % of arguments.
 *
 * State lives in float64 buffers owned by the Python objects (numpy arrays), held for the
 * kernel's life; the kernel reads pybullet's result tuples directly.
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <math.h>
#include <float.h>
#include <time.h>

#include "_bullet_io.h"

/* -- CPython's math.hypot for two arguments ------------------------------------------- */
typedef struct { double hi; double lo; } dl_t;

static inline dl_t dl_fast_sum(double a, double b)
{
    double x = a + b;
    dl_t r = {x, (a - x) + b};
    return r;
}

static inline dl_t dl_mul(double x, double y)
{
    /* the exact product as hi + lo (Veltkamp-Dekker splitting; equal to fma's split) */
    const double split = 134217729.0; /* 2^27 + 1 */
    double z = x * y;
    double cx = split * x, cy = split * y;
    double hx = cx - (cx - x), hy = cy - (cy - y);
    double tx = x - hx, ty = y - hy;
    double zz = (((hx * hy - z) + hx * ty) + tx * hy) + tx * ty;
    dl_t r = {z, zz};
    return r;
}

static double py_hypot(double a, double b)
{
    double v[2] = {fabs(a), fabs(b)};
    int found_nan = isnan(a) || isnan(b);
    double max = isnan(v[0]) ? (isnan(v[1]) ? 0.0 : v[1])
                 : (isnan(v[1]) || v[0] >= v[1] ? v[0] : v[1]);
    double x, h, scale, csum = 1.0, frac1 = 0.0, frac2 = 0.0;
    dl_t pr, sm;
    int max_e, i;
    if (isinf(max)) return max;
    if (found_nan) return NAN;
    if (max == 0.0) return max;
    frexp(max, &max_e);
    if (max_e < -1023) /* subnormal: CPython rescales by DBL_MIN */
        return DBL_MIN * py_hypot(a / DBL_MIN, b / DBL_MIN);
    scale = ldexp(1.0, -max_e);
    for (i = 0; i < 2; i++) {
        x = v[i] * scale;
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

/* Python's max(a, b) of two floats: b only if b > a */
static inline double py_max(double a, double b) { return b > a ? b : a; }
static inline double py_min(double a, double b) { return b < a ? b : a; }
static inline double np_sign(double x) { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : (x == 0.0 ? 0.0 : x)); }

/* -- buffers -------------------------------------------------------------------------- */
typedef struct {
    Py_buffer view;
    double *p;
    Py_ssize_t n;
} buf_t;

static int get_buf(PyObject *obj, buf_t *b, Py_ssize_t n, const char *name)
{
    if (PyObject_GetBuffer(obj, &b->view, PyBUF_C_CONTIGUOUS | PyBUF_FORMAT | PyBUF_WRITABLE) < 0)
        return -1;
    if (b->view.itemsize != 8 || !b->view.format || strcmp(b->view.format, "d") != 0
            || b->view.len != n * 8) {
        PyErr_Format(PyExc_ValueError, "%s: need %zd contiguous float64 values", name, n);
        PyBuffer_Release(&b->view);
        b->view.obj = NULL;
        return -1;
    }
    b->p = (double *)b->view.buf;
    b->n = n;
    return 0;
}

static void release_buf(buf_t *b)
{
    if (b->view.obj) PyBuffer_Release(&b->view);
    b->view.obj = NULL;
}

/* -- the kernel object ---------------------------------------------------------------- */
enum { PHYSICAL = 0, PAPER_EQ8 = 1, LOSSLESS_GEAR = 2 };
#define NC 15 /* doubles per wheel in the contact buffer: see soil.CONTACT_FIELDS */
#define NSOIL 3
#define NSEG 6 /* per ground segment: x0, h0, tan, nx, ny, nz */
#define NCONST 9

typedef struct {
    PyObject_HEAD
    int n_wheels, n_drives, n_segments, model;
    double radius, width, k_n, d_n, n_exp, min_len, kappa, s0, stick_speed;
    buf_t shear, resist, contacts, soil, ground, starts;
    /* drives */
    buf_t target, rotor, integral, motor, charge, before, load, act_vel;
    buf_t kp, ki, max_u, inertia, bare, c_drv, c_back, i_per_u;
    int *rcm_walk; /* per wheel: index of its walking joint among the drives */
    bio_rover_t *bio; /* the Bullet I/O when attached (run), else NULL */
    /* the drives' joint states after the last step (velocity, motor torque), not yet taken:
     * the next step's input; load and act_vel keep the last step's until then */
    int have_next;
    double next_vel[BIO_MAX_DRIVES], next_load[BIO_MAX_DRIVES];
    /* a bent ground (set_centreline): the centreline's pieces (s0, length, x0, y0, heading0,
     * turn) and each segment's sin and cos of its slope, as ground.Ground keeps them */
    int n_pieces;
    double *pieces, *seg_sin, *seg_cos;
} Kernel;

static void Kernel_dealloc(Kernel *self)
{
    buf_t *all[] = {&self->shear, &self->resist, &self->contacts, &self->soil, &self->ground,
                    &self->starts, &self->target, &self->rotor, &self->integral, &self->motor,
                    &self->charge, &self->before, &self->load, &self->act_vel, &self->kp,
                    &self->ki, &self->max_u, &self->inertia, &self->bare, &self->c_drv,
                    &self->c_back, &self->i_per_u};
    for (size_t i = 0; i < sizeof(all) / sizeof(all[0]); i++) release_buf(all[i]);
    PyMem_Free(self->rcm_walk);
    PyMem_Free(self->pieces);
    PyMem_Free(self->seg_sin);
    PyMem_Free(self->seg_cos);
    if (self->bio) bio_unregister(self->bio);
    PyMem_Free(self->bio);
    Py_TYPE(self)->tp_free((PyObject *)self);
}

static int Kernel_init(Kernel *self, PyObject *args, PyObject *kw)
{
    static char *names[] = {"constants", "model", "rcm_walk", "shear", "resist", "contacts",
                            "soil", "ground", "starts", "target", "rotor", "integral",
                            "motor", "charge", "before", "load", "act_velocity", "kp", "ki",
                            "max_motor_torque", "inertia", "bare_rotor_inertia",
                            "friction_driving", "friction_backdriven", "current_per_torque",
                            NULL};
    PyObject *constants, *rcm, *o[22];
    int model;
    if (self->rcm_walk) {
        PyErr_SetString(PyExc_TypeError, "a StepKernel is initialised once");
        return -1;
    }
    if (!PyArg_ParseTupleAndKeywords(args, kw, "OiOOOOOOOOOOOOOOOOOOOOOOO", names, &constants,
                                     &model, &rcm, &o[0], &o[1], &o[2], &o[3], &o[4],
                                     &o[5], &o[6], &o[7], &o[8], &o[9], &o[10], &o[11], &o[12],
                                     &o[13], &o[14], &o[15], &o[16], &o[17], &o[18], &o[19],
                                     &o[20], &o[21]))
        return -1;
    if (!PyTuple_Check(constants) || PyTuple_GET_SIZE(constants) != NCONST) {
        PyErr_SetString(PyExc_ValueError, "constants: a tuple of 9 floats");
        return -1;
    }
    double c[NCONST];
    for (int i = 0; i < NCONST; i++) {
        c[i] = PyFloat_AsDouble(PyTuple_GET_ITEM(constants, i));
        if (c[i] == -1.0 && PyErr_Occurred()) return -1;
    }
    if (model < 0 || model > 2) {
        PyErr_SetString(PyExc_ValueError, "model: 0 physical, 1 paper_eq8, 2 lossless_gear");
        return -1;
    }
    self->model = model;
    self->radius = c[0]; self->width = c[1]; self->k_n = c[2]; self->d_n = c[3];
    self->n_exp = c[4]; self->min_len = c[5]; self->kappa = c[6]; self->s0 = c[7];
    self->stick_speed = c[8];
    if (!PyTuple_Check(rcm)) {
        PyErr_SetString(PyExc_ValueError, "rcm_walk: a tuple of drive indices");
        return -1;
    }
    int nw = (int)PyTuple_GET_SIZE(rcm);
    Py_buffer v;
    if (PyObject_GetBuffer(o[2], &v, PyBUF_SIMPLE) < 0) return -1;
    Py_ssize_t clen = v.len;
    PyBuffer_Release(&v);
    if (PyObject_GetBuffer(o[6], &v, PyBUF_SIMPLE) < 0) return -1;
    int nd = (int)(v.len / 8);
    PyBuffer_Release(&v);
    if (PyObject_GetBuffer(o[3], &v, PyBUF_SIMPLE) < 0) return -1;
    int nseg = (int)(v.len / 8 / NSOIL);
    PyBuffer_Release(&v);
    if (clen != (Py_ssize_t)nw * NC * 8 || nseg < 1) {
        PyErr_SetString(PyExc_ValueError, "contacts: n_wheels x 15; soil: n_segments x 3");
        return -1;
    }
    if (nd > BIO_MAX_DRIVES || nw > BIO_MAX_WHEELS) {
        PyErr_Format(PyExc_ValueError, "at most %d drives and %d wheels", BIO_MAX_DRIVES,
                     BIO_MAX_WHEELS);
        return -1;
    }
    self->n_wheels = nw; self->n_drives = nd; self->n_segments = nseg;
    self->rcm_walk = PyMem_Calloc(nw ? nw : 1, sizeof(int));
    if (!self->rcm_walk) { PyErr_NoMemory(); return -1; }
    for (int k = 0; k < nw; k++) {
        long i = PyLong_AsLong(PyTuple_GET_ITEM(rcm, k));
        if (i < 0 || i >= nd) {
            if (!PyErr_Occurred()) PyErr_SetString(PyExc_ValueError, "rcm_walk: bad index");
            return -1;
        }
        self->rcm_walk[k] = (int)i;
    }
    buf_t *dst[] = {&self->shear, &self->resist, &self->contacts, &self->soil, &self->ground,
                    &self->starts, &self->target, &self->rotor, &self->integral, &self->motor,
                    &self->charge, &self->before, &self->load, &self->act_vel, &self->kp,
                    &self->ki, &self->max_u, &self->inertia, &self->bare, &self->c_drv,
                    &self->c_back, &self->i_per_u};
    Py_ssize_t sizes[] = {2 * nw, nw, NC * nw, NSOIL * nseg, NSEG * nseg, nseg - 1 > 0 ? nseg - 1 : 0,
                          nd, nd, nd, nd, nd, nd, nd, nd, nd, nd, nd, nd, nd, nd, nd, nd};
    const char *what[] = {"shear", "resist", "contacts", "soil", "ground", "starts", "target",
                          "rotor", "integral", "motor", "charge", "before", "load",
                          "act_velocity", "kp", "ki", "max_motor_torque", "inertia",
                          "bare_rotor_inertia", "friction_driving", "friction_backdriven",
                          "current_per_torque"};
    for (int i = 0; i < 22; i++)
        if (get_buf(o[i], dst[i], sizes[i], what[i]) < 0) return -1;
    return 0;
}

/* -- Python's float %, as CPython evaluates it --------------------------------------------- */
static inline double py_mod(double vx, double wx)
{
    /* float_rem (floatobject.c): the result has the sign of the divisor */
    double mod = fmod(vx, wx);
    if (mod) {
        if ((wx < 0) != (mod < 0)) mod += wx;
    } else {
        mod = copysign(0.0, wx);
    }
    return mod;
}

#define NPIECE 6 /* per centreline piece: s0, length, x0, y0, heading0, turn */

/* centreline.Piece.point: (x, y, heading) at distance u along the piece */
static void piece_point(const double *p, double u, double *x, double *y, double *h)
{
    double h0 = p[4], k = p[5] / p[1];
    if (k == 0.0) {
        *x = p[2] + u * cos(h0);
        *y = p[3] + u * sin(h0);
        *h = h0;
        return;
    }
    double hh = h0 + k * u;
    *x = p[2] + (sin(hh) - sin(h0)) / k;
    *y = p[3] - (cos(hh) - cos(h0)) / k;
    *h = hh;
}

/* centreline.Piece.nearest without the lateral offset: (u, heading, distance) */
static void piece_nearest(const double *p, double x, double y, int open_start, int open_end,
                          double *u_out, double *h_out, double *dist)
{
    double h0 = p[4], k = p[5] / p[1], length = p[1];
    if (k == 0.0) {
        double c = cos(h0), s = sin(h0);
        double dx = x - p[2], dy = y - p[3];
        double u = dx * c + dy * s;
        if (!open_start) u = py_max(u, 0.0);
        if (!open_end) u = py_min(u, length);
        double px = p[2] + u * c, py = p[3] + u * s;
        *u_out = u; *h_out = h0; *dist = py_hypot(x - px, y - py);
        return;
    }
    double radius = 1.0 / k;
    double cx = p[2] - radius * sin(h0), cy = p[3] + radius * cos(h0);
    double a0 = atan2(p[3] - cy, p[2] - cx);
    double a = atan2(y - cy, x - cx);
    double swept = k > 0 ? (a - a0) : (a0 - a);
    swept = py_mod(swept + M_PI, 2.0 * M_PI) - M_PI;
    double u = py_min(py_max(swept * fabs(radius), 0.0), length);
    double px, py, h;
    piece_point(p, u, &px, &py, &h);
    *u_out = u; *h_out = h; *dist = py_hypot(x - px, y - py);
}

/* ground under (x, y): ground.Ground.at; on a bent ground the path coordinate and the
 * tangent heading of centreline.Centreline.project */
static void ground_at(const Kernel *self, double x, double y, double *h, double n[3], int *seg)
{
    double path_s = x, heading = 0.0;
    if (self->n_pieces > 0) {
        double best_s = 0.0, best_h = 0.0, best_d = 0.0;
        int last = self->n_pieces - 1;
        for (int i = 0; i < self->n_pieces; i++) {
            const double *p = self->pieces + NPIECE * i;
            double u, hh, d;
            piece_nearest(p, x, y, i == 0, i == last, &u, &hh, &d);
            if (i == 0 || d < best_d - 1e-12) {
                best_s = p[0] + u; best_h = hh; best_d = d;
            }
        }
        path_s = best_s; heading = best_h;
    }
    int hi = self->n_segments - 1; /* bisect_right over starts[0..nseg-2] */
    const double *st = self->starts.p;
    int lo = 0;
    while (lo < hi) {
        int mid = (lo + hi) / 2;
        if (path_s < st[mid]) hi = mid; else lo = mid + 1;
    }
    int i = lo;
    const double *g = self->ground.p + NSEG * i;
    *h = g[1] + (path_s - g[0]) * g[2];
    if (self->n_pieces > 0) {
        double sa = self->seg_sin[i];
        n[0] = -sa * cos(heading); n[1] = -sa * sin(heading); n[2] = self->seg_cos[i];
    } else {
        n[0] = g[3]; n[1] = g[4]; n[2] = g[5];
    }
    *seg = i;
}

static inline int read_float(PyObject *o, double *out)
{
    if (PyFloat_CheckExact(o)) {
        *out = PyFloat_AS_DOUBLE(o);
        return 0;
    }
    *out = PyFloat_AsDouble(o);
    return (*out == -1.0 && PyErr_Occurred()) ? -1 : 0;
}

static int read_n(PyObject *t, double *out, Py_ssize_t n)
{
    if (!PyTuple_Check(t) || PyTuple_GET_SIZE(t) != n) {
        PyErr_Format(PyExc_TypeError, "expected a tuple of %zd floats", n);
        return -1;
    }
    for (Py_ssize_t i = 0; i < n; i++)
        if (read_float(PyTuple_GET_ITEM(t, i), out + i) < 0) return -1;
    return 0;
}

static int read3(PyObject *t, double out[3]) { return read_n(t, out, 3); }

static PyObject *tuple3(const double v[3])
{
    PyObject *t = PyTuple_New(3);
    if (!t) return NULL;
    for (int i = 0; i < 3; i++) {
        PyObject *f = PyFloat_FromDouble(v[i]);
        if (!f) {
            Py_DECREF(t);
            return NULL;
        }
        PyTuple_SET_ITEM(t, i, f);
    }
    return t;
}

/* soil.WheelSoilModel.step_wheel for wheel k: the contact row in c[]; returns whether the
 * wheel is loaded (its forces are applied), 0 without contact (the row zeroed) */
static int soil_wheel(Kernel *self, int k, double dt, const double centre[3], const double q[4],
                      const double vel[3], const double om[3], double gh, const double nrm[3],
                      int seg)
{
    const double r = self->radius;
    double *c = self->contacts.p + NC * k;
    double *j = self->shear.p + 2 * k;
    double *sres = self->resist.p + k;
    const double *soil = self->soil.p + NSOIL * seg;
    const double modulus = soil[0], shear_coeff = soil[1], creep = soil[2];
    double qx = q[0], qy = q[1], qz = q[2], qw = q[3];
    double ax = 2.0 * (qx * qy - qw * qz);
    double ay = 1.0 - 2.0 * (qx * qx + qz * qz);
    double az = 2.0 * (qy * qz + qw * qx);
    double nx = nrm[0], ny = nrm[1], nz = nrm[2];
    double an = ax * nx + ay * ny + az * nz;
    double lx = ax - an * nx, ly = ay - an * ny, lz = az - an * nz;
    double inv = 1.0 / sqrt(lx * lx + ly * ly + lz * lz);
    lx = lx * inv; ly = ly * inv; lz = lz * inv;
    double fx = ly * nz - lz * ny, fy = lz * nx - lx * nz, fz = lx * ny - ly * nx;
    double cx = centre[0], cy = centre[1], cz = centre[2];
    double vx = vel[0], vy = vel[1], vz = vel[2];
    double height = (cz - gh) * nz;
    double penetration = r - height;
    if (penetration <= 0.0) {
        j[0] = j[1] = 0.0;
        *sres = 0.0;
        memset(c, 0, NC * sizeof(double));
        return 0;
    }
    double n_force = self->k_n * penetration - self->d_n * (vx * nx + vy * ny + vz * nz);
    if (n_force <= 0.0) {
        j[0] = j[1] = 0.0;
        *sres = 0.0;
        memset(c, 0, NC * sizeof(double));
        return 0;
    }
    double wx = om[0], wy = om[1], wz = om[2];
    double hx = -r * nx, hy = -r * ny, hz = -r * nz;
    double px = vx + wy * hz - wz * hy;
    double py = vy + wz * hx - wx * hz;
    double pz = vz + wx * hy - wy * hx;
    double slip_lon = px * fx + py * fy + pz * fz;
    double slip_lat = px * lx + py * ly + pz * lz;
    double roll_speed = fabs(wx * ax + wy * ay + wz * az) * r;

    double nexp = self->n_exp, width = self->width;
    /* bekker_sinkage(n_force, modulus, nexp, width, 2 r) */
    double base = 3.0 * n_force / ((3.0 - nexp) * width * modulus * sqrt(2.0 * r));
    double sink = base > 0.0 ? pow(base, 2.0 / (2.0 * nexp + 1.0)) : 0.0;
    /* compaction_resistance(sink, modulus, nexp, width) */
    double resist = width * modulus * pow(sink, nexp + 1.0) / (nexp + 1.0);
    double length = py_max(r * acos(py_max(1.0 - sink / r, -1.0)), self->min_len);
    double shear_k = self->kappa * length;
    double strength = shear_coeff * n_force;

    double u = py_hypot(j[0], j[1]) / shear_k;
    double g = u > 1e-9 ? -expm1(-u) / u : 1.0;
    double rate = 2.0 * roll_speed / length + creep * strength * g / shear_k;
    double rdt = rate * dt;
    double decay = exp(-rdt);
    double gain = rdt > 1e-9 ? -expm1(-rdt) / rate : dt;
    double j0 = j[0] * decay - slip_lon * gain;
    double j1 = j[1] * decay - slip_lat * gain;
    j[0] = j0; j[1] = j1;
    double mag = py_hypot(j0, j1);
    double s_lon, s_lat;
    if (mag > 1e-12) {
        double scale = strength * -expm1(-mag / shear_k) / mag;
        s_lon = j0 * scale; s_lat = j1 * scale;
    } else {
        s_lon = s_lat = 0.0;
    }
    double v_travel = vx * fx + vy * fy + vz * fz;
    double s0 = self->s0;
    double s_prev = *sres, s_now;
    if (v_travel != 0.0) {
        double tgt = v_travel > 0.0 ? s0 : -s0;
        s_now = tgt + (s_prev - tgt) * exp(-fabs(v_travel) * dt / s0);
    } else {
        s_now = s_prev;
    }
    *sres = s_now;
    double r_force = -resist * s_now / s0;
    c[0] = n_force * nx + s_lon * fx + s_lat * lx;
    c[1] = n_force * ny + s_lon * fy + s_lat * ly;
    c[2] = n_force * nz + s_lon * fz + s_lat * lz;
    c[3] = r_force * fx; c[4] = r_force * fy; c[5] = r_force * fz;
    c[6] = cx + hx; c[7] = cy + hy; c[8] = cz + hz;
    c[9] = n_force; c[10] = s_lon; c[11] = s_lat; c[12] = resist; c[13] = sink;
    c[14] = slip_lon;
    return n_force > 0.0; /* false for NaN: the forces applied as sim.py did (normal_force > 0) */
}

/* drives.DriveBank.update; rotor speeds left in self->rotor */
static void drives_update(Kernel *self, double dt)
{
    int n = self->n_drives;
    double *tg = self->target.p, *om = self->rotor.p, *in = self->integral.p;
    double *u_out = self->motor.p, *q = self->charge.p, *bf = self->before.p;
    const double *load = self->load.p, *kp = self->kp.p, *ki = self->ki.p;
    const double *mx = self->max_u.p, *jr = self->inertia.p, *jm = self->bare.p;
    const double *cd = self->c_drv.p, *cb = self->c_back.p, *ipu = self->i_per_u.p;
    for (int i = 0; i < n; i++) {
        double omega = om[i], u, nw;
        bf[i] = omega;
        if (self->model == PAPER_EQ8) {
            nw = tg[i];
            u = load[i] + jm[i] * (nw - omega) / dt;
        } else {
            double err = tg[i] - omega;
            double unclamped = kp[i] * err + in[i];
            u = py_min(py_max(unclamped, -mx[i]), mx[i]); /* np.clip */
            int saturated = (u != unclamped) && (np_sign(err) == np_sign(unclamped));
            if (!saturated) in[i] = in[i] + ki[i] * err * dt;
            if (self->model == PHYSICAL) {
                /* drives.DriveBank._rotor_step: Eq. 1 with Karnopp's stick-slip */
                double l = load[i], net = u - l, size = fabs(l);
                double f_plus = (l > 0.0 ? cd[i] : cb[i]) * size;
                double f_minus = (l < 0.0 ? cd[i] : cb[i]) * size;
                double j = jr[i];
                int resting = fabs(omega) <= self->stick_speed;
                double away = net > f_plus ? (net - f_plus) / j
                              : (net < -f_minus ? (net + f_minus) / j : 0.0);
                double accel = (net - (omega > 0.0 ? f_plus : -f_minus)) / j;
                double nv = omega + dt * accel;
                if (resting) {
                    nv = dt * away;
                } else if (np_sign(nv) != np_sign(omega)) {
                    double t_zero = -omega / accel;
                    nv = (dt - t_zero) * away;
                }
                nw = nv;
            } else {
                nw = omega + dt * (u - load[i]) / jr[i];
            }
        }
        u_out[i] = u;
        om[i] = nw;
        q[i] = q[i] + fabs(u) * ipu[i] * dt;
    }
}

/* the joint states after the last step become the input: before a step */
static void apply_next(Kernel *self)
{
    if (!self->have_next) return;
    memcpy(self->act_vel.p, self->next_vel, self->n_drives * sizeof(double));
    memcpy(self->load.p, self->next_load, self->n_drives * sizeof(double));
    self->have_next = 0;
}

/* load torque and velocity of every drive from pybullet's getJointStates tuple */
static int read_joint_states(Kernel *self, PyObject *js, double *velocity, double *load)
{
    if (!PyTuple_Check(js) && !PyList_Check(js)) {
        PyErr_SetString(PyExc_TypeError, "joint states: a sequence of getJointStates tuples");
        return -1;
    }
    PyObject *seq = PySequence_Fast(js, "joint states");
    if (!seq) return -1;
    if (PySequence_Fast_GET_SIZE(seq) != self->n_drives) {
        Py_DECREF(seq);
        PyErr_SetString(PyExc_ValueError, "joint states: one per drive");
        return -1;
    }
    for (int i = 0; i < self->n_drives; i++) {
        PyObject *s = PySequence_Fast_GET_ITEM(seq, i);
        if (!PyTuple_Check(s) || PyTuple_GET_SIZE(s) < 4) {
            Py_DECREF(seq);
            PyErr_SetString(PyExc_TypeError, "joint state: (position, velocity, forces, torque)");
            return -1;
        }
        if (read_float(PyTuple_GET_ITEM(s, 1), velocity + i) < 0
                || read_float(PyTuple_GET_ITEM(s, 3), load + i) < 0) {
            Py_DECREF(seq);
            return -1;
        }
    }
    Py_DECREF(seq);
    return 0;
}

/* the soil model of every wheel: per wheel None (no contact) or (at_contact, contact_point,
 * at_axle, centre). On an error (a malformed row) the wheels before it have been stepped. */
static PyObject *soil_forces(Kernel *self, PyObject *links, double dt, PyObject *grounds)
{
    int nw = self->n_wheels;
    if (!PyTuple_Check(links) || PyTuple_GET_SIZE(links) != nw) {
        PyErr_SetString(PyExc_ValueError, "link_states: a tuple, one getLinkStates row per wheel");
        return NULL;
    }
    if (grounds != Py_None && (!PySequence_Check(grounds) || PySequence_Size(grounds) != nw)) {
        PyErr_SetString(PyExc_ValueError, "grounds: None or one (h, normal, segment) per wheel");
        return NULL;
    }
    PyObject *forces = PyTuple_New(nw);
    if (!forces) return NULL;
    for (int k = 0; k < nw; k++) {
        PyObject *s = PyTuple_GET_ITEM(links, k);
        double centre[3], q[4], vel[3], om[3], nrm[3], gh;
        int seg;
        if (!PyTuple_Check(s) || PyTuple_GET_SIZE(s) < 8) {
            PyErr_SetString(PyExc_TypeError, "link state: computeLinkVelocity=1 rows");
            goto fail;
        }
        PyObject *qt = PyTuple_GET_ITEM(s, 5);
        if (read3(PyTuple_GET_ITEM(s, 4), centre) < 0 || read3(PyTuple_GET_ITEM(s, 6), vel) < 0
                || read3(PyTuple_GET_ITEM(s, 7), om) < 0)
            goto fail;
        if (read_n(qt, q, 4) < 0) goto fail;
        if (grounds == Py_None) {
            ground_at(self, centre[0], centre[1], &gh, nrm, &seg);
        } else {
            PyObject *g = PySequence_GetItem(grounds, k);
            if (!g) goto fail;
            PyObject *gn = PyTuple_Check(g) && PyTuple_GET_SIZE(g) == 3 ? PyTuple_GET_ITEM(g, 1) : NULL;
            if (!gn || read3(gn, nrm) < 0) {
                Py_DECREF(g);
                if (!PyErr_Occurred()) PyErr_SetString(PyExc_TypeError, "ground: (h, normal, segment)");
                goto fail;
            }
            gh = PyFloat_AsDouble(PyTuple_GET_ITEM(g, 0));
            seg = (int)PyLong_AsLong(PyTuple_GET_ITEM(g, 2));
            Py_DECREF(g);
            if (PyErr_Occurred()) goto fail;
            if (seg < 0 || seg >= self->n_segments) {
                PyErr_SetString(PyExc_ValueError, "ground: segment index out of range");
                goto fail;
            }
        }
        if (soil_wheel(self, k, dt, centre, q, vel, om, gh, nrm, seg)) {
            const double *c = self->contacts.p + NC * k;
            PyObject *item = PyTuple_New(4), *centre_obj = PyTuple_GET_ITEM(s, 4);
            if (!item) goto fail;
            PyTuple_SET_ITEM(item, 0, tuple3(c));
            PyTuple_SET_ITEM(item, 1, tuple3(c + 6));
            PyTuple_SET_ITEM(item, 2, tuple3(c + 3));
            Py_INCREF(centre_obj);
            PyTuple_SET_ITEM(item, 3, centre_obj);
            if (!PyTuple_GET_ITEM(item, 0) || !PyTuple_GET_ITEM(item, 1)
                    || !PyTuple_GET_ITEM(item, 2)) {
                Py_DECREF(item);
                goto fail;
            }
            PyTuple_SET_ITEM(forces, k, item);
        } else {
            Py_INCREF(Py_None);
            PyTuple_SET_ITEM(forces, k, Py_None);
        }
    }
    return forces;
fail:
    Py_DECREF(forces);
    return NULL;
}

/* the drives: the joint velocity targets (rotor speeds; a wheel's less its walking joint's
 * velocity, the remote centre of motion) */
static PyObject *drive_speeds(Kernel *self, double dt)
{
    drives_update(self, dt);
    PyObject *speeds = PyList_New(self->n_drives);
    if (!speeds) return NULL;
    for (int i = 0; i < self->n_drives; i++) {
        double v = self->rotor.p[i];
        if (i < self->n_wheels) v = v - self->act_vel.p[self->rcm_walk[i]];
        PyObject *f = PyFloat_FromDouble(v);
        if (!f) {
            Py_DECREF(speeds);
            return NULL;
        }
        PyList_SET_ITEM(speeds, i, f);
    }
    return speeds;
}

/* step(link_states, joint_states, dt, grounds=None) -> (forces, speeds)
 * link_states: getLinkStates of the wheels (centre [4], orientation [5], velocity [6],
 * angular velocity [7]); joint_states: getJointStates of the drives after the last physics
 * step, or None to keep the load and velocities taken before; grounds: None (a straight
 * ground, looked up here) or per wheel (height, normal, segment) from ground.Ground.at. */
static PyObject *Kernel_step(Kernel *self, PyObject *const *args, Py_ssize_t nargs)
{
    if (nargs < 3 || nargs > 4) {
        PyErr_SetString(PyExc_TypeError, "step(link_states, joint_states, dt, grounds=None)");
        return NULL;
    }
    double dt;
    if (read_float(args[2], &dt) < 0) return NULL;
    if (args[1] == Py_None) apply_next(self);
    else if (read_joint_states(self, args[1], self->act_vel.p, self->load.p) < 0) return NULL;
    else self->have_next = 0;
    PyObject *forces = soil_forces(self, args[0], dt, nargs == 4 ? args[3] : Py_None);
    if (!forces) return NULL;
    PyObject *speeds = drive_speeds(self, dt);
    if (!speeds) {
        Py_DECREF(forces);
        return NULL;
    }
    return Py_BuildValue("(NN)", forces, speeds);
}

/* the two halves of step, for the benchmark's breakdown (exoter bench sim) */
static PyObject *Kernel_soil(Kernel *self, PyObject *const *args, Py_ssize_t nargs)
{
    double dt;
    if (nargs < 2 || nargs > 3) {
        PyErr_SetString(PyExc_TypeError, "soil(link_states, dt, grounds=None)");
        return NULL;
    }
    if (read_float(args[1], &dt) < 0) return NULL;
    return soil_forces(self, args[0], dt, nargs == 3 ? args[2] : Py_None);
}

static PyObject *Kernel_drives(Kernel *self, PyObject *const *args, Py_ssize_t nargs)
{
    double dt;
    if (nargs != 2) {
        PyErr_SetString(PyExc_TypeError, "drives(joint_states, dt)");
        return NULL;
    }
    if (read_float(args[1], &dt) < 0) return NULL;
    if (args[0] == Py_None) apply_next(self);
    else if (read_joint_states(self, args[0], self->act_vel.p, self->load.p) < 0) return NULL;
    else self->have_next = 0;
    return drive_speeds(self, dt);
}

/* -- the whole step in C: the pybullet I/O through Bullet's C API (_bullet_io.c) ------------ */

/* the timed parts of run() (exoter bench sim's breakdown), accumulated in seconds */
enum { T_STATE, T_SOIL, T_DRIVES, T_FORCES, T_TARGETS, T_STEP, T_JOINTS, N_TIMERS };
#define SIGNAL_CHECK_STEPS 500 /* run() looks for a pending signal (Ctrl-C) this often */

static inline double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int read_ints(PyObject *t, int *out, int n, int max, const char *what)
{
    if (!PyTuple_Check(t) || PyTuple_GET_SIZE(t) != n || n > max) {
        PyErr_Format(PyExc_ValueError, "%s: a tuple of %d ints (at most %d)", what, n, max);
        return -1;
    }
    for (int i = 0; i < n; i++) {
        long v = PyLong_AsLong(PyTuple_GET_ITEM(t, i));
        if (v == -1 && PyErr_Occurred()) return -1;
        out[i] = (int)v;
    }
    return 0;
}

/* attach_bullet(pybullet_file, body, wheel_links, joints, dofs, max_forces): take the physics
 * client handle the _exoter_step plugin's executePluginCommand just received (see
 * physics_step.CompiledStep.attach_bullet) and the rover's indices; run() may then step. */
static PyObject *Kernel_attach_bullet(Kernel *self, PyObject *const *args, Py_ssize_t nargs)
{
    char err[256];
    if (nargs != 6) {
        PyErr_SetString(PyExc_TypeError,
                        "attach_bullet(pybullet_file, body, wheel_links, joints, dofs, max_forces)");
        return NULL;
    }
    const char *path = PyUnicode_AsUTF8(args[0]);
    if (!path) return NULL;
    if (bio_load_api(path, err, sizeof err) < 0) {
        PyErr_SetString(PyExc_RuntimeError, err);
        return NULL;
    }
    void *client = bio_take_pending_client(); /* taken (and cleared) whatever follows */
    bio_rover_t *r = PyMem_Calloc(1, sizeof *r);
    if (!r) return PyErr_NoMemory();
    r->n_wheels = self->n_wheels;
    r->n_drives = self->n_drives;
    r->body = (int)PyLong_AsLong(args[1]);
    if ((r->body == -1 && PyErr_Occurred())
            || read_ints(args[2], r->wheel_link, self->n_wheels, BIO_MAX_WHEELS, "wheel_links") < 0
            || read_ints(args[3], r->joint, self->n_drives, BIO_MAX_DRIVES, "joints") < 0
            || read_ints(args[4], r->dof, self->n_drives, BIO_MAX_DRIVES, "dofs") < 0)
        goto fail;
    if (!PyTuple_Check(args[5]) || PyTuple_GET_SIZE(args[5]) != self->n_drives) {
        PyErr_SetString(PyExc_ValueError, "max_forces: a tuple of floats, one per drive");
        goto fail;
    }
    for (int i = 0; i < self->n_drives; i++)
        if (read_float(PyTuple_GET_ITEM(args[5], i), r->max_force + i) < 0) goto fail;
    r->client = client;
    if (!r->client) {
        PyErr_SetString(PyExc_RuntimeError, "attach_bullet: no physics client handle (run the "
                        "_exoter_step plugin's executePluginCommand first)");
        goto fail;
    }
    if (bio_register(r) < 0) {
        PyErr_SetString(PyExc_RuntimeError, "attach_bullet: too many attached simulations");
        goto fail;
    }
    if (self->bio) bio_unregister(self->bio);
    PyMem_Free(self->bio);
    self->bio = r;
    Py_RETURN_NONE;
fail:
    PyMem_Free(r);
    return NULL;
}

static PyObject *Kernel_detach_bullet(Kernel *self, PyObject *Py_UNUSED(ignored))
{
    if (self->bio) bio_unregister(self->bio);
    PyMem_Free(self->bio);
    self->bio = NULL;
    Py_RETURN_NONE;
}

/* one physics step as sim.py's loop does it through pybullet: the state (the wheels' links;
 * the drives' joints, the state after the last step, when take_joints), the soil model, the
 * drives, the forces, the velocity targets, stepSimulation */
static int run_step(Kernel *self, double dt, int take_joints, double *timers, char *err,
                    int err_len)
{
    const bio_rover_t *r = self->bio;
    bio_link_t links[BIO_MAX_WHEELS];
    int flink[BIO_MAX_FORCES], nf = 0;
    double force[BIO_MAX_FORCES][3], at[BIO_MAX_FORCES][3], speed[BIO_MAX_DRIVES];
    double t[7];
    if (timers) t[0] = now_s();
    if (!take_joints) apply_next(self);
    if (bio_read_state(r, 1, links, take_joints ? self->act_vel.p : NULL,
                       take_joints ? self->load.p : NULL, err, err_len) < 0)
        return -1;
    if (timers) t[1] = now_s();
    for (int k = 0; k < self->n_wheels; k++) {
        double gh, nrm[3];
        int seg;
        const bio_link_t *l = links + k;
        ground_at(self, l->position[0], l->position[1], &gh, nrm, &seg);
        if (soil_wheel(self, k, dt, l->position, l->orientation, l->velocity,
                       l->angular_velocity, gh, nrm, seg)) {
            const double *c = self->contacts.p + NC * k;
            flink[nf] = r->wheel_link[k]; /* the soil's force at the contact point */
            memcpy(force[nf], c, sizeof force[nf]);
            memcpy(at[nf], c + 6, sizeof at[nf]);
            nf++;
            flink[nf] = r->wheel_link[k]; /* the compaction resistance at the wheel centre */
            memcpy(force[nf], c + 3, sizeof force[nf]);
            memcpy(at[nf], l->position, sizeof at[nf]);
            nf++;
        }
    }
    if (timers) t[2] = now_s();
    drives_update(self, dt);
    for (int i = 0; i < self->n_drives; i++) {
        double v = self->rotor.p[i];
        if (i < self->n_wheels) v = v - self->act_vel.p[self->rcm_walk[i]];
        speed[i] = v;
    }
    if (timers) t[3] = now_s();
    if (bio_apply_forces(r, nf, flink, (const double (*)[3])force, (const double (*)[3])at, err,
                         err_len) < 0)
        return -1;
    if (timers) t[4] = now_s();
    if (bio_velocity_targets(r, speed, err, err_len) < 0) return -1;
    if (timers) t[5] = now_s();
    if (bio_step_simulation(r, err, err_len) < 0) return -1;
    if (timers) {
        t[6] = now_s();
        for (int i = 0; i < 6; i++) timers[i] += t[i + 1] - t[i];
    }
    return 0;
}

/* run(n, dt, timers=None): n physics steps, the whole of each in C; then the drives' joint
 * states after the last one (what step() would be given next). timers: None or 7 float64
 * accumulating the seconds of the state request, soil, drives, forces, velocity targets,
 * stepSimulation and that last joint-state read. */
static PyObject *Kernel_run(Kernel *self, PyObject *const *args, Py_ssize_t nargs)
{
    char err[256];
    double dt, *timers = NULL;
    Py_buffer tv = {0};
    if (nargs < 2 || nargs > 3) {
        PyErr_SetString(PyExc_TypeError, "run(n, dt, timers=None)");
        return NULL;
    }
    if (!self->bio) {
        PyErr_SetString(PyExc_RuntimeError, "run: no Bullet I/O attached (attach_bullet)");
        return NULL;
    }
    long n = PyLong_AsLong(args[0]);
    if ((n == -1 && PyErr_Occurred()) || read_float(args[1], &dt) < 0) return NULL;
    if (nargs == 3 && args[2] != Py_None) {
        if (PyObject_GetBuffer(args[2], &tv, PyBUF_C_CONTIGUOUS | PyBUF_WRITABLE
                               | PyBUF_FORMAT) < 0)
            return NULL;
        if (tv.len != N_TIMERS * 8 || tv.itemsize != 8 || !tv.format
                || strcmp(tv.format, "d") != 0) {
            PyBuffer_Release(&tv);
            PyErr_SetString(PyExc_ValueError, "timers: 7 float64");
            return NULL;
        }
        timers = (double *)tv.buf;
    }
    int interrupted = 0;
    for (long i = 0; i < n && !interrupted; i++) {
        if (run_step(self, dt, i > 0, timers, err, sizeof err) < 0) goto fail;
        /* Ctrl-C in a long run: it stops after this step, the joint states read as usual */
        if (i % SIGNAL_CHECK_STEPS == SIGNAL_CHECK_STEPS - 1 && PyErr_CheckSignals() < 0)
            interrupted = 1;
    }
    if (n > 0) {
        double t0 = timers ? now_s() : 0.0;
        if (bio_read_state(self->bio, 0, NULL, self->next_vel, self->next_load, err,
                           sizeof err) < 0)
            goto fail;
        self->have_next = 1;
        if (timers) timers[T_JOINTS] += now_s() - t0;
    }
    if (timers) PyBuffer_Release(&tv);
    if (interrupted) return NULL; /* the signal's exception is set */
    Py_RETURN_NONE;
fail:
    if (timers) PyBuffer_Release(&tv);
    PyErr_SetString(PyExc_RuntimeError, err);
    return NULL;
}

/* read_state() -> (links, velocities, motor_torques): one state read through the C API, as
 * getLinkStates(wheels, 1, 1) rows [4:8] per wheel and getJointStates [1], [3] per drive
 * (CompiledStep.attach_bullet compares them with pybullet's) */
static PyObject *Kernel_read_state(Kernel *self, PyObject *Py_UNUSED(ignored))
{
    char err[256];
    bio_link_t links[BIO_MAX_WHEELS];
    double vel[BIO_MAX_DRIVES], torque[BIO_MAX_DRIVES];
    if (!self->bio) {
        PyErr_SetString(PyExc_RuntimeError, "read_state: no Bullet I/O attached");
        return NULL;
    }
    if (bio_read_state(self->bio, 1, links, vel, torque, err, sizeof err) < 0) {
        PyErr_SetString(PyExc_RuntimeError, err);
        return NULL;
    }
    PyObject *lt = PyTuple_New(self->n_wheels);
    PyObject *vt = PyTuple_New(self->n_drives), *tt = PyTuple_New(self->n_drives);
    if (!lt || !vt || !tt) goto fail;
    for (int k = 0; k < self->n_wheels; k++) {
        const bio_link_t *l = links + k;
        PyObject *row = Py_BuildValue("((ddd)(dddd)(ddd)(ddd))", l->position[0], l->position[1],
                                      l->position[2], l->orientation[0], l->orientation[1],
                                      l->orientation[2], l->orientation[3], l->velocity[0],
                                      l->velocity[1], l->velocity[2], l->angular_velocity[0],
                                      l->angular_velocity[1], l->angular_velocity[2]);
        if (!row) goto fail;
        PyTuple_SET_ITEM(lt, k, row);
    }
    for (int i = 0; i < self->n_drives; i++) {
        PyObject *v = PyFloat_FromDouble(vel[i]), *t = PyFloat_FromDouble(torque[i]);
        if (!v || !t) { Py_XDECREF(v); Py_XDECREF(t); goto fail; }
        PyTuple_SET_ITEM(vt, i, v);
        PyTuple_SET_ITEM(tt, i, t);
    }
    return Py_BuildValue("(NNN)", lt, vt, tt);
fail:
    Py_XDECREF(lt); Py_XDECREF(vt); Py_XDECREF(tt);
    return NULL;
}

/* take_joints(joint_states): the drives' getJointStates after the last step (the Python
 * loop's last read, so that step() or run() go on from it) */
static PyObject *Kernel_take_joints(Kernel *self, PyObject *js)
{
    /* into next_*: the drives' arrays keep the last step's input */
    if (read_joint_states(self, js, self->next_vel, self->next_load) < 0) {
        self->have_next = 0; /* partly overwritten: not to be taken */
        return NULL;
    }
    self->have_next = 1;
    Py_RETURN_NONE;
}

/* transmitted_torques() -> the drives' motor torques after the last step (getJointStates
 * [3]): the next step's load if not yet taken, else the last step's */
static PyObject *Kernel_transmitted(Kernel *self, PyObject *Py_UNUSED(ignored))
{
    const double *src = self->have_next ? self->next_load : self->load.p;
    PyObject *out = PyTuple_New(self->n_drives);
    if (!out) return NULL;
    for (int i = 0; i < self->n_drives; i++) {
        PyObject *f = PyFloat_FromDouble(src[i]);
        if (!f) { Py_DECREF(out); return NULL; }
        PyTuple_SET_ITEM(out, i, f);
    }
    return out;
}

/* set_centreline(pieces, seg_sin, seg_cos): a bent ground, looked up here from now on */
static PyObject *Kernel_set_centreline(Kernel *self, PyObject *const *args, Py_ssize_t nargs)
{
    if (nargs != 3) {
        PyErr_SetString(PyExc_TypeError, "set_centreline(pieces, seg_sin, seg_cos)");
        return NULL;
    }
    if (!self->rcm_walk) {
        PyErr_SetString(PyExc_RuntimeError, "the StepKernel is not initialised");
        return NULL;
    }
    Py_buffer b[3];
    int got = 0;
    double *copy[3] = {NULL, NULL, NULL};
    for (; got < 3; got++)
        if (PyObject_GetBuffer(args[got], &b[got], PyBUF_SIMPLE) < 0) goto fail;
    if (b[0].len == 0 || b[0].len % (8 * NPIECE) != 0 || b[1].len != 8 * self->n_segments
            || b[2].len != 8 * self->n_segments) {
        PyErr_SetString(PyExc_ValueError, "pieces: n x 6 floats; seg_sin, seg_cos: one per "
                        "segment");
        goto fail;
    }
    for (int i = 0; i < 3; i++) {
        copy[i] = PyMem_Malloc(b[i].len);
        if (!copy[i]) { PyErr_NoMemory(); goto fail; }
        memcpy(copy[i], b[i].buf, b[i].len);
    }
    PyMem_Free(self->pieces); PyMem_Free(self->seg_sin); PyMem_Free(self->seg_cos);
    self->pieces = copy[0]; self->seg_sin = copy[1]; self->seg_cos = copy[2];
    self->n_pieces = (int)(b[0].len / (8 * NPIECE));
    for (int i = 0; i < 3; i++) PyBuffer_Release(&b[i]);
    Py_RETURN_NONE;
fail:
    for (int i = 0; i < 3; i++) PyMem_Free(copy[i]);
    for (int i = 0; i < got; i++) PyBuffer_Release(&b[i]);
    return NULL;
}

/* ground(x, y) -> (height, normal, segment): the lookup the step makes (for the tests) */
static PyObject *Kernel_ground(Kernel *self, PyObject *const *args, Py_ssize_t nargs)
{
    if (nargs != 2) {
        PyErr_SetString(PyExc_TypeError, "ground(x, y)");
        return NULL;
    }
    if (!self->rcm_walk) {
        PyErr_SetString(PyExc_RuntimeError, "the StepKernel is not initialised");
        return NULL;
    }
    double x = PyFloat_AsDouble(args[0]);
    if (x == -1.0 && PyErr_Occurred()) return NULL;
    double y = PyFloat_AsDouble(args[1]), h, n[3];
    if (y == -1.0 && PyErr_Occurred()) return NULL;
    int seg;
    ground_at(self, x, y, &h, n, &seg);
    return Py_BuildValue("d(ddd)i", h, n[0], n[1], n[2], seg);
}

static PyMethodDef Kernel_methods[] = {
    {"set_centreline", (PyCFunction)(void (*)(void))Kernel_set_centreline, METH_FASTCALL,
     "set_centreline(pieces, seg_sin, seg_cos): a bent ground (ground.Ground with a "
     "centreline), looked up in the step"},
    {"ground", (PyCFunction)(void (*)(void))Kernel_ground, METH_FASTCALL,
     "ground(x, y) -> (height, normal, segment) as the step looks it up"},
    {"step", (PyCFunction)(void (*)(void))Kernel_step, METH_FASTCALL,
     "step(link_states, joint_states, dt, grounds=None) -> (forces, speeds)"},
    {"soil", (PyCFunction)(void (*)(void))Kernel_soil, METH_FASTCALL,
     "soil(link_states, dt, grounds=None) -> forces: the soil half of step"},
    {"drives", (PyCFunction)(void (*)(void))Kernel_drives, METH_FASTCALL,
     "drives(joint_states, dt) -> speeds: the drive half of step"},
    {"attach_bullet", (PyCFunction)(void (*)(void))Kernel_attach_bullet, METH_FASTCALL,
     "attach_bullet(pybullet_file, body, wheel_links, joints, dofs, max_forces)"},
    {"detach_bullet", (PyCFunction)Kernel_detach_bullet, METH_NOARGS,
     "forget the Bullet I/O (before the simulation disconnects)"},
    {"run", (PyCFunction)(void (*)(void))Kernel_run, METH_FASTCALL,
     "run(n, dt, timers=None): n whole physics steps through Bullet's C API"},
    {"read_state", (PyCFunction)Kernel_read_state, METH_NOARGS,
     "read_state() -> (links, velocities, motor_torques) through the C API"},
    {"transmitted_torques", (PyCFunction)Kernel_transmitted, METH_NOARGS,
     "transmitted_torques() -> the drives' motor torques after the last step"},
    {"take_joints", (PyCFunction)Kernel_take_joints, METH_O,
     "take_joints(joint_states): getJointStates of the drives after the last step"},
    {NULL, NULL, 0, NULL}
};

static PyTypeObject KernelType = {
    PyVarObject_HEAD_INIT(NULL, 0)
    .tp_name = "exoter_core.world._step_kernel.StepKernel",
    .tp_basicsize = sizeof(Kernel),
    .tp_flags = Py_TPFLAGS_DEFAULT,
    .tp_doc = "The soil model of every wheel and every drive, one physics step per call.",
    .tp_new = PyType_GenericNew,
    .tp_init = (initproc)Kernel_init,
    .tp_dealloc = (destructor)Kernel_dealloc,
    .tp_methods = Kernel_methods,
};

static PyObject *mod_hypot(PyObject *Py_UNUSED(m), PyObject *const *args, Py_ssize_t nargs)
{
    if (nargs != 2) {
        PyErr_SetString(PyExc_TypeError, "hypot(x, y)");
        return NULL;
    }
    double a = PyFloat_AsDouble(args[0]), b = PyFloat_AsDouble(args[1]);
    if (PyErr_Occurred()) return NULL;
    return PyFloat_FromDouble(py_hypot(a, b));
}

static PyMethodDef module_methods[] = {
    {"hypot", (PyCFunction)(void (*)(void))mod_hypot, METH_FASTCALL,
     "the kernel's hypot (CPython's math.hypot algorithm), for the tests"},
    {NULL, NULL, 0, NULL}
};

static struct PyModuleDef module = {
    PyModuleDef_HEAD_INIT, "exoter_core.world._step_kernel",
    "The compiled physics step: the soil model and the joint drives (see soil.py, drives.py).",
    -1, module_methods
};

PyMODINIT_FUNC PyInit__step_kernel(void)
{
    if (PyType_Ready(&KernelType) < 0) return NULL;
    PyObject *m = PyModule_Create(&module);
    if (!m) return NULL;
    Py_INCREF(&KernelType);
    if (PyModule_AddObject(m, "StepKernel", (PyObject *)&KernelType) < 0) {
        Py_DECREF(&KernelType);
        Py_DECREF(m);
        return NULL;
    }
    return m;
}
