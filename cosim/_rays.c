/* Range finders against the road borders, compiled: the inner loop of cosim.geometry.Track.range_finders.
 *
 * cast(window, x, y, yaw, angles, max_range) -> list of n distances [m]
 *
 *   window: the border window of Track._border_window, complex128 (x + iy [m]) laid out as
 *           [placeholder, placeholder, NaN, left vertices..., NaN, right vertices..., NaN];
 *   x, y, yaw: the ray origin [m] and the car's heading [rad];
 *   angles: float64 (n,), the ray angles [rad] clockwise from the heading;
 *   max_range: finite and > 0 [m].
 *
 * Ray k points along theta = yaw - angle_k; a vertex at q = vertex - origin lies side = -sin(theta) qx +
 * cos(theta) qy off the ray's line (+ = left) and along = cos(theta) qx + sin(theta) qy along it (the numpy
 * version's basis rows, i exp(i theta) and exp(i theta)).
 *
 * For each ray: the smallest positive intersection distance with a border segment (two consecutive
 * vertices on both sides of the ray line, neither NaN, not lying on the line), else max_range. This is the
 * same arithmetic as the numpy version (side, along, r = along_a - side_a * (along_b - along_a) / (side_b -
 * side_a)), evaluated per segment without the (2n, W) matrix; contraction to FMA is disabled so the sums
 * round as numpy's do (agreement is tested to 1e-9 m).
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <math.h>

#if defined(__GNUC__) || defined(__clang__)
#pragma STDC FP_CONTRACT OFF
#endif

static PyObject *cast(PyObject *self, PyObject *args) {
    Py_buffer win, bas;
    double x, y, yaw, max_range;
    (void)self;
    if (!PyArg_ParseTuple(args, "y*dddy*d", &win, &x, &y, &yaw, &bas, &max_range)) {
        return NULL;
    }
    PyObject *out = NULL;
    Py_ssize_t w = win.len / (Py_ssize_t)(2 * sizeof(double));
    Py_ssize_t n = bas.len / (Py_ssize_t)sizeof(double);
    if (win.len % (Py_ssize_t)(2 * sizeof(double)) || bas.len % (Py_ssize_t)sizeof(double) || n == 0) {
        PyErr_SetString(PyExc_ValueError, "cast: window must be complex128 and angles float64");
        goto done;
    }
    const double *v = (const double *)win.buf;
    const double *ang = (const double *)bas.buf;
    out = PyList_New(n);
    if (out == NULL) {
        goto done;
    }
    for (Py_ssize_t k = 0; k < n; k++) {
        const double theta = yaw - ang[k];
        const double c = cos(theta), sn = sin(theta);
        const double s0 = -sn, s1 = c; /* side row */
        const double a0 = c, a1 = sn;  /* along row */
        double best = max_range;
        double qx = v[6] - x, qy = v[7] - y;  /* vertex 3: the first after the leading NaN */
        double sp = s0 * qx + s1 * qy, ap = a0 * qx + a1 * qy;
        for (Py_ssize_t j = 4; j < w; j++) {
            qx = v[2 * j] - x;
            qy = v[2 * j + 1] - y;
            const double sc = s0 * qx + s1 * qy, ac = a0 * qx + a1 * qy;
            if (sp * sc <= 0.0) { /* false for NaN: segments through a NaN vertex do not exist */
                const double den = sc - sp;
                if (den != 0.0) {
                    const double r = ap - sp * (ac - ap) / den;
                    if (r > 0.0 && r < best) {
                        best = r;
                    }
                }
            }
            sp = sc;
            ap = ac;
        }
        PyObject *f = PyFloat_FromDouble(best);
        if (f == NULL) {
            Py_CLEAR(out);
            goto done;
        }
        PyList_SET_ITEM(out, k, f);
    }
done:
    PyBuffer_Release(&win);
    PyBuffer_Release(&bas);
    return out;
}

static PyMethodDef methods[] = {
    {"cast", cast, METH_VARARGS, "Ray distances [m] to the border window (see the module source)."},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "cosim._rays", "Compiled range finders.", -1, methods};

PyMODINIT_FUNC PyInit__rays(void) { return PyModule_Create(&module); }
