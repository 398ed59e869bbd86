/* Sedov's formula (1.1) by certified contour integration.

   F_x + i F_y = (i rho/2) oint (w')^2 dz + d/dt (rho S u + i rho oint z w' dz)
   on the foil's boundary z = z_c + R e^(i theta), with Arb's
   acb_calc_integrate (rigorous Gauss-Legendre with error bounds). w is the
   printed complex potential, parsed from the table and differentiated in
   ball arithmetic with hyper-dual numbers in (z, t): w' is the e1 part, and
   d/dt w' along the motion (z_c' = u, u' = udot, the contour moving with the
   foil) the e1 e2 part. The integrand is then meromorphic in theta (rational
   operations and exp only; conjugates apply to t-dependent constants), so
   Arb's holomorphy requirement holds wherever the evaluation is finite.

   The result is compared with the force derived from (1.4): -grad U from the
   certified model (model_arb_eval) for the two sources, and the exact a -> 0
   limit of -grad U (audit_rf) for the dipole of Remark 3.1, each with
   -rho pi R^2 udot. A verdict of disagreement needs a difference ball that
   excludes 0 at some state. */
#include <string.h>
#include <acb.h>
#include <acb_calc.h>
#include <flint/fmpq.h>
#include "audit_claims.h"
#include "audit_eval.h"
#include "model.h"
#include "params.h"
#include "output.h"

/* hyper-dual number v + d1 e1 + d2 e2 + d12 e1 e2 */
typedef struct { acb_t v, d1, d2, d12; } hd_struct;
typedef hd_struct hd_t[1];

static void hd_init(hd_t h) { acb_init(h->v); acb_init(h->d1); acb_init(h->d2); acb_init(h->d12); }
static void hd_clear(hd_t h) { acb_clear(h->v); acb_clear(h->d1); acb_clear(h->d2); acb_clear(h->d12); }
static void hd_set(hd_t r, const hd_t a) { acb_set(r->v, a->v); acb_set(r->d1, a->d1); acb_set(r->d2, a->d2); acb_set(r->d12, a->d12); }

/* r += x*y, skipping exact zeros (so an unused, indeterminate value of a
   logarithm never poisons a derivative) */
static void addmul_nz(acb_t r, const acb_t x, const acb_t y, slong prec)
{
    if (acb_is_zero(x) || acb_is_zero(y)) return;
    acb_addmul(r, x, y, prec);
}

static void hd_mul(hd_t r, const hd_t a, const hd_t b, slong prec)
{
    hd_t t;
    hd_init(t);
    addmul_nz(t->v, a->v, b->v, prec);
    addmul_nz(t->d1, a->v, b->d1, prec); addmul_nz(t->d1, a->d1, b->v, prec);
    addmul_nz(t->d2, a->v, b->d2, prec); addmul_nz(t->d2, a->d2, b->v, prec);
    addmul_nz(t->d12, a->v, b->d12, prec); addmul_nz(t->d12, a->d1, b->d2, prec);
    addmul_nz(t->d12, a->d2, b->d1, prec); addmul_nz(t->d12, a->d12, b->v, prec);
    hd_set(r, t);
    hd_clear(t);
}

static void hd_inv(hd_t r, const hd_t b, slong prec)
{
    hd_t t;
    acb_t i1, i2, i3;
    hd_init(t);
    acb_init(i1); acb_init(i2); acb_init(i3);
    acb_inv(i1, b->v, prec);
    acb_sqr(i2, i1, prec);
    acb_mul(i3, i2, i1, prec);
    acb_set(t->v, i1);
    acb_mul(t->d1, b->d1, i2, prec); acb_neg(t->d1, t->d1);
    acb_mul(t->d2, b->d2, i2, prec); acb_neg(t->d2, t->d2);
    acb_mul(t->d12, b->d12, i2, prec); acb_neg(t->d12, t->d12);
    if (!acb_is_zero(b->d1) && !acb_is_zero(b->d2))
    {
        acb_t u;
        acb_init(u);
        acb_mul(u, b->d1, b->d2, prec);
        acb_mul(u, u, i3, prec);
        acb_mul_2exp_si(u, u, 1);
        acb_add(t->d12, t->d12, u, prec);
        acb_clear(u);
    }
    hd_set(r, t);
    hd_clear(t);
    acb_clear(i1); acb_clear(i2); acb_clear(i3);
}

typedef struct
{
    const char *name;
    hd_struct *val;
}
hd_binding;

typedef struct
{
    hd_binding b[16];
    int n;
    arb_t pi;
}
hd_env;

static int hd_eval(hd_t r, audit_expr e, const hd_env *env, slong prec)
{
    hd_t a, b;
    int ok = 1;
    switch (e->kind)
    {
    case AX_NUM:
        hd_init(a);
        acb_set_fmpq(a->v, e->num, prec);
        hd_set(r, a);
        hd_clear(a);
        return 1;
    case AX_I:
        hd_init(a);
        acb_onei(a->v);
        hd_set(r, a);
        hd_clear(a);
        return 1;
    case AX_SYM:
        if (!strcmp(e->name, "pi"))
        {
            hd_init(a);
            acb_set_arb(a->v, env->pi);
            hd_set(r, a);
            hd_clear(a);
            return 1;
        }
        for (int k = 0; k < env->n; k++)
            if (!strcmp(env->b[k].name, e->name))
            {
                hd_set(r, env->b[k].val);
                return 1;
            }
        return 0;
    default:
        break;
    }
    hd_init(a);
    hd_init(b);
    ok = hd_eval(a, e->a, env, prec) && (e->b == NULL || hd_eval(b, e->b, env, prec));
    if (ok)
        switch (e->kind)
        {
        case AX_ADD: case AX_SUB:
            if (e->kind == AX_SUB) { acb_neg(b->v, b->v); acb_neg(b->d1, b->d1); acb_neg(b->d2, b->d2); acb_neg(b->d12, b->d12); }
            acb_add(r->v, a->v, b->v, prec); acb_add(r->d1, a->d1, b->d1, prec);
            acb_add(r->d2, a->d2, b->d2, prec); acb_add(r->d12, a->d12, b->d12, prec);
            break;
        case AX_NEG:
            acb_neg(r->v, a->v); acb_neg(r->d1, a->d1); acb_neg(r->d2, a->d2); acb_neg(r->d12, a->d12);
            break;
        case AX_MUL: hd_mul(r, a, b, prec); break;
        case AX_DIV: hd_inv(b, b, prec); hd_mul(r, a, b, prec); break;
        case AX_POW:
        {
            long n = e->exp < 0 ? -e->exp : e->exp;
            hd_t p;
            hd_init(p);
            acb_one(p->v);
            for (long k = 0; k < n; k++) hd_mul(p, p, a, prec);
            if (e->exp < 0) hd_inv(p, p, prec);
            hd_set(r, p);
            hd_clear(p);
            break;
        }
        case AX_CONJ:
            /* conjugates only of quantities that do not depend on z (t is real) */
            if (!acb_is_zero(a->d1) || !acb_is_zero(a->d12)) { ok = 0; break; }
            acb_conj(r->v, a->v); acb_zero(r->d1); acb_conj(r->d2, a->d2); acb_zero(r->d12);
            break;
        case AX_LOG:
        {
            /* only the derivatives are used: the value is left indeterminate */
            acb_t i1, i2;
            acb_init(i1); acb_init(i2);
            acb_inv(i1, a->v, prec);
            acb_sqr(i2, i1, prec);
            acb_indeterminate(r->v);
            acb_mul(r->d1, a->d1, i1, prec);
            acb_mul(r->d2, a->d2, i1, prec);
            acb_mul(r->d12, a->d12, i1, prec);
            acb_mul(i2, i2, a->d1, prec);
            acb_mul(i2, i2, a->d2, prec);
            acb_sub(r->d12, r->d12, i2, prec);
            acb_clear(i1); acb_clear(i2);
            break;
        }
        default: ok = 0; break;
        }
    hd_clear(a);
    hd_clear(b);
    return ok;
}

typedef struct
{
    audit_expr w;
    hd_env env;
    hd_t z, zc, u;            /* bindings (z is set per theta) */
    hd_t sym[8];              /* a, q1, q2, R, M, rho constants */
    acb_ptr zc0, u0;          /* heap vectors of length 1 */
    arb_t R, rho;
    int failed;
    int part;                 /* 0: whole integrand; 1: the (w')^2 term only; 2: the d/dt term only */
}
sedov_param;

/* the integrand of (1.1) without the rho S udot term */
static int sedov_integrand(acb_ptr out, const acb_t th, void *vp, slong order, slong prec)
{
    sedov_param *P = vp;
    (void) order;   /* meromorphic wherever finite: see the comment at the top */
    acb_t e, z0, dz, g, t;
    hd_t W;
    acb_init(e); acb_init(z0); acb_init(dz); acb_init(g); acb_init(t);
    hd_init(W);
    acb_mul_onei(e, th);
    acb_exp(e, e, prec);
    acb_mul_arb(z0, e, P->R, prec);
    acb_add(z0, z0, P->zc0, prec);           /* z = z_c + R e^(i theta) */
    acb_mul_arb(dz, e, P->R, prec);
    acb_mul_onei(dz, dz);                     /* dz/dtheta */
    acb_set(P->z->v, z0);
    acb_one(P->z->d1);
    acb_set(P->z->d2, P->u0);
    acb_zero(P->z->d12);
    if (!hd_eval(W, P->w, &P->env, prec))
    {
        P->failed = 1;
        acb_indeterminate(out);
    }
    else
    {
        /* (i rho/2) w'^2 + i rho (u w' + z d/dt w') */
        acb_sqr(g, W->d1, prec);
        acb_mul_2exp_si(g, g, -1);
        if (P->part == 2) acb_zero(g);
        acb_mul(t, P->u0, W->d1, prec);
        if (P->part != 1) acb_add(g, g, t, prec);
        acb_mul(t, z0, W->d12, prec);
        if (P->part != 1) acb_add(g, g, t, prec);
        acb_mul_onei(g, g);
        acb_mul_arb(g, g, P->rho, prec);
        acb_mul(out, g, dz, prec);
    }
    acb_clear(e); acb_clear(z0); acb_clear(dz); acb_clear(g); acb_clear(t);
    hd_clear(W);
    return 0;
}

typedef struct { fmpq_t a, q1, q2, R, rho, M, x, y, ux, uy, ax, ay; } state;

static void state_init(state *s)
{
    fmpq *f[] = { s->a, s->q1, s->q2, s->R, s->rho, s->M, s->x, s->y, s->ux, s->uy, s->ax, s->ay };
    for (int k = 0; k < 12; k++) fmpq_init(f[k]);
}

static void state_clear(state *s)
{
    fmpq *f[] = { s->a, s->q1, s->q2, s->R, s->rho, s->M, s->x, s->y, s->ux, s->uy, s->ax, s->ay };
    for (int k = 0; k < 12; k++) fmpq_clear(f[k]);
}

static void rand_q(fmpq_t r, flint_rand_t st, long lo, long hi, long den)
{
    long n = lo * den + (long) n_randint(st, (ulong) ((hi - lo) * den + 1));
    fmpq_set_si(r, n, (ulong) den);
}

/* squared distance from (x, y) to (px, 0) minus d^2, exact */
static int farther(const fmpq_t x, const fmpq_t y, const fmpq_t px, const fmpq_t d)
{
    fmpq_t t, u;
    fmpq_init(t); fmpq_init(u);
    fmpq_sub(t, x, px);
    fmpq_mul(t, t, t);
    fmpq_mul(u, y, y);
    fmpq_add(t, t, u);
    fmpq_mul(u, d, d);
    int r = fmpq_cmp(t, u) > 0;
    fmpq_clear(t); fmpq_clear(u);
    return r;
}

/* Exact value of a rational function at the state (complex rational). */
static void rf_at_state(acb_t res, const audit_rf_t f, const state *s, slong prec)
{
    static const char *names[] = { "a", "q1", "q2", "R", "rho", "M", "x", "y", "vx", "vy", "ax", "ay" };
    const fmpq *vals[] = { s->a, s->q1, s->q2, s->R, s->rho, s->M, s->x, s->y, s->ux, s->uy, s->ax, s->ay };
    audit_rf_t g, c;
    audit_rf_init(g); audit_rf_init(c);
    audit_rf_set(g, f);
    for (int k = 0; k < 12; k++)
    {
        fmpq_mpoly_set_fmpq(c->num, vals[k], audit_rf_ctx());
        fmpq_mpoly_one(c->den, audit_rf_ctx());
        audit_rf_subs(g, g, audit_rf_var(names[k]), c);
    }
    /* what remains is p(pi, I)/q(pi): evaluate pi as a ball */
    arb_t pi;
    acb_t I, num, den;
    arb_init(pi); acb_init(I); acb_init(num); acb_init(den);
    arb_const_pi(pi, prec);
    acb_onei(I);
    acb_struct vals2[AUDIT_NVARS];
    for (int k = 0; k < AUDIT_NVARS; k++) acb_init(vals2 + k);
    acb_set_arb(vals2 + audit_rf_var("pi"), pi);
    acb_set(vals2 + AUDIT_VAR_I, I);
    /* evaluate via the fmpz_mpoly route: numerator and denominator term by term */
    for (int side = 0; side < 2; side++)
    {
        const fmpq_mpoly_struct *p = side ? g->den : g->num;
        acb_ptr out = side ? den : num;
        acb_zero(out);
        slong n = fmpq_mpoly_length(p, audit_rf_ctx());
        fmpq_t cf;
        fmpq_init(cf);
        slong exps[AUDIT_NVARS];
        for (slong i = 0; i < n; i++)
        {
            acb_t term, pw;
            acb_init(term); acb_init(pw);
            fmpq_mpoly_get_term_coeff_fmpq(cf, p, i, audit_rf_ctx());
            fmpq_mpoly_get_term_exp_si(exps, p, i, audit_rf_ctx());
            acb_set_fmpq(term, cf, prec);
            for (int v = 0; v < AUDIT_NVARS; v++)
                if (exps[v])
                {
                    acb_pow_ui(pw, vals2 + v, (ulong) exps[v], prec);
                    acb_mul(term, term, pw, prec);
                }
            acb_add(out, out, term, prec);
            acb_clear(term); acb_clear(pw);
        }
        fmpq_clear(cf);
    }
    acb_div(res, num, den, prec);
    for (int k = 0; k < AUDIT_NVARS; k++) acb_clear(vals2 + k);
    arb_clear(pi); acb_clear(I); acb_clear(num); acb_clear(den);
    audit_rf_clear(g); audit_rf_clear(c);
}

/* The printed complex potential w of the item ("w = ...; zd = ..."), with
   the item's other definitions substituted; NULL (with err) if unreadable. */
static audit_expr read_potential(audit_arena_t A, const char *printed, char *err, size_t len)
{
    audit_env_t env;
    audit_env_init(env);
    char buf[2048];
    snprintf(buf, sizeof buf, "%s", printed);
    audit_expr w = NULL;
    for (char *part = strtok(buf, ";"); part; part = strtok(NULL, ";"))
    {
        char *eq = strchr(part, '=');
        if (!eq) continue;
        *eq = 0;
        char name[AUDIT_NAME_LEN];
        if (sscanf(part, " %15[A-Za-z0-9_]", name) != 1) continue;
        audit_expr e = audit_expr_parse(A, eq + 1, err, len);
        if (e == NULL) break;
        if (!strcmp(name, "w")) w = e;
        else audit_env_set(env, name, e);
    }
    if (w) w = audit_expr_expand(A, w, env, err, len);
    return w;
}

/* The reference force F_x + i F_y for the dipole: the exact a -> 0 limit of
   -grad U with q1 = M/(2a), q2 = -M/(2a), plus -rho pi R^2 udot. Returns 0
   (with a note in res) when the limit cannot be formed or is not finite. */
static int dipole_reference(audit_rf_t ref, audit_result *res, char *err, size_t len)
{
    audit_rf_t fx, fy;
    audit_rf_init(fx); audit_rf_init(fy);
    int ok = 0;
    if (!audit_eval_str(fx, "-diff(U, x)", "q1 = M/(2*a); q2 = -M/(2*a)", err, len)
        || !audit_eval_str(fy, "-diff(U, y)", "q1 = M/(2*a); q2 = -M/(2*a)", err, len))
        audit_appendf(res->detail, sizeof res->detail, "%s. ", err);
    else
    {
        slong o1, o2;
        audit_rf_leading(fx, &o1, fx, audit_rf_var("a"));
        audit_rf_leading(fy, &o2, fy, audit_rf_var("a"));
        audit_rf_t I, c;
        audit_rf_init(I); audit_rf_init(c);
        audit_rf_set_var(I, AUDIT_VAR_I);
        audit_rf_mul(fy, fy, I);
        audit_rf_add(ref, fx, fy);
        audit_eval_str(c, "-rho*pi*R^2*udot", NULL, err, len);
        audit_rf_add(ref, ref, c);
        audit_rf_clear(I); audit_rf_clear(c);
        if (o1 != 0 || o2 != 0)
            audit_appendf(res->detail, sizeof res->detail, "The a -> 0 limit of -grad U is not finite. ");
        else
            ok = 1;
    }
    audit_rf_clear(fx); audit_rf_clear(fy);
    return ok;
}

static void sedov_param_init(sedov_param *P, audit_expr w, slong prec)
{
    memset(P, 0, sizeof *P);
    P->w = w;
    hd_init(P->z); hd_init(P->zc); hd_init(P->u);
    for (int k = 0; k < 8; k++) hd_init(P->sym[k]);
    P->zc0 = _acb_vec_init(1); P->u0 = _acb_vec_init(1);
    arb_init(P->R); arb_init(P->rho);
    arb_init(P->env.pi);
    arb_const_pi(P->env.pi, prec);
    static const char *symnames[6] = { "a", "q1", "q2", "R", "M", "rho" };
    P->env.n = 0;
    P->env.b[P->env.n++] = (hd_binding) { "z", P->z };
    P->env.b[P->env.n++] = (hd_binding) { "zc", P->zc };
    P->env.b[P->env.n++] = (hd_binding) { "u", P->u };
    for (int k = 0; k < 6; k++) P->env.b[P->env.n++] = (hd_binding) { symnames[k], P->sym[k] };
}

static void sedov_param_clear(sedov_param *P)
{
    hd_clear(P->z); hd_clear(P->zc); hd_clear(P->u);
    for (int k = 0; k < 8; k++) hd_clear(P->sym[k]);
    _acb_vec_clear(P->zc0, 1); _acb_vec_clear(P->u0, 1);
    arb_clear(P->R); arb_clear(P->rho); arb_clear(P->env.pi);
}

/* A random exact state: sources/dipole outside the foil by at least R/4. */
static void random_state(state *s, flint_rand_t st, int dipole)
{
    rand_q(s->a, st, 1, 3, 4);
    rand_q(s->R, st, 1, 2, 2);
    do { rand_q(s->q1, st, -4, 4, 2); } while (fmpq_is_zero(s->q1));
    do { rand_q(s->q2, st, -4, 4, 2); } while (fmpq_is_zero(s->q2));
    rand_q(s->M, st, 1, 3, 2);
    rand_q(s->rho, st, 1, 2, 3);
    fmpq_t d, ma, zero;
    fmpq_init(d); fmpq_init(ma); fmpq_init(zero);
    fmpq_set_si(d, 5, 4);
    fmpq_mul(d, d, s->R);
    fmpq_neg(ma, s->a);
    do
    {
        rand_q(s->x, st, -5, 5, 8);
        rand_q(s->y, st, -5, 5, 8);
    }
    while (dipole ? !farther(s->x, s->y, zero, d) : !(farther(s->x, s->y, s->a, d) && farther(s->x, s->y, ma, d)));
    rand_q(s->ux, st, -2, 2, 4);
    rand_q(s->uy, st, -2, 2, 4);
    rand_q(s->ax, st, -2, 2, 4);
    rand_q(s->ay, st, -2, 2, 4);
    fmpq_clear(d); fmpq_clear(ma); fmpq_clear(zero);
}

/* Binds the state for the integrand: constants, z_c (moving with u) and u
   (with du/dt as its time derivative). */
static void bind_state(sedov_param *P, const state *s, slong prec)
{
    const fmpq *sv[6] = { s->a, s->q1, s->q2, s->R, s->M, s->rho };
    for (int k = 0; k < 6; k++)
    {
        acb_set_fmpq(P->sym[k]->v, sv[k], prec);
        acb_zero(P->sym[k]->d1); acb_zero(P->sym[k]->d2); acb_zero(P->sym[k]->d12);
    }
    arb_set_fmpq(P->R, s->R, prec);
    arb_set_fmpq(P->rho, s->rho, prec);
    arb_set_fmpq(acb_realref(P->zc0), s->x, prec);
    arb_set_fmpq(acb_imagref(P->zc0), s->y, prec);
    arb_set_fmpq(acb_realref(P->u0), s->ux, prec);
    arb_set_fmpq(acb_imagref(P->u0), s->uy, prec);
    acb_set(P->zc->v, P->zc0); acb_zero(P->zc->d1); acb_set(P->zc->d2, P->u0); acb_zero(P->zc->d12);
    acb_set(P->u->v, P->u0); acb_zero(P->u->d1);
    arb_set_fmpq(acb_realref(P->u->d2), s->ax, prec);
    arb_set_fmpq(acb_imagref(P->u->d2), s->ay, prec);
    acb_zero(P->u->d12);
}

/* (1.1) at the bound state: F as printed and Fr as read (conjugate of the
   first term), each plus rho S udot (rhoS = rho pi R^2). Sets P->failed
   when the integrand could not be evaluated. */
static void sedov_forces(acb_t F, acb_t Fr, sedov_param *P, const acb_t udot, const arb_t rhoS, slong prec)
{
    acb_t lo, hi, I1, I2;
    acb_init(lo); acb_init(hi); acb_init(I1); acb_init(I2);
    mag_t tol;
    mag_init(tol);
    mag_set_ui_2exp_si(tol, 1, -prec + 8);
    acb_calc_integrate_opt_t opt;
    acb_calc_integrate_opt_init(opt);
    acb_zero(lo);
    acb_set_arb(hi, P->env.pi);
    acb_mul_2exp_si(hi, hi, 1);
    P->failed = 0;
    /* part 1: (i rho/2) oint (w')^2 dz; part 2: i rho d/dt oint z w' dz */
    P->part = 1;
    acb_calc_integrate(I1, sedov_integrand, P, lo, hi, prec, tol, opt, prec);
    P->part = 2;
    acb_calc_integrate(I2, sedov_integrand, P, lo, hi, prec, tol, opt, prec);
    P->part = 0;
    acb_add(F, I1, I2, prec);
    acb_addmul_arb(F, udot, rhoS, prec);          /* (1.1) as printed */
    acb_conj(Fr, I1);
    acb_add(Fr, Fr, I2, prec);
    acb_addmul_arb(Fr, udot, rhoS, prec);         /* the reading: conjugate of the first term */
    acb_clear(lo); acb_clear(hi); acb_clear(I1); acb_clear(I2);
    mag_clear(tol);
}

/* The reference force F_x + i F_y for two sources: -grad U certified by the
   model (model_arb_eval) minus rho S udot. */
static void sources_reference(acb_t ref, const state *s, const acb_t udot, const arb_t rhoS, slong prec)
{
    foilx_params_t p;
    foilx_params_init(p);
    fmpq_set(p->a, s->a); fmpq_set(p->q1, s->q1); fmpq_set(p->q2, s->q2);
    fmpq_set(p->R, s->R); fmpq_set(p->rho, s->rho);
    model_arb_t Mo;
    model_arb_init(Mo, p, prec);
    arb_t bx, by;
    arb_struct g[2];
    arb_init(bx); arb_init(by); arb_init(g); arb_init(g + 1);
    arb_set_fmpq(bx, s->x, prec);
    arb_set_fmpq(by, s->y, prec);
    model_arb_eval(NULL, g, NULL, Mo, bx, by, prec);
    arb_neg(acb_realref(ref), g);
    arb_neg(acb_imagref(ref), g + 1);
    acb_submul_arb(ref, udot, rhoS, prec);
    arb_clear(bx); arb_clear(by); arb_clear(g); arb_clear(g + 1);
    model_arb_clear(Mo);
    foilx_params_clear(p);
}

/* Appends the first state to the report (M in place of q1 for the dipole). */
static void describe_state(audit_result *res, const state *s, int dipole)
{
    char *x = NULL; size_t l = 0;
    FILE *fp = open_memstream(&x, &l);
    fprintf(fp, "first state: a = "); fmpq_fprint(fp, s->a);
    fprintf(fp, ", q1 = "); fmpq_fprint(fp, dipole ? s->M : s->q1);
    if (!dipole) { fprintf(fp, ", q2 = "); fmpq_fprint(fp, s->q2); }
    fprintf(fp, ", R = "); fmpq_fprint(fp, s->R);
    fprintf(fp, ", rho = "); fmpq_fprint(fp, s->rho);
    fprintf(fp, ", z_c = "); fmpq_fprint(fp, s->x); fprintf(fp, " + i "); fmpq_fprint(fp, s->y);
    fprintf(fp, ", u = "); fmpq_fprint(fp, s->ux); fprintf(fp, " + i "); fmpq_fprint(fp, s->uy);
    fprintf(fp, ", du/dt = "); fmpq_fprint(fp, s->ax); fprintf(fp, " + i "); fmpq_fprint(fp, s->ay);
    fclose(fp);
    if (dipole) { char *q = strstr(x, "q1 ="); if (q) memcpy(q, "M  =", 4); }
    audit_appendf(res->detail, sizeof res->detail, "States (seeded, exact rationals), %s. ", x);
    free(x);
}

/* Tallies the difference D between one version of (1.1) (0 as printed, 1 as
   read) and the reference at state it: a ball excluding 0 disagrees (the
   printed version's first two are reported), a ball containing 0 agrees
   while its radius stays below 1e-15 (largest radius in *maxrad). */
static void tally(audit_result *res, acb_srcptr D, int failed, int it, int version, int *ag, int *dis, double *maxrad)
{
    if (failed || !acb_is_finite(D))
        *ag = 0;
    else if (!acb_contains_zero(D))
    {
        *dis = 1;
        *ag = 0;
        if (version == 0 && it < 2)
        {
            char *re = foilx_arb_mid_str(acb_realref(D), 6), *im = foilx_arb_mid_str(acb_imagref(D), 6);
            char *rr = foilx_arb_rad_str(acb_imagref(D), 6);
            audit_appendf(res->detail, sizeof res->detail,
                          "State %d: (1.1) as printed minus the reference = %s + (%s +/- %s) i, a ball excluding 0. ",
                          it + 1, re, im, rr);
            flint_free(re); flint_free(im); flint_free(rr);
        }
    }
    else
    {
        double r = mag_get_d(arb_radref(acb_realref(D))) + mag_get_d(arb_radref(acb_imagref(D)));
        if (r > *maxrad) *maxrad = r;
        if (r > 1e-15) *ag = 0;
    }
}

/* Runs the Sedov check at nstates random states. dipole: 0 two sources
   (reference -grad U from model_arb), 1 the dipole (reference: the exact
   a -> 0 limit of -grad U). Returns 1 agrees as printed, 2 disagrees as
   printed but agrees with the reading (conjugated first term), 0 disagrees,
   -1 undecided. */
static int sedov_check(audit_result *res, const audit_item *item, int dipole, int nstates)
{
    const slong prec = 96;
    char err[256] = "";
    audit_arena_t A;
    audit_arena_init(A);
    audit_expr w = read_potential(A, item->printed, err, sizeof err);
    int verdict = -1;
    if (w == NULL)
    {
        audit_appendf(res->detail, sizeof res->detail, "The complex potential could not be read: %s. ", err);
        audit_arena_clear(A);
        return -1;
    }
    audit_rf_t ref;
    audit_rf_init(ref);
    if (dipole && !dipole_reference(ref, res, err, sizeof err))
        goto done;

    flint_rand_t st;
    flint_randinit(st);
    flint_randseed(st, 20250406UL, 1UL);
    sedov_param P;
    sedov_param_init(&P, w, prec);
    int agree = 1, disagree = 0, ragree = 1, rdisagree = 0;
    double maxrad = 0, rmaxrad = 0;
    for (int it = 0; it < nstates; it++)
    {
        state s;
        state_init(&s);
        random_state(&s, st, dipole);
        bind_state(&P, &s, prec);
        acb_t F, Fr, udot, ref_v;
        arb_t rhoS;
        acb_init(F); acb_init(Fr); acb_init(udot); acb_init(ref_v);
        arb_init(rhoS);
        acb_set(udot, P.u->d2);
        arb_sqr(rhoS, P.R, prec);
        arb_mul(rhoS, rhoS, P.env.pi, prec);
        arb_mul(rhoS, rhoS, P.rho, prec);
        sedov_forces(F, Fr, &P, udot, rhoS, prec);
        if (dipole)
            rf_at_state(ref_v, ref, &s, prec);
        else
            sources_reference(ref_v, &s, udot, rhoS, prec);
        if (it == 0)
            describe_state(res, &s, dipole);
        acb_sub(F, F, ref_v, prec);
        acb_sub(Fr, Fr, ref_v, prec);
        tally(res, F, P.failed, it, 0, &agree, &disagree, &maxrad);
        tally(res, Fr, P.failed, it, 1, &ragree, &rdisagree, &rmaxrad);
        acb_clear(F); acb_clear(Fr); acb_clear(udot); acb_clear(ref_v);
        arb_clear(rhoS);
        state_clear(&s);
    }
    if (agree)
    {
        verdict = 1;
        audit_appendf(res->detail, sizeof res->detail,
                      "At all %d states the certified difference ball contains 0, with radius below %.1e. ", nstates, maxrad > 0 ? maxrad : 1e-300);
    }
    else if (disagree && ragree)
    {
        verdict = 2;
        audit_appendf(res->detail, sizeof res->detail,
                      "The first term as printed gives F_x - i F_y (Blasius' form) instead of F_x + i F_y. With the reading "
                      "F_x + i F_y = -(i rho/2) oint conj((dw/dz)^2 dz) + d/dt(rho S u + i rho oint z (dw/dz) dz), i.e. a "
                      "minus sign and a conjugation bar over the first integral restored, the difference ball contains 0 at all "
                      "%d states (radius below %.1e), velocity-dependent terms included. Whether the extraction or the print "
                      "dropped the bar cannot be told from the text; the explicit force printed after (1.1) is the one this "
                      "reading gives (item 1-force). The reading in LaTeX: "
                      "$F_x + iF_y = -\\frac{i\\rho}{2}\\oint_C \\overline{\\left(\\frac{dw}{dz}\\right)^2 dz} + "
                      "\\frac{d}{dt}\\left(\\rho S u + i\\rho \\oint_C z \\frac{dw}{dz}\\, dz\\right)$. ",
                      nstates, rmaxrad > 0 ? rmaxrad : 1e-300);
    }
    else if (disagree)
        verdict = 0;
    else
        audit_appendf(res->detail, sizeof res->detail, "Some integral could not be enclosed tightly enough. ");

    sedov_param_clear(&P);
    flint_randclear(st);
done:
    audit_rf_clear(ref);
    audit_arena_clear(A);
    return verdict;
}

int audit_contour_run(audit_result *res, const audit_item *item, int dipole, int nstates)
{
    int v = sedov_check(res, item, dipole, nstates);
    res->verdict = v == 1 ? AUDIT_AGREES : v == 2 ? AUDIT_AGREES_LOSS : v == 0 ? AUDIT_DISAGREES : AUDIT_UNDECIDED;
    return 0;
}

int audit_contour_sources(audit_result *res, const audit_item *item)
{
    snprintf(res->how, sizeof res->how,
             "certified numerics: (1.1) with the printed w integrated on |z - z_c| = R by Arb's acb_calc_integrate "
             "(w' and its time derivative along the motion by hyper-dual ball arithmetic), at 6 seeded random exact states "
             "(parameters, z_c, u, du/dt), against -grad U of (1.4) (certified, model_arb_eval) - rho pi R^2 du/dt; "
             "a disagreement needs a difference ball excluding 0");
    return audit_contour_run(res, item, 0, 6);
}

int audit_contour_dipole(audit_result *res, const audit_item *item)
{
    snprintf(res->how, sizeof res->how,
             "certified numerics: (1.1) with the printed dipole potential integrated on |z - z_c| = R by Arb's "
             "acb_calc_integrate at 6 seeded random exact states, against the exact a -> 0 limit (FLINT series in a) of "
             "-grad U of (1.4) with q1 = M/(2a), q2 = -M/(2a), minus rho pi R^2 du/dt");
    return audit_contour_run(res, item, 1, 6);
}
