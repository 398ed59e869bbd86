#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include "dyn_integrate.h"

const dyn_method dyn_methods[] = {
    { "rk8pd", &gsl_odeiv2_step_rk8pd, 0, "Prince-Dormand 8(9), explicit (default)" },
    { "rkck", &gsl_odeiv2_step_rkck, 0, "Cash-Karp 4(5), explicit" },
    { "rkf45", &gsl_odeiv2_step_rkf45, 0, "Runge-Kutta-Fehlberg 4(5), explicit" },
    { "rk4", &gsl_odeiv2_step_rk4, 0, "classical Runge-Kutta 4, explicit" },
    { "rk2", &gsl_odeiv2_step_rk2, 0, "Runge-Kutta 2(3), explicit" },
    { "rk4imp", &gsl_odeiv2_step_rk4imp, 1, "Gauss-Legendre 4, implicit (symplectic)" },
    { "bsimp", &gsl_odeiv2_step_bsimp, 1, "Bulirsch-Stoer (Bader-Deuflhard), implicit" },
    { "msadams", &gsl_odeiv2_step_msadams, 0, "variable-order Adams, multistep" },
    { NULL, NULL, 0, NULL }
};

const dyn_method *dyn_method_find(const char *name)
{
    for (const dyn_method *m = dyn_methods; m->name != NULL; m++)
        if (!strcmp(m->name, name))
            return m;
    return NULL;
}

static char method_names[256];

static void method_names_fill(void)
{
    for (const dyn_method *m = dyn_methods; m->name != NULL; m++)
    {
        if (m != dyn_methods)
            strcat(method_names, "|");
        strcat(method_names, m->name);
    }
}

/* filled once (pthread_once): it used to be filled lazily without a lock */
const char *dyn_method_names(void)
{
    static pthread_once_t once = PTHREAD_ONCE_INIT;
    pthread_once(&once, method_names_fill);
    return method_names;
}

const char *dyn_outcome_name(dyn_outcome o)
{
    switch (o)
    {
        case DYN_FALLS_LEFT: return "falls-left";
        case DYN_FALLS_RIGHT: return "falls-right";
        case DYN_ESCAPES: return "escapes";
        case DYN_UNDECIDED: return "undecided";
        default: return "failed";
    }
}

void dyn_opts_init(dyn_opts_t o)
{
    o->stepper = "rk8pd";
    o->epsabs = 1e-12;
    o->epsrel = 1e-12;
    o->h0 = 1e-3;
    o->tmax = 200;
    o->contact_gap = 1e-4;
    o->r_far = 0;
    o->max_steps = 1000000;
    o->locate = 1;
    o->early = NULL;
}

int dyn_opts_validate(const dyn_opts_t o, char *msg, size_t len)
{
    if (o->stepper == NULL || dyn_method_find(o->stepper) == NULL)
        snprintf(msg, len, "unknown stepper '%s' (one of %s)", o->stepper ? o->stepper : "",
                 dyn_method_names());
    else if (!(o->epsabs >= 0) || !(o->epsrel >= 0) || !isfinite(o->epsabs) || !isfinite(o->epsrel))
        snprintf(msg, len, "tolerances must be finite and >= 0 (got epsabs %g, epsrel %g)",
                 o->epsabs, o->epsrel);
    else if (o->epsabs == 0 && o->epsrel == 0)
        snprintf(msg, len, "tolerances epsabs and epsrel cannot both be 0");
    else if (!(o->tmax > 0) || !isfinite(o->tmax))
        snprintf(msg, len, "time limit tmax %g must be positive and finite", o->tmax);
    else if (!(o->h0 > 0) || !isfinite(o->h0))
        snprintf(msg, len, "first step h0 %g must be positive", o->h0);
    else if (!(o->contact_gap > 0 && o->contact_gap < 1))
        snprintf(msg, len, "contact gap %g must lie in (0, 1)", o->contact_gap);
    else if (!(o->r_far >= 0) || !isfinite(o->r_far))
        snprintf(msg, len, "escape radius r_far %g must be >= 0 (0: automatic)", o->r_far);
    else if (o->max_steps < 1)
        snprintf(msg, len, "max_steps %ld must be >= 1", o->max_steps);
    else
        return 1;
    return 0;
}

/* First-order jets (value and the two partials) for the fast gradient. */
typedef struct { double v, x, y; } dual1;

static inline dual1 dual1_add(dual1 a, dual1 b) { dual1 r = { a.v + b.v, a.x + b.x, a.y + b.y }; return r; }
static inline dual1 dual1_sub(dual1 a, dual1 b) { dual1 r = { a.v - b.v, a.x - b.x, a.y - b.y }; return r; }
static inline dual1 dual1_scale(dual1 a, double c) { dual1 r = { c * a.v, c * a.x, c * a.y }; return r; }
static inline dual1 dual1_mul(dual1 a, dual1 b)
{
    dual1 r = { a.v * b.v, a.x * b.v + a.v * b.x, a.y * b.v + a.v * b.y };
    return r;
}
static inline dual1 dual1_div(dual1 a, dual1 b)
{
    double u = 1.0 / b.v, q = a.v * u;
    dual1 r = { q, (a.x - q * b.x) * u, (a.y - q * b.y) * u };
    return r;
}
static inline dual1 dual1_log(dual1 a)
{
    double u = 1.0 / a.v;
    dual1 r = { log(a.v), a.x * u, a.y * u };
    return r;
}
static inline dual1 dual1_const(double c) { dual1 r = { c, 0, 0 }; return r; }

/* (1.4) term by term, the same expression as model_d.c (tested against it). */
void dyn_d_grad(double *U, double *grad, const model_d_t M, double x0, double y0)
{
    dual1 x = { x0, 1, 0 }, y = { y0, 0, 1 };
    dual1 R2 = dual1_const(M->R * M->R), one = dual1_const(1.0);
    dual1 xp = dual1_add(x, dual1_const(M->a)), xm = dual1_sub(x, dual1_const(M->a));
    dual1 y2 = dual1_mul(y, y);
    dual1 D1 = dual1_add(dual1_mul(xp, xp), y2);
    dual1 D2 = dual1_add(dual1_mul(xm, xm), y2);
    dual1 r2ma2 = dual1_sub(dual1_add(dual1_mul(x, x), y2), dual1_const(M->a * M->a));
    dual1 num3 = dual1_sub(dual1_mul(R2, R2), dual1_scale(dual1_mul(R2, r2ma2), 2.0));
    dual1 L1 = dual1_log(dual1_sub(one, dual1_div(R2, D1)));
    dual1 L2 = dual1_log(dual1_sub(one, dual1_div(R2, D2)));
    dual1 L3 = dual1_log(dual1_add(one, dual1_div(num3, dual1_mul(D1, D2))));
    dual1 u = dual1_add(dual1_add(dual1_scale(L1, M->q1 * M->q1), dual1_scale(L2, M->q2 * M->q2)),
                  dual1_scale(L3, M->q1 * M->q2));
    u = dual1_scale(u, M->c);
    if (U != NULL)
        *U = u.v;
    grad[0] = u.x;
    grad[1] = u.y;
}

double dyn_d_contact_gap(const model_d_t M, int k, double gap, double x, double y)
{
    double d = hypot(x + (k == 0 ? M->a : -M->a), y);
    return d / M->R - 1 - gap;
}

static int rhs(double t, const double *s, double *ds, void *params)
{
    dyn_integrator_struct *I = params;
    const model_d_struct *M = &I->M;
    double g[2];
    (void) t;
    I->nrhs++;
    /* Outside the domain the potential is undefined: make the stepper retry
       with a smaller step (GSL halves h on GSL_FAILURE). */
    if (!model_d_in_domain(M, s[0], s[1]))
        return GSL_FAILURE;
    dyn_d_grad(NULL, g, M, s[0], s[1]);
    if (!isfinite(g[0]) || !isfinite(g[1]))
        return GSL_FAILURE;
    ds[0] = s[2] / M->mu;
    ds[1] = s[3] / M->mu;
    ds[2] = -g[0];
    ds[3] = -g[1];
    return GSL_SUCCESS;
}

static int jac(double t, const double *s, double *J, double *dfdt, void *params)
{
    dyn_integrator_struct *I = params;
    const model_d_struct *M = &I->M;
    double h[3];
    (void) t;
    if (!model_d_in_domain(M, s[0], s[1]))
        return GSL_FAILURE;
    model_d_eval(NULL, NULL, h, M, s[0], s[1]);
    memset(J, 0, 16 * sizeof(double));
    J[0 * 4 + 2] = 1 / M->mu;
    J[1 * 4 + 3] = 1 / M->mu;
    J[2 * 4 + 0] = -h[0];
    J[2 * 4 + 1] = -h[1];
    J[3 * 4 + 0] = -h[1];
    J[3 * 4 + 1] = -h[2];
    memset(dfdt, 0, 4 * sizeof(double));
    return GSL_SUCCESS;
}

int dyn_integrator_init(dyn_integrator_t I, const model_d_t M, const dyn_opts_t o)
{
    char msg[256];
    memset(I, 0, sizeof *I);
    if (!dyn_opts_validate(o, msg, sizeof msg))
        return -1;
    I->M = *M;
    I->opts = *o;
    I->method = dyn_method_find(o->stepper);
    I->sys.function = rhs;
    I->sys.jacobian = jac;
    I->sys.dimension = 4;
    I->sys.params = I;
    I->drv = gsl_odeiv2_driver_alloc_y_new(&I->sys, *I->method->type, o->h0, o->epsabs, o->epsrel);
    I->loc = gsl_odeiv2_step_alloc(gsl_odeiv2_step_rk8pd, 4);
    I->r_far = o->r_far > 0 ? o->r_far : 10 * (M->a + M->R);
    if (I->drv == NULL || I->loc == NULL)
    {
        dyn_integrator_clear(I);
        return -1;
    }
    return 0;
}

void dyn_integrator_clear(dyn_integrator_t I)
{
    if (I->drv != NULL)
        gsl_odeiv2_driver_free(I->drv);
    if (I->loc != NULL)
        gsl_odeiv2_step_free(I->loc);
    I->drv = NULL;
    I->loc = NULL;
}

static double energy(const model_d_struct *M, const double *s)
{
    double U, g[2];
    dyn_d_grad(&U, g, M, s[0], s[1]);
    return (s[2] * s[2] + s[3] * s[3]) / (2 * M->mu) + U;
}

/* Takes one step of length tau from (t0, y0) with the locating stepper into
   y; returns the event function k there, or -HUGE_VAL if the step failed
   (it left the domain: the contact is behind). */
static double try_tau(dyn_integrator_struct *I, int k, double t0, const double *y0,
                      double tau, double *y)
{
    double err[4];
    memcpy(y, y0, 4 * sizeof(double));
    gsl_odeiv2_step_reset(I->loc);
    if (gsl_odeiv2_step_apply(I->loc, t0, tau, y, err, NULL, NULL, &I->sys) != GSL_SUCCESS)
        return -HUGE_VAL;
    double g = dyn_d_contact_gap(&I->M, k, I->opts.contact_gap, y[0], y[1]);
    return isfinite(g) ? g : -HUGE_VAL;
}

/* Illinois regula falsi for the zero of event k in (0, h] of the step from
   (t0, y0), given g(0) = ga > 0 >= g(h) = gb. Writes the located time and
   state. Steps that leave the domain count as "past the event" (bisection). */
static void locate(double *t_ev, double *s_ev, dyn_integrator_struct *I, int k,
                   double t0, const double *y0, double h, double ga, double gb,
                   const double *y1)
{
    double a = 0, b = h, y[4], yb[4];
    int side = 0;
    memcpy(yb, y1, sizeof yb);
    for (int it = 0; it < 80; it++)
    {
        double c;
        if (isfinite(gb) && gb < ga)
            c = b - gb * (b - a) / (gb - ga);
        else
            c = 0.5 * (a + b);
        if (!(c > a && c < b))
            c = 0.5 * (a + b);
        double gc = try_tau(I, k, t0, y0, c, y);
        if (fabs(gc) < 1e-14)
        {
            /* c is at the event: take it, whichever side it fell on (keeping
               the old b here could leave a much larger gap at b). */
            b = c;
            memcpy(yb, y, sizeof yb);
            break;
        }
        if (gc > 0)
        {
            a = c;
            ga = gc;
            if (side == -1 && isfinite(gb))
                gb *= 0.5;
            side = -1;
        }
        else
        {
            b = c;
            gb = gc;
            memcpy(yb, y, sizeof yb);
            if (side == 1)
                ga *= 0.5;
            side = 1;
        }
        if (b - a <= 4e-16 * (fabs(t0) + h))
            break;
    }
    /* b is at or just past the event; its state is the located one. */
    *t_ev = t0 + b;
    memcpy(s_ev, yb, sizeof yb);
}

void dyn_integrator_run(dyn_result_t res, dyn_integrator_t I, const double *s0,
                        dyn_observer obs, void *arg)
{
    const model_d_struct *M = &I->M;
    double y[4], yprev[4], t = 0, tprev, h = I->opts.h0, U0, g0[2];
    const double gap = I->opts.contact_gap;
    memset(res, 0, sizeof *res);
    memcpy(y, s0, sizeof y);
    res->outcome = DYN_FAILED;
    res->reason = "initial position inside a contact disc";
    I->nrhs = 0;
    if (!model_d_in_domain(M, y[0], y[1]))
        return;
    dyn_d_grad(&U0, g0, M, y[0], y[1]);
    double T0 = (y[2] * y[2] + y[3] * y[3]) / (2 * M->mu);
    double E = T0 + U0, scale = T0 + fabs(U0);
    if (!(scale > 0) || !isfinite(E))
    {
        res->reason = "the energy is not finite at the initial state";
        return;
    }
    res->H0 = E;
    res->reason = NULL;
    gsl_odeiv2_driver_reset_hstart(I->drv, h);
    if (obs != NULL && obs(arg, t, y))
    {
        res->outcome = DYN_UNDECIDED;
        res->reason = "stopped";
        goto done;
    }
    double gl = dyn_d_contact_gap(M, 0, gap, y[0], y[1]);
    double gr = dyn_d_contact_gap(M, 1, gap, y[0], y[1]);
    if (gl <= 0 || gr <= 0)
    {
        res->outcome = gl <= 0 ? DYN_FALLS_LEFT : DYN_FALLS_RIGHT;
        goto done;
    }
    for (;;)
    {
        memcpy(yprev, y, sizeof y);
        tprev = t;
        if (res->nsteps >= I->opts.max_steps)
        {
            res->outcome = DYN_UNDECIDED;
            res->reason = "step budget exhausted";
            break;
        }
        int st = gsl_odeiv2_evolve_apply(I->drv->e, I->drv->c, I->drv->s, &I->sys, &t,
                                         I->opts.tmax, &h, y);
        if (st != GSL_SUCCESS)
        {
            /* The step size collapsed: this happens at a contact that the
               gap test did not see (a step never ended beyond the gap). */
            memcpy(y, yprev, sizeof y);
            t = tprev;
            gl = dyn_d_contact_gap(M, 0, gap, y[0], y[1]);
            gr = dyn_d_contact_gap(M, 1, gap, y[0], y[1]);
            if (fmin(gl, gr) < 1e-3)
                res->outcome = gl < gr ? DYN_FALLS_LEFT : DYN_FALLS_RIGHT;
            else
            {
                res->outcome = DYN_FAILED;
                res->reason = "the step size collapsed away from a contact";
            }
            break;
        }
        res->nsteps++;
        double H = energy(M, y);
        double dr = fabs(H - E) / scale;
        if (dr > res->drift || !isfinite(dr))
            res->drift = isfinite(dr) ? dr : HUGE_VAL;
        double ngl = dyn_d_contact_gap(M, 0, gap, y[0], y[1]);
        double ngr = dyn_d_contact_gap(M, 1, gap, y[0], y[1]);
        if (ngl <= 0 || ngr <= 0)
        {
            int k = (ngl <= 0 && (ngr > 0 || ngl < ngr)) ? 0 : 1;
            if (I->opts.locate)
            {
                double tl = t, sl[4], tr = t, sr[4];
                memcpy(sl, y, sizeof sl);
                memcpy(sr, y, sizeof sr);
                if (ngl <= 0)
                    locate(&tl, sl, I, 0, tprev, yprev, t - tprev, gl, ngl, y);
                if (ngr <= 0)
                    locate(&tr, sr, I, 1, tprev, yprev, t - tprev, gr, ngr, y);
                if (ngl <= 0 && ngr <= 0)
                    k = tl <= tr ? 0 : 1;
                t = k == 0 ? tl : tr;
                memcpy(y, k == 0 ? sl : sr, sizeof y);
                H = energy(M, y);
                dr = fabs(H - E) / scale;
                if (isfinite(dr) && dr > res->drift)
                    res->drift = dr;
            }
            res->outcome = k == 0 ? DYN_FALLS_LEFT : DYN_FALLS_RIGHT;
            break;
        }
        gl = ngl;
        gr = ngr;
        if (I->opts.early != NULL)
        {
            double tb;
            int k = dyn_early_decided(&tb, I->opts.early, M, E, t, y);
            if (k >= 0)
            {
                if (obs != NULL)
                    obs(arg, t, y);
                res->outcome = k == 0 ? DYN_FALLS_LEFT : DYN_FALLS_RIGHT;
                res->early = 1;
                res->t_contact = tb;
                res->t = t;
                memcpy(res->s, y, sizeof y);
                res->nrhs = I->nrhs;
                return;
            }
        }
        if (obs != NULL && obs(arg, t, y))
        {
            res->outcome = DYN_UNDECIDED;
            res->reason = "stopped";
            goto done;
        }
        if (E > 0)
        {
            double r2 = y[0] * y[0] + y[1] * y[1], U, g[2];
            if (r2 >= I->r_far * I->r_far && y[0] * y[2] + y[1] * y[3] > 0)
            {
                dyn_d_grad(&U, g, M, y[0], y[1]);
                if (fabs(U) + fabs(y[0] * g[0] + y[1] * g[1]) <= 0.5 * E)
                {
                    res->outcome = DYN_ESCAPES;
                    break;
                }
            }
        }
        if (t >= I->opts.tmax)
        {
            res->outcome = DYN_UNDECIDED;
            res->reason = "time limit reached";
            break;
        }
    }
    if (res->outcome == DYN_FALLS_LEFT || res->outcome == DYN_FALLS_RIGHT)
    {
        /* Linear extrapolation of the distance to d = R. */
        double sx = y[0] + (res->outcome == DYN_FALLS_LEFT ? M->a : -M->a), sy = y[1];
        double d = hypot(sx, sy), dd = (sx * y[2] + sy * y[3]) / (d * M->mu);
        res->t_contact = dd < 0 ? t + (d - M->R) / -dd : HUGE_VAL;
    }
    if (obs != NULL && (res->outcome == DYN_FALLS_LEFT || res->outcome == DYN_FALLS_RIGHT))
        obs(arg, t, y);
done:
    res->t = t;
    memcpy(res->s, y, sizeof y);
    res->nrhs = I->nrhs;
}
