/* The dipole limit (Sec. 3) as a model of its own: q1 = -q2 = M/(2a), a -> 0.

   Derived in code from (1.4) (dipole_derive): with D1, D2 the squared
   distances to the sources and r^2 = x^2 + y^2, the three logarithms of
   (1.4) combine to log(A/B), A = (D1 - R^2)(D2 - R^2),
   B = D1 D2 + R^4 - 2R^2(r^2 - a^2), exactly (polynomials in x, y, a over Q).
   The program checks that A - B = kappa0 a^2 with kappa0 a rational constant,
   so U = (rho/4pi)(M^2/4a^2) log(1 + kappa0 a^2/B) -> (rho/4pi) kappa / p(r^2),
   kappa = kappa0 M^2/4, p(l) defined by B(a = 0) = p(x^2 + y^2) (also checked).

   From U: the equations (3.1) (Newton with the effective mass mu), the
   integral K = x p_y - y p_x (3.2), the reduced system (3.3)
   r' = p_r/mu, p_r' = k^2/(mu r^3) - dU/dr, and the fixed-point polynomial
   k^2 p(l)^2 + gamma l^2 p'(l), gamma = 2 (rho/4pi) kappa mu, divided by its
   exact factor g = gcd(p^2, p') (the contact l = R^2): the l-cubic (3.4),
   and with s = l - R^2 the s-cubic (3.5). Coefficients involve pi (through
   mu and rho/4pi) and are kept as Arb balls.

   dipole_d_* are floating point (no guarantee); dipole_arb_* are certified. */
#ifndef FOILX_DIPOLE_H
#define FOILX_DIPOLE_H

#include <flint/fmpq.h>
#include <flint/fmpq_poly.h>
#include <arb.h>
#include <arb_poly.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct
{
    fmpq_t M, R, rho, m;
    fmpq_t kappa;         /* U = (rho/4pi) kappa / p(x^2 + y^2) */
    fmpq_poly_t p;        /* p(l) */
    fmpq_poly_t A3, B3;   /* fixed points: k^2 A3(l) + gamma B3(l) = 0 (A3 = p^2/g, B3 = l^2 p'/g) */
    fmpq_poly_t g;        /* the removed common factor gcd(p^2, p') (monic) */
    int derived;          /* 1 when every identity checked in the derivation held */
    double dM, dR, drho, dm, dmu, dc, dkappa;
    double dp[8];         /* coefficients of p in powers of l - R^2 (degree <= 7) */
    double dR2;
    slong plen;
}
dipole_struct;

typedef dipole_struct dipole_t[1];

/* Derives the model for dipole strength M and foil R, rho, m (exact).
   Returns 1 if every exact identity of the derivation held (then
   D->derived = 1), 0 otherwise (the model must not be used). */
int dipole_init(dipole_t D, const fmpq_t M, const fmpq_t R, const fmpq_t rho, const fmpq_t m);
void dipole_clear(dipole_t D);

/* Floating point: U(x, y), its gradient, the right-hand side of (3.1) for
   s = (x, y, p_x, p_y), H, K (3.2), and the reduced system (3.3) for
   z = (r, p_r) at K = k. */
double dipole_d_U(const dipole_t D, double x, double y);
void dipole_d_grad(double *g, const dipole_t D, double x, double y);
void dipole_d_rhs(double *ds, const dipole_t D, const double *s);
double dipole_d_hamiltonian(const dipole_t D, const double *s);
double dipole_d_K(const double *s);
void dipole_d_reduced_rhs(double *dz, const dipole_t D, double k, const double *z);

/* The cubics as ball polynomials for the integral value k (exact): (3.4) in l
   and (3.5) in s = l - R^2, both monic. Require k != 0 (return 0 if k = 0). */
int dipole_arb_lcubic(arb_poly_t L, const dipole_t D, const fmpq_t k, slong prec);
int dipole_arb_scubic(arb_poly_t S, const dipole_t D, const fmpq_t k, slong prec);

typedef enum
{
    DIPOLE_ORBIT_CERTIFIED = 0,   /* s, r enclosed; uniqueness and positivity proven */
    DIPOLE_ORBIT_NONE = 1,        /* proven: no fixed point with r > R (k = 0) */
    DIPOLE_ORBIT_UNDECIDED = 2    /* precision budget exhausted; reason says where */
}
dipole_orbit_status;

typedef enum { DIPOLE_TYPE_SADDLE, DIPOLE_TYPE_CENTER, DIPOLE_TYPE_UNDECIDED } dipole_orbit_type;

typedef struct
{
    dipole_orbit_status status;
    arb_t s, l, r;        /* the root of (3.5), l = R^2 + s, r = sqrt(l) */
    arb_t disc;           /* discriminant of the s-cubic (proven < 0: one real root) */
    arb_t prod;           /* product of the roots -S(0) (proven > 0: the real root is positive) */
    arb_t W2;             /* second derivative of the effective potential at r */
    arb_t lambda;         /* eigenvalues +-lambda of (3.3) at the fixed point (lambda^2 = -W2/mu) */
    arb_t omega;          /* angular velocity k/(mu r^2) of the circular orbit */
    dipole_orbit_type type;
    char reason[160];
    slong prec;
}
dipole_orbit_struct;

typedef dipole_orbit_struct dipole_orbit_t[1];

void dipole_orbit_init(dipole_orbit_t o);
void dipole_orbit_clear(dipole_orbit_t o);

/* Certified circular orbit for K = k: for k != 0 proves (discriminant < 0)
   that (3.5) has exactly one real root, that it is positive (product of the
   roots > 0 with the complex pair contributing |z|^2 > 0), encloses it to
   about `bits` bits by bisection with certified signs (existence by the
   intermediate value theorem), and classifies the fixed point of (3.3) from
   the certified sign of W''(r). For k = 0 proves that the fixed-point
   equation has no root with r > R. Doubles the precision up to prec_max. */
int dipole_arb_orbit(dipole_orbit_t o, const dipole_t D, const fmpq_t k, slong bits, slong prec_max);

const char *dipole_orbit_type_name(dipole_orbit_type t);

#ifdef __cplusplus
}
#endif

#endif
