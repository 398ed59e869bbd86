/* foilx._foilx: the CPython extension under the foilx package. It turns
   Python arguments into the plain C types of pyfx_glue.h, calls the glue
   with the GIL released, and returns tuples, strings and bytearrays; the
   package (foilx/__init__.py) builds the dataclasses, Fractions and numpy
   arrays. Bad input raises ValueError with the library's one-line message. */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <string.h>
#include "pyfx_glue.h"

static pyfx_params *params_arg(PyObject *t)
{
    const char *text[PYFX_NPARAMS];
    char msg[PYFX_MSG];
    pyfx_params *p;
    if (!PyArg_ParseTuple(t, "zzzzzz;params: a tuple of 6 str or None", text + 0, text + 1, text + 2,
                          text + 3, text + 4, text + 5))
        return NULL;
    Py_BEGIN_ALLOW_THREADS
    p = pyfx_params_new(text, msg, sizeof msg);
    Py_END_ALLOW_THREADS
    if (p == NULL)
        PyErr_SetString(PyExc_ValueError, msg);
    return p;
}

/* the exact parameters as a tuple of "p/q" strings */
static PyObject *params_tuple(const pyfx_params *p)
{
    PyObject *t = PyTuple_New(PYFX_NPARAMS);
    if (t == NULL) return NULL;
    for (int i = 0; i < PYFX_NPARAMS; i++)
    {
        char *s = pyfx_params_get(p, i);
        PyObject *o = s ? PyUnicode_FromString(s) : PyErr_NoMemory();
        free(s);
        if (o == NULL) { Py_DECREF(t); return NULL; }
        PyTuple_SET_ITEM(t, i, o);
    }
    return t;
}

static PyObject *ball(const pyfx_ball *b)
{
    return Py_BuildValue("(ss)", b->mid, b->rad);
}

static PyObject *Cancelled;   /* foilx.Cancelled */

static PyObject *fail(int st, const char *msg)
{
    if (st == PYFX_CANCELLED)
    {
        /* Ctrl-C (KeyboardInterrupt) or the callback's own exception is set
           already; else the callback returned true */
        if (!PyErr_Occurred())
            PyErr_SetString(Cancelled, "cancelled by the progress callback");
        return NULL;
    }
    PyErr_SetString(st == PYFX_BAD_INPUT ? PyExc_ValueError : PyExc_MemoryError, msg);
    return NULL;
}

/* The progress of basins and scattering runs, called by the library from
   this thread while the GIL is released: takes the GIL, stops on a signal
   (Ctrl-C: KeyboardInterrupt), calls the user's callable (stage, done,
   total) if any; an exception or a true return cancels. */
typedef struct { PyObject *callable; } progress_arg;

static int progress(void *arg, const char *stage, long done, long total)
{
    progress_arg *P = arg;
    int stop = 0;
    PyGILState_STATE g = PyGILState_Ensure();
    if (PyErr_CheckSignals() != 0)
        stop = 1;
    else if (P->callable != NULL && P->callable != Py_None)
    {
        PyObject *r = PyObject_CallFunction(P->callable, "sll", stage, done, total);
        stop = r == NULL ? 1 : PyObject_IsTrue(r) != 0;
        Py_XDECREF(r);
    }
    PyGILState_Release(g);
    return stop;
}

/* a list built by f(i) for i < n, or NULL */
#define BUILD_LIST(list, n, expr) do { \
        list = PyList_New(n); \
        for (long i_ = 0; list != NULL && i_ < (n); i_++) { \
            long i = i_; PyObject *o_ = (expr); \
            if (o_ == NULL) { Py_CLEAR(list); break; } \
            PyList_SET_ITEM(list, i_, o_); \
        } \
    } while (0)

static PyObject *bytes_of(const void *p, size_t n)
{
    return PyByteArray_FromStringAndSize((const char *) p, (Py_ssize_t) n);
}

static PyObject *py_equilibria(PyObject *self, PyObject *args)
{
    PyObject *pt, *eqs, *exc, *r = NULL, *pp;
    long digits;
    pyfx_equilibria E;
    char msg[PYFX_MSG];
    int st;
    (void) self;
    if (!PyArg_ParseTuple(args, "O!l", &PyTuple_Type, &pt, &digits))
        return NULL;
    pyfx_params *p = params_arg(pt);
    if (p == NULL) return NULL;
    Py_BEGIN_ALLOW_THREADS
    st = pyfx_equilibria_solve(&E, p, digits, msg, sizeof msg);
    Py_END_ALLOW_THREADS
    if (st != PYFX_OK)
    {
        pyfx_params_free(p);
        return fail(st, msg);
    }
    pp = params_tuple(p);
    BUILD_LIST(eqs, E.n, Py_BuildValue("(NNNNNNNNNssO)", ball(&E.eq[i].x), ball(&E.eq[i].y), ball(&E.eq[i].U),
                                       ball(&E.eq[i].h[0]), ball(&E.eq[i].h[1]),
                                       ball(&E.eq[i].lambda_re[0]), ball(&E.eq[i].lambda_im[0]),
                                       ball(&E.eq[i].lambda_re[1]), ball(&E.eq[i].lambda_im[1]),
                                       E.eq[i].potential, E.eq[i].phase, E.eq[i].on_axis ? Py_True : Py_False));
    BUILD_LIST(exc, E.nexcluded, Py_BuildValue("(NNs)", ball(&E.excluded[i].x), ball(&E.excluded[i].y),
                                               E.excluded[i].reason));
    if (pp && eqs && exc)
        r = Py_BuildValue("(NiOslNN)", pp, E.status, E.count_certified ? Py_True : Py_False, E.reason,
                          E.prec, eqs, exc);
    else
    {
        Py_XDECREF(pp); Py_XDECREF(eqs); Py_XDECREF(exc);
    }
    pyfx_equilibria_clear(&E);
    pyfx_params_free(p);
    return r;
}

static PyObject *py_bifurcation(PyObject *self, PyObject *args)
{
    PyObject *pt, *crit, *cells, *r = NULL, *pp;
    const char *lo, *hi;
    long prec, digits;
    pyfx_bifurcation T;
    char msg[PYFX_MSG];
    int st;
    (void) self;
    if (!PyArg_ParseTuple(args, "O!ssll", &PyTuple_Type, &pt, &lo, &hi, &prec, &digits))
        return NULL;
    pyfx_params *p = params_arg(pt);
    if (p == NULL) return NULL;
    Py_BEGIN_ALLOW_THREADS
    st = pyfx_bifurcation_compute(&T, p, lo, hi, prec, digits, msg, sizeof msg);
    Py_END_ALLOW_THREADS
    if (st != PYFX_OK)
    {
        pyfx_params_free(p);
        return fail(st, msg);
    }
    pp = params_tuple(p);
    BUILD_LIST(crit, T.ncrit, Py_BuildValue("(ssNssss(illllllls))", T.crit[i].polynomial, T.crit[i].coefficients,
                                            ball(&T.crit[i].value), T.crit[i].lo, T.crit[i].hi,
                                            T.crit[i].closed, T.crit[i].origin, T.crit[i].at_status,
                                            T.crit[i].at_n_axis + T.crit[i].at_n_off, T.crit[i].at_n_axis,
                                            T.crit[i].at_n_off, T.crit[i].at_n_saddle, T.crit[i].at_n_max,
                                            T.crit[i].at_n_min, T.crit[i].at_n_degenerate, T.crit[i].at_text));
    BUILD_LIST(cells, T.ncell, Py_BuildValue("(siiiiiiiilOOs)", T.cell[i].witness, T.cell[i].status,
                                             (int) T.cell[i].n_axis, (int) T.cell[i].n_off,
                                             (int) T.cell[i].n_off_x0, (int) T.cell[i].n_saddle,
                                             (int) T.cell[i].n_max, (int) T.cell[i].n_min,
                                             (int) T.cell[i].n_type_undecided, T.cell[i].n_core,
                                             T.cell[i].own_certified ? Py_True : Py_False,
                                             T.cell[i].core_certified ? Py_True : Py_False, T.cell[i].reason));
    if (pp && crit && cells)
        r = Py_BuildValue("(NisssldNNOOs)", pp, T.status, T.reason, T.lo, T.hi, T.npolys, T.seconds, crit, cells,
                          T.claim_checked ? Py_True : Py_False, T.claim_proven ? Py_True : Py_False,
                          T.claim_text);
    else
    {
        Py_XDECREF(pp); Py_XDECREF(crit); Py_XDECREF(cells);
    }
    pyfx_bifurcation_clear(&T);
    pyfx_params_free(p);
    return r;
}

static int dyn_opts_arg(pyfx_dyn_opts *o, PyObject *t)
{
    return PyArg_ParseTuple(t, "sdddddl;integrator options: (stepper, epsabs, epsrel, tmax, contact_gap, r_far, max_steps)",
                            &o->stepper, &o->epsabs, &o->epsrel, &o->tmax, &o->contact_gap, &o->r_far,
                            &o->max_steps);
}

/* the integrator options and the parameters of a dynamics call; NULL with
   the exception set */
static pyfx_params *dyn_args(pyfx_dyn_opts *o, PyObject *ot, PyObject *pt)
{
    if (!dyn_opts_arg(o, ot))
        return NULL;
    return params_arg(pt);
}

static PyObject *py_dyn_defaults(PyObject *self, PyObject *args)
{
    pyfx_dyn_opts o;
    double tmax;
    (void) self;
    if (!PyArg_ParseTuple(args, "d", &tmax))
        return NULL;
    pyfx_dyn_opts_init(&o, tmax);
    return Py_BuildValue("(sdddddl)", o.stepper, o.epsabs, o.epsrel, o.tmax, o.contact_gap, o.r_far,
                         o.max_steps);
}

static PyObject *py_trajectory(PyObject *self, PyObject *args)
{
    PyObject *pt, *ot, *r = NULL, *pp;
    double s0[4];
    long max_points;
    pyfx_dyn_opts o;
    pyfx_trajectory T;
    char msg[PYFX_MSG];
    int st;
    (void) self;
    if (!PyArg_ParseTuple(args, "O!(dddd)O!l", &PyTuple_Type, &pt, s0 + 0, s0 + 1, s0 + 2, s0 + 3,
                          &PyTuple_Type, &ot, &max_points))
        return NULL;
    pyfx_params *p = dyn_args(&o, ot, pt);
    if (p == NULL) return NULL;
    Py_BEGIN_ALLOW_THREADS
    st = pyfx_trajectory_run(&T, p, s0, &o, max_points, msg, sizeof msg);
    Py_END_ALLOW_THREADS
    if (st != PYFX_OK)
    {
        pyfx_params_free(p);
        return fail(st, msg);
    }
    pp = params_tuple(p);
    if (pp)
        r = Py_BuildValue("(NssddddllN)", pp, T.outcome, T.reason, T.t, T.t_contact, T.H0, T.drift, T.nsteps,
                          T.npoints, bytes_of(T.states, (size_t) T.npoints * 6 * sizeof(double)));
    pyfx_trajectory_clear(&T);
    pyfx_params_free(p);
    return r;
}

static PyObject *py_basins_defaults(PyObject *self, PyObject *noargs)
{
    pyfx_basins_opts b;
    (void) self; (void) noargs;
    pyfx_basins_opts_init(&b);
    return Py_BuildValue("(iiddddidiiii)", b.nx, b.ny, b.xlo, b.xhi, b.ylo, b.yhi, b.aimed, b.V, b.stride,
                         b.halo, b.symmetry, b.early);
}

static PyObject *py_basins(PyObject *self, PyObject *args)
{
    PyObject *pt, *ot, *r = NULL, *pp;
    pyfx_dyn_opts o;
    pyfx_basins_opts b;
    pyfx_basins B;
    progress_arg pa = { NULL };
    char msg[PYFX_MSG];
    int st;
    (void) self;
    pyfx_basins_opts_init(&b);
    if (!PyArg_ParseTuple(args, "O!O!(iiddddidiiii)|O", &PyTuple_Type, &pt, &PyTuple_Type, &ot, &b.nx, &b.ny,
                          &b.xlo, &b.xhi, &b.ylo, &b.yhi, &b.aimed, &b.V, &b.stride, &b.halo, &b.symmetry,
                          &b.early, &pa.callable))
        return NULL;
    b.progress = progress;
    b.progress_arg = &pa;
    pyfx_params *p = dyn_args(&o, ot, pt);
    if (p == NULL) return NULL;
    Py_BEGIN_ALLOW_THREADS
    st = pyfx_basins_compute(&B, p, &o, &b, msg, sizeof msg);
    Py_END_ALLOW_THREADS
    if (st != PYFX_OK)
    {
        pyfx_params_free(p);
        return fail(st, msg);
    }
    size_t N = (size_t) B.nx * (size_t) B.ny;
    pp = params_tuple(p);
    if (pp)
        r = Py_BuildValue("(NiiNNNNN(llllll)llddsssss)", pp, B.nx, B.ny, bytes_of(B.label, N),
                          bytes_of(B.time, N * sizeof(float)), bytes_of(B.integrated, N),
                          bytes_of(B.x, (size_t) B.nx * sizeof(double)), bytes_of(B.y, (size_t) B.ny * sizeof(double)),
                          B.count[0], B.count[1], B.count[2], B.count[3], B.count[4], B.count[5],
                          B.ntraj, B.nearly, B.max_drift, B.seconds,
                          pyfx_label_name(0), pyfx_label_name(1), pyfx_label_name(2), pyfx_label_name(3),
                          pyfx_label_name(4));
    pyfx_basins_clear(&B);
    pyfx_params_free(p);
    return r;
}

static PyObject *py_scatter_defaults(PyObject *self, PyObject *noargs)
{
    pyfx_scatter_opts s;
    (void) self; (void) noargs;
    pyfx_scatter_opts_init(&s);
    return Py_BuildValue("(ddddli)", s.E, s.y0, s.blo, s.bhi, s.n, s.early);
}

static PyObject *py_scatter(PyObject *self, PyObject *args)
{
    PyObject *pt, *ot, *r = NULL, *pp;
    pyfx_dyn_opts o;
    pyfx_scatter_opts so;
    pyfx_scatter S;
    progress_arg pa = { NULL };
    char msg[PYFX_MSG];
    int st;
    (void) self;
    pyfx_scatter_opts_init(&so);
    if (!PyArg_ParseTuple(args, "O!O!(ddddli)|O", &PyTuple_Type, &pt, &PyTuple_Type, &ot, &so.E, &so.y0, &so.blo,
                          &so.bhi, &so.n, &so.early, &pa.callable))
        return NULL;
    so.progress = progress;
    so.progress_arg = &pa;
    pyfx_params *p = dyn_args(&o, ot, pt);
    if (p == NULL) return NULL;
    Py_BEGIN_ALLOW_THREADS
    st = pyfx_scatter_compute(&S, p, &o, &so, msg, sizeof msg);
    Py_END_ALLOW_THREADS
    if (st != PYFX_OK)
    {
        pyfx_params_free(p);
        return fail(st, msg);
    }
    size_t n = (size_t) S.n, nd = n * sizeof(double);
    pp = params_tuple(p);
    if (pp)
        r = Py_BuildValue("(NlNNNNNNldd)", pp, S.n, bytes_of(S.b0, nd), bytes_of(S.theta, nd), bytes_of(S.b1, nd),
                          bytes_of(S.t, nd), bytes_of(S.drift, nd), bytes_of(S.outcome, n), S.nearly,
                          S.max_drift, S.seconds);
    pyfx_scatter_clear(&S);
    pyfx_params_free(p);
    return r;
}

static PyObject *pass_tuple(const pyfx_cert_opts *c, int q);

static PyObject *py_cert_defaults(PyObject *self, PyObject *noargs)
{
    pyfx_cert_opts c;
    (void) self; (void) noargs;
    pyfx_cert_opts_init(&c);
    return Py_BuildValue("(iid)", c.passes, c.lohner, c.tmax);
}

/* (method, bits, order) of each pass, or None for a pass the options refuse */
static PyObject *cert_passes(const pyfx_cert_opts *c)
{
    PyObject *l;
    BUILD_LIST(l, c->passes, pass_tuple(c, (int) i + 1));
    return l;
}

static PyObject *pass_tuple(const pyfx_cert_opts *c, int q)
{
    const char *m = NULL;
    long prec = 0, order = 0;
    if (pyfx_cert_pass(&m, &prec, &order, c, q) != PYFX_OK)
        Py_RETURN_NONE;
    return Py_BuildValue("(sll)", m, prec, order);
}

static PyObject *py_basins_certify(PyObject *self, PyObject *args)
{
    PyObject *pt, *hint_obj, *r = NULL, *pp, *reasons, *passes;
    pyfx_basins_opts b;
    pyfx_cert_opts c;
    pyfx_basins_cert C;
    progress_arg pa = { NULL };
    Py_buffer hint = { 0 };
    char msg[PYFX_MSG];
    int st;
    (void) self;
    pyfx_basins_opts_init(&b);
    pyfx_cert_opts_init(&c);
    if (!PyArg_ParseTuple(args, "O!(iiddddidiiii)(iid)O|O", &PyTuple_Type, &pt, &b.nx, &b.ny, &b.xlo, &b.xhi,
                          &b.ylo, &b.yhi, &b.aimed, &b.V, &b.stride, &b.halo, &b.symmetry, &b.early, &c.passes,
                          &c.lohner, &c.tmax, &hint_obj, &pa.callable))
        return NULL;
    if (hint_obj != Py_None)
    {
        if (PyObject_GetBuffer(hint_obj, &hint, PyBUF_SIMPLE) != 0)
            return NULL;
        if (b.nx < 0 || b.ny < 0 || hint.len != (Py_ssize_t) b.nx * b.ny)
        {
            PyErr_Format(PyExc_ValueError, "hint: %zd labels for a %d x %d grid", hint.len, b.nx, b.ny);
            PyBuffer_Release(&hint);
            return NULL;
        }
    }
    c.progress = progress;
    c.progress_arg = &pa;
    pyfx_params *p = params_arg(pt);
    if (p == NULL)
    {
        if (hint.obj) PyBuffer_Release(&hint);
        return NULL;
    }
    Py_BEGIN_ALLOW_THREADS
    st = pyfx_basins_certify(&C, p, &b, &c, hint.obj ? (const unsigned char *) hint.buf : NULL, msg, sizeof msg);
    Py_END_ALLOW_THREADS
    if (hint.obj) PyBuffer_Release(&hint);
    if (st != PYFX_OK)
    {
        pyfx_params_free(p);
        return fail(st, msg);
    }
    size_t N = (size_t) C.nx * (size_t) C.ny;
    pp = params_tuple(p);
    BUILD_LIST(reasons, C.nreasons, PyUnicode_FromString(C.reasons[i]));
    passes = cert_passes(&c);
    if (pp && reasons && passes)
        r = Py_BuildValue("(NiiNNNNNNNNNN(llllll)ll(llll)lllddi)", pp, C.nx, C.ny, bytes_of(C.label, N),
                          bytes_of(C.pass, N), bytes_of(C.t_lo, N * sizeof(double)),
                          bytes_of(C.t_hi, N * sizeof(double)), bytes_of(C.nsteps, N * sizeof(int)),
                          bytes_of(C.reason, N), reasons, bytes_of(C.x, (size_t) C.nx * sizeof(double)),
                          bytes_of(C.y, (size_t) C.ny * sizeof(double)), passes,
                          C.count[0], C.count[1], C.count[2], C.count[3], C.count[4], C.count[5],
                          C.ndomain, C.ncert, C.nrun[0], C.nrun[1], C.nrun[2], C.nrun[3],
                          C.hint_agree, C.hint_disagree, C.hint_undecided, C.seconds, C.cpu_seconds, C.threads);
    else
    {
        Py_XDECREF(pp); Py_XDECREF(reasons); Py_XDECREF(passes);
    }
    pyfx_basins_cert_clear(&C);
    pyfx_params_free(p);
    return r;
}

static PyObject *py_rational(PyObject *self, PyObject *args)
{
    const char *text;
    (void) self;
    if (!PyArg_ParseTuple(args, "s", &text))
        return NULL;
    char *s = pyfx_rational_normalise(text);
    if (s == NULL)
        Py_RETURN_NONE;
    PyObject *r = PyUnicode_FromString(s);
    free(s);
    return r;
}

static PyObject *py_info(PyObject *self, PyObject *noargs)
{
    (void) self; (void) noargs;
    return Py_BuildValue("(ss)", pyfx_version(), pyfx_steppers());
}

static PyMethodDef methods[] = {
    { "equilibria", py_equilibria, METH_VARARGS, "(params, digits): raw certified equilibria" },
    { "bifurcation", py_bifurcation, METH_VARARGS, "(params, lo, hi, prec, digits): raw bifurcation table" },
    { "dyn_defaults", py_dyn_defaults, METH_VARARGS, "(tmax): the integrator's default options" },
    { "trajectory", py_trajectory, METH_VARARGS, "(params, s0, opts, max_points): raw trajectory" },
    { "basins_defaults", py_basins_defaults, METH_NOARGS, "the basins' default options" },
    { "basins", py_basins, METH_VARARGS, "(params, opts, basins_opts[, progress]): raw basins" },
    { "scatter_defaults", py_scatter_defaults, METH_NOARGS, "the scattering runs' default options" },
    { "scatter", py_scatter, METH_VARARGS, "(params, opts, scatter_opts[, progress]): raw scattering runs" },
    { "cert_defaults", py_cert_defaults, METH_NOARGS, "the certified basins' default options (passes, lohner, tmax)" },
    { "basins_certify", py_basins_certify, METH_VARARGS,
      "(params, basins_opts, cert_opts, hint[, progress]): raw certified basins" },
    { "rational", py_rational, METH_VARARGS, "(text): the exact rational as 'p/q', or None" },
    { "info", py_info, METH_NOARGS, "(version, stepper names)" },
    { NULL, NULL, 0, NULL }
};

static struct PyModuleDef module = {
    PyModuleDef_HEAD_INIT, "_foilx", "the C extension under the foilx package (use foilx, not this)",
    -1, methods, NULL, NULL, NULL, NULL
};

PyMODINIT_FUNC PyInit__foilx(void)
{
    PyObject *m = PyModule_Create(&module);
    if (m == NULL)
        return NULL;
    Cancelled = PyErr_NewExceptionWithDoc("_foilx.Cancelled",
                                          "a computation stopped by its progress callback (it returned true)",
                                          NULL, NULL);
    if (Cancelled == NULL || PyModule_AddObject(m, "Cancelled", Cancelled) != 0)
    {
        Py_XDECREF(Cancelled);
        Py_DECREF(m);
        return NULL;
    }
    Py_INCREF(Cancelled);   /* the module's reference was stolen; keep ours */
    return m;
}
