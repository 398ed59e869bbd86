/* The paper's printed formulas, transcribed as data in the audit notation
   (audit_expr.h), each with where it stands. This is the only place where
   formulas of the paper are typed in: they are the things the audit checks.
   The derived sides are operations (diff, at, limits) on the potential
   (1.4), the Lagrangian and the Hamiltonians, carried out by the program.

   Symbols: x, y the foil's centre (x_c, y_c); vx, vy its velocity; ax, ay
   its acceleration; px, py the momenta; zc = x + i y; udot = ax + i ay. */
#include <stddef.h>
#include "audit.h"
#include "audit_claims.h"

/* (1.4) and the explicit force after (1.1), as printed */
#define U_TEXT "rho*q1^2/(4*pi)*log(1 - R^2/((x + a)^2 + y^2)) + rho*q2^2/(4*pi)*log(1 - R^2/((x - a)^2 + y^2))" \
              " + rho*q1*q2/(4*pi)*log(1 + (R^4 - 2*R^2*(x^2 + y^2 - a^2))/(((x + a)^2 + y^2)*((x - a)^2 + y^2)))"

#define F_TEXT "-rho*pi*R^2*udot + rho*q2^2*R^2*(a - zc)/(2*pi*|a - zc|^2*(|a - zc|^2 - R^2))" \
              " - rho*q1^2*R^2*(a + zc)/(2*pi*|a + zc|^2*(|a + zc|^2 - R^2))" \
              " + rho*q1*q2*R^2*(a + zc)/(2*pi*|a + zc|^2*((a - zc)*conj(a + zc) + R^2))" \
              " - rho*q1*q2*R^2*(a - zc)/(2*pi*|a - zc|^2*((a + zc)*conj(a - zc) + R^2))"

/* Global definitions. U is (1.4) exactly as printed: the model itself. */
const audit_def audit_defs[] = {
    { "zc", "x + i*y" },
    { "udot", "ax + i*ay" },
    { "U", U_TEXT },
    /* the Lagrangian as printed, and its Legendre transform computed here */
    { "L", "mu/2*(vx^2 + vy^2) - U" },
    { "Hleg", "at(at(px*vx + py*vy - L, vx, px/mu), vy, py/mu)" },
    /* the explicit force as printed (checked by item 1-force) */
    { "F", F_TEXT },
    /* the dipole Hamiltonian of §3 as printed (checked by item 3.1-H) */
    { "Hd", "1/(2*mu)*(px^2 + py^2) - rho*M^2*R^2/(4*pi*(R^2 - x^2 - y^2)^2)" },
    /* polar coordinates with t = tan(phi/2): cos and sin rational in t */
    { "cs", "(1 - t^2)/(1 + t^2)" },
    { "sn", "2*t/(1 + t^2)" },
    /* the dipole Hamiltonian in polar variables, by substitution here
       (px, py from the inverse of the printed point transformation) */
    { "Hpd", "at(at(at(at(Hd, px, pr*cs - pphi*sn/r), py, pr*sn + pphi*cs/r), x, r*cs), y, r*sn)" },
    { NULL, NULL }
};

#define RP2 "rp = sqrt((a + x)^2 + y^2); rm = sqrt((a - x)^2 + y^2)"

const audit_item audit_items[] = {
    /* ---------------------------------------------------------------- §1 */
    { "1.1-w", "§1, (1.1) and the complex potential w",
      "Sedov's formula (1.1) with the printed complex potential w gives the force whose explicit form is printed; the equations of motion then follow from U (1.4)",
      "w = -u*R^2/(z - zc) + q1/(2*pi)*log(z + a) + q2/(2*pi)*log(z - a) + q1/(2*pi)*log(R^2/(z - zc) + conj(a + zc)) + q2/(2*pi)*log(R^2/(z - zc) - conj(a - zc))",
      NULL, NULL, NULL, NULL, NULL, NULL, NULL, AUDIT_CONTOUR, audit_contour_sources },
    { "1-force", "§1, explicit force after (1.1)",
      "F_x + i F_y = -rho pi R^2 du/dt + (the four source terms)",
      F_TEXT, NULL, NULL, NULL, NULL,
      "-rho*pi*R^2*udot - (diff(U, x) + i*diff(U, y))", NULL, NULL, AUDIT_IDENTITY, NULL },
    { "1.4", "§1, (1.4)",
      "The scalar potential U of the Lagrangian; -grad U is the force of (1.1) without the added-mass term",
      U_TEXT, NULL, NULL, NULL, NULL, NULL, NULL, NULL, AUDIT_CLAIM, audit_claim_potential },
    { "1.2-1.3", "§1, (1.2), (1.3) and L",
      "Newton's equations (1.2) with the explicit force are the Lagrange-Euler equations (1.3) of L = mu/2 (x'^2 + y'^2) - U, mu = m + rho pi R^2",
      "mu/2*(vx^2 + vy^2) - U", NULL, NULL, NULL,
      "ddt(diff(P, vx)) - diff(P, x) + i*(ddt(diff(P, vy)) - diff(P, y))",
      "m*(ax + i*ay) - F", "mu = m + rho*pi*R^2", NULL, AUDIT_IDENTITY, NULL },
    { "1.6-H", "§1, (1.6)",
      "H = (p_x^2 + p_y^2)/(2 mu) + U, the Legendre transform of L",
      "1/(2*mu)*(px^2 + py^2) + U", NULL, NULL, NULL, NULL,
      "Hleg", NULL, NULL, AUDIT_IDENTITY, NULL },
    { "1.5-xy", "§1, (1.5) (label lost in the extraction), first line",
      "x' = dH/dp_x = p_x/mu, y' = dH/dp_y = p_y/mu",
      "px/mu; py/mu", NULL, NULL, NULL, NULL,
      "diff(Hleg, px); diff(Hleg, py)", NULL, NULL, AUDIT_IDENTITY, NULL },
    { "1.5-px", "§1, (1.5), equation for p_x'",
      "p_x' = -dH/dx_c = (three terms in r_+, r_-)",
      "-rho*q1^2*R^2*(a + x)/(2*pi*rp^2*(rp^2 - R^2)) + rho*q2^2*R^2*(a - x)/(2*pi*rm^2*(rm^2 - R^2))"
      " - q1*q2*rho*R^2*x*(4*a^2*(4*a^2 + R^2) - (8*a^2 + R^2)*(rp^2 + rm^2) + rp^4 + rm^4)"
      "/(2*pi*rp^2*rm^2*(4*R^2*a^2 + (rm^2 - R^2)*(rp^2 - R^2)))",
      NULL, NULL, NULL, NULL, "-diff(Hleg, x)", RP2, NULL, AUDIT_IDENTITY, NULL },
    { "1.5-py", "§1, (1.5), equation for p_y'",
      "p_y' = -dH/dy_c = (three terms in r_+, r_-)",
      "-rho*q1^2*R^2*y/(2*pi*rp^2*(rp^2 - R^2)) - rho*q2^2*R^2*y/(2*pi*rm^2*(rm^2 - R^2))"
      " + q1*q2*rho*R^2*y*((4*a^2 + R^2)*(rp^2 + rm^2) - rp^4 - rm^4)"
      "/(2*pi*rp^2*rm^2*(4*R^2*a^2 + (rm^2 - R^2)*(rp^2 - R^2)))",
      NULL, NULL, NULL, NULL, "-diff(Hleg, y)", RP2, NULL, AUDIT_IDENTITY, NULL },

    /* ---------------------------------------------------------------- §2 */
    { "2-remark-2.1", "§2, Remark 2.1",
      "Choosing units of mass, length and time gives R = 1, |q2| = 1, rho = 1; only a and q1 remain",
      NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, AUDIT_CLAIM, audit_claim_scaling },
    { "2.2", "§2, (2.2)",
      "U tends to -infinity as the centre approaches the circles (x_c -+ a)^2 + y_c^2 = R^2; inside them U is undefined",
      NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, AUDIT_CLAIM, audit_claim_circles },
    { "2.5", "§2, (2.5)",
      "p_x(0) = -V mu cos(phi), p_y(0) = -V mu sin(phi), phi = arctan(y_c(0), x_c(0)): the initial velocity has modulus V and points to O",
      "-V*mu*cs; -V*mu*sn", NULL, NULL, NULL,
      "P1/mu; P2/mu; (P1^2 + P2^2)/mu^2",
      "-V*x/r; -V*y/r; V^2", "x = r*cs; y = r*sn", NULL, AUDIT_IDENTITY, NULL },
    { "2-negative", "§2, after (2.2)",
      "The potential (1.4) is always negative for any values of x_c, y_c and the parameters",
      NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, AUDIT_CLAIM, audit_claim_negative },
    { "2-infinity", "§2, displayed limit after (2.2)",
      "lim U = -0 as x_c^2 + y_c^2 -> infinity",
      NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, AUDIT_CLAIM, audit_claim_infinity },
    { "2-degrees", "§2, fixed points",
      "The fixed points are the roots of polynomials of orders 8 and 9 in x_c and y_c",
      NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, AUDIT_CLAIM, audit_claim_degrees },
    { "2-explicit", "§2, fixed points",
      "The explicit solutions can be found only in particular cases (Sections 2.1 and 2.2)",
      NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, AUDIT_CLAIM, audit_claim_explicit },
    { "2.3", "§2, (2.3)",
      "p_y = 0, y_c = 0 is an invariant manifold of (1.5)",
      "0; 0", NULL, NULL, NULL, NULL,
      "at(at(diff(Hleg, py), py, 0), y, 0); at(at(-diff(Hleg, y), py, 0), y, 0)", NULL, NULL, AUDIT_IDENTITY, NULL },
    { "2.4", "§2, (2.4)",
      "On (2.3): p_x' = -rho q1^2 R^2/(2 pi r_+ (r_+^2 - R^2)) + ... with r_+ = a + x_c, r_- = a - x_c",
      "-rho*q1^2*R^2/(2*pi*rp*(rp^2 - R^2)) + rho*q2^2*R^2/(2*pi*rm*(rm^2 - R^2)) - q1*q2*rho*R^2*x/(pi*rp*rm*(R^2 + rp*rm))",
      NULL, NULL, NULL, NULL, "at(-diff(Hleg, x), y, 0)", "rp = a + x; rm = a - x", NULL, AUDIT_IDENTITY, NULL },
    { "2.4-domain", "§2, intervals after (2.4)",
      "(2.4) is defined on (-inf, -a-R) u (-a+R, a-R) u (a+R, inf) when a > R, and on (-inf, -a-R) u (a+R, inf) when a <= R",
      NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, AUDIT_CLAIM, audit_claim_intervals },
    { "2-line-quintic", "§2, equation for the fixed point x_c^* of (2.4)",
      "x_c^* solves -(q1+q2)^2 x^5 + 3a(q1^2-q2^2) x^4 + 2(R^2(q1+q2)^2 - a^2(q1-q1)^2) x^3 - ... = 0",
      "-(q1 + q2)^2*x^5 + 3*a*(q1^2 - q2^2)*x^4 + 2*(R^2*(q1 + q2)^2 - a^2*(q1 - q1)^2)*x^3"
      " - 2*a*(q1^2 - q2^2)*(2*R^2 + a^2)*x^2 + ((3*q1^2 - 2*q1*q2 + 3*q2^2)*a^4 + 2*R^2*a^2*(q1 + q2)^2 - R^4*(q1 + q2)^2)*x"
      " - a^5*(q1^2 - q2^2) + a*R^4*(q1^2 - q2^2)",
      NULL, NULL,
      "-(q1 + q2)^2*x^5 + 3*a*(q1^2 - q2^2)*x^4 + 2*(R^2*(q1 + q2)^2 - a^2*(q1 - q2)^2)*x^3"
      " - 2*a*(q1^2 - q2^2)*(2*R^2 + a^2)*x^2 + ((3*q1^2 - 2*q1*q2 + 3*q2^2)*a^4 + 2*R^2*a^2*(q1 + q2)^2 - R^4*(q1 + q2)^2)*x"
      " - a^5*(q1^2 - q2^2) + a*R^4*(q1^2 - q2^2)",
      NULL, "at(diff(U, x), y, 0)", NULL, "x", AUDIT_EQUATION, NULL },

    /* -------------------------------------------------------------- §2.1 */
    { "2.1-dUdy", "§2.1, q1 = q2 = q, on y_c = 0",
      "dU/dy_c at y_c = 0 equals p_y' at y_c = 0 and vanishes",
      "0", NULL, NULL, NULL, NULL, "at(diff(U, y), y, 0)", "q1 = q; q2 = q", NULL, AUDIT_IDENTITY, NULL },
    { "2.1-x-eq", "§2.1, q1 = q2 = q, on y_c = 0",
      "dU/dx_c at y_c = 0 = x_c (x_c^4 - 2R^2 x_c^2 + R^4 - 2R^2 a^2 - a^4) = 0 (as an equation: the printed equality drops a nonvanishing factor)",
      "x*(x^4 - 2*R^2*x^2 + R^4 - 2*R^2*a^2 - a^4)", NULL, NULL, NULL, NULL,
      "at(diff(U, x), y, 0)", "q1 = q; q2 = q", "x", AUDIT_EQUATION, NULL },
    { "2.1-x-roots", "§2.1, roots on y_c = 0",
      "x_c = 0 and x_c = +-sqrt(R^2 +- sqrt(a^4 + 2R^2 a^2))",
      "0; +-sqrt(R^2 +- sqrt(a^4 + 2*R^2*a^2))", NULL, NULL, NULL, NULL,
      "at(diff(U, x), y, 0)", "q1 = q; q2 = q", "x", AUDIT_ROOTS, NULL },
    { "2.1-x-physical", "§2.1, after the roots",
      "Only the root x_c = 0 has a physical meaning; the point (2.6) exists only for a > R",
      NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, AUDIT_CLAIM, audit_claim_only_origin_x },
    { "2.6-type", "§2.1, (2.6)",
      "(0, 0) is always unstable but, depending on the parameters, changes type (saddle or saddle-center)",
      NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, AUDIT_CLAIM, audit_claim_origin_type },
    { "2.1-dUdx", "§2.1, q1 = q2 = q, on x_c = 0",
      "dU/dx_c at x_c = 0 equals p_x' at x_c = 0 and vanishes",
      "0", NULL, NULL, NULL, NULL, "at(diff(U, x), x, 0)", "q1 = q; q2 = q", NULL, AUDIT_IDENTITY, NULL },
    { "2.1-y-eq", "§2.1, q1 = q2 = q, on x_c = 0",
      "dU/dy_c at x_c = 0 = y_c (y_c^4 - 2R^2 y_c^2 + R^4 + 2R^2 a^2 - a^4) = 0 (as an equation)",
      "y*(y^4 - 2*R^2*y^2 + R^4 + 2*R^2*a^2 - a^4)", NULL, NULL, NULL, NULL,
      "at(diff(U, y), x, 0)", "q1 = q; q2 = q", "y", AUDIT_EQUATION, NULL },
    { "2.1-y-roots", "§2.1, the nonzero roots on x_c = 0 (and Fig. 9)",
      "y_c = +-sqrt(R^2 + sqrt(a^4 2R^2a^2)) and y_c = +-sqrt(R^2 sqrt(a^4 2R^2a^2)) (as extracted), besides y_c = 0",
      "0; +-sqrt(R^2 + sqrt(a^4 2*R^2*a^2)); +-sqrt(R^2 sqrt(a^4 2*R^2*a^2))",
      "0; +-sqrt(R^2 + sqrt(a^4 - 2*R^2*a^2)); +-sqrt(R^2 - sqrt(a^4 - 2*R^2*a^2))",
      "three minus signs lost (the caption of Fig. 9 prints them: sqrt(R^2 +- sqrt(a^4 - 2R^2a^2)))", NULL, NULL,
      "at(diff(U, y), x, 0)", "q1 = q; q2 = q", "y", AUDIT_ROOTS, NULL },
    { "2.1-y-plus", "§2.1, first bullet",
      "y_c = +-sqrt(R^2 + sqrt(a^4 - 2R^2a^2)) exists for a > sqrt(2) R and is, regardless of the parameters, unstable (a saddle)",
      NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, AUDIT_CLAIM, audit_claim_yplus },
    { "2.1-y-minus", "§2.1, second bullet",
      "y_c = +-sqrt(R^2 - sqrt(a^4 - 2R^2a^2)) exists for a in (sqrt(2) R, sqrt(1 + sqrt(2)R)) (as extracted) and is unstable (a saddle-center)",
      NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, AUDIT_CLAIM, audit_claim_yminus },
    { "2.1-counts", "§2.1, after Fig. 9 (and Fig. 10)",
      "For a > R the system has 1, 3 or 5 fixed points; for a <= R none",
      NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, AUDIT_CLAIM, audit_claim_counts },

    /* -------------------------------------------------------------- §2.2 */
    { "2.7", "§2.2, (2.7)",
      "For q1 = -q2 = q the fixed points solve x_c (R^2 + a^2 - x_c^2 - y_c^2) = 0, y_c (R^2 - a^2 - x_c^2 - y_c^2) = 0",
      "x*(R^2 + a^2 - x^2 - y^2); y*(R^2 - a^2 - x^2 - y^2)", NULL, NULL, NULL, NULL,
      "diff(U, x); diff(U, y)", "q1 = q; q2 = -q", "x, y", AUDIT_EQUATION, NULL },
    { "2.7-origin", "§2.2, after (2.7)",
      "(2.7) has only one physical solution (0, 0); it exists only for a > R and is always an unstable point of saddle type",
      NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, AUDIT_CLAIM, audit_claim_opposite_origin },

    /* ---------------------------------------------------------------- §3 */
    { "3.1-xy", "§3, (3.1), first line",
      "x' = dH/dp_x = p_x/mu, y' = dH/dp_y = p_x/mu",
      "px/mu; px/mu", NULL, NULL, "px/mu; py/mu", NULL,
      "diff(Hleg, px); diff(Hleg, py)", NULL, NULL, AUDIT_IDENTITY, NULL },
    { "3.1-p", "§3, (3.1), second line",
      "With q1 = M/(2a), q2 = -M/(2a) and a -> 0: p_x' = rho M^2 R^2 x/(pi (R^2 - x^2 - y^2)^3), p_y' likewise with y",
      "rho*M^2*R^2*x/(pi*(R^2 - x^2 - y^2)^3); rho*M^2*R^2*y/(pi*(R^2 - x^2 - y^2)^3)", NULL, NULL, NULL, NULL,
      "-diff(U, x); -diff(U, y)", "q1 = M/(2*a); q2 = -M/(2*a)", "a", AUDIT_LIMIT, NULL },
    { "3.1-H", "§3, Hamiltonian after (3.1)",
      "H = (p_x^2 + p_y^2)/(2 mu) - rho M^2 R^2/(4 pi (R^2 - x^2 - y^2)^2) is the a -> 0 limit of (1.6) (checked through its derivatives; both potentials vanish at infinity)",
      "1/(2*mu)*(px^2 + py^2) - rho*M^2*R^2/(4*pi*(R^2 - x^2 - y^2)^2)", NULL, NULL, NULL,
      "diff(P, x); diff(P, y); diff(P, px); diff(P, py)",
      "diff(Hleg, x); diff(Hleg, y); diff(Hleg, px); diff(Hleg, py)", "q1 = M/(2*a); q2 = -M/(2*a)", "a",
      AUDIT_LIMIT, NULL },
    { "3-remark-w", "§3, Remark 3.1",
      "(3.1) follows from Sedov's formula (1.1) with w = -u R^2/(z - z_c) - M/(2 pi z) - M (z - z_c)/(2 pi conj(z_c) (z - z_d)), z_d = z_c - R^2/conj(z_c)",
      "w = -u*R^2/(z - zc) - M/(2*pi*z) - M*(z - zc)/(2*pi*conj(zc)*(z - zd)); zd = zc - R^2/conj(zc)",
      NULL, NULL, NULL, NULL, NULL, NULL, NULL, AUDIT_CONTOUR, audit_contour_dipole },
    { "3.2", "§3, (3.2)",
      "K = p_y x_c - p_x y_c is an integral of (3.1): its Poisson bracket with H vanishes",
      "py*x - px*y", NULL, NULL, NULL,
      "diff(P, x)*diff(Hd, px) - diff(P, px)*diff(Hd, x) + diff(P, y)*diff(Hd, py) - diff(P, py)*diff(Hd, y)",
      "0", NULL, NULL, AUDIT_IDENTITY, NULL },
    { "3-polar-momenta", "§3, reduction: new momenta",
      "p_r = p_x cos(phi) + p_y sin(phi), p_phi = K = r (-p_x sin(phi) + p_y cos(phi)): the momenta of the point transformation, and p_phi = K",
      "px*cs + py*sn; r*(-px*sn + py*cs)", NULL, NULL, NULL,
      "P1; P2; at(at(at(at(py*x - px*y, px, pr*cs - pphi*sn/r), py, pr*sn + pphi*cs/r), x, r*cs), y, r*sn)",
      "diff(r*cs, r)*px + diff(r*sn, r)*py; (diff(r*cs, t)*px + diff(r*sn, t)*py)*(1 + t^2)/2; pphi",
      NULL, NULL, AUDIT_IDENTITY, NULL },
    { "3-polar-H", "§3, reduction: Hamiltonian in polar variables",
      "H = (r^2 p_r^2 + p_phi^2)/(2 mu r^2) - rho R^2 M^2/(4 pi (R^2 - r^2)^2)",
      "1/(2*mu*r^2)*(r^2*pr^2 + pphi^2) - rho*R^2*M^2/(4*pi*(R^2 - r^2)^2)", NULL, NULL, NULL, NULL,
      "Hpd", NULL, NULL, AUDIT_IDENTITY, NULL },
    { "3-polar-eqs", "§3, reduction: equations of motion",
      "r' = p_r/mu, phi' = p_phi/(mu r^2), p_r' = p_phi^2/(mu r^3) + R^2 M^2 rho r/(pi (R^2 - r^2)^3), p_phi' = 0",
      "pr/mu; pphi/(mu*r^2); pphi^2/(mu*r^3) + R^2*M^2*rho*r/(pi*(R^2 - r^2)^3); 0", NULL, NULL, NULL, NULL,
      "diff(Hpd, pr); diff(Hpd, pphi); -diff(Hpd, r); -diff(Hpd, t)*(1 + t^2)/2", NULL, NULL, AUDIT_IDENTITY, NULL },
    { "3.3", "§3, (3.3)",
      "On p_phi = k: r' = p_r/mu, p_r' = k^2/(mu r^3) + R^2 M^2 rho r/(pi (R^2 - r^2)^3)",
      "pr/mu; k^2/(mu*r^3) + R^2*M^2*rho*r/(pi*(R^2 - r^2)^3)", NULL, NULL, NULL, NULL,
      "at(diff(Hpd, pr), pphi, k); at(-diff(Hpd, r), pphi, k)", NULL, NULL, AUDIT_IDENTITY, NULL },
    { "3.4", "§3, (3.4)",
      "The fixed points of (3.3) have p_r = 0 and l = r^2 solving l^3 - R^2 (pi rho^2 M^2 R^2 + m rho M^2 + 3 pi k^2)/(pi k^2) l^2 + 3 R^4 l - R^6 = 0",
      "l^3 - R^2*(pi*rho^2*M^2*R^2 + m*rho*M^2 + 3*pi*k^2)/(pi*k^2)*l^2 + 3*R^4*l - R^6", NULL, NULL, NULL, NULL,
      "at(-diff(Hpd, r), pphi, k)", "l = r^2; mu = m + rho*pi*R^2", "r", AUDIT_EQUATION, NULL },
    { "3.4-k0", "§3, after (3.4)",
      "For k = 0, p_r' vanishes only at r = 0, so there are no fixed points with r > R",
      NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, AUDIT_CLAIM, audit_claim_dipole_k0 },
    { "3.4-one-real", "§3, after (3.4)",
      "(3.4) with k != 0 always has one real root and two complex conjugate roots",
      NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, AUDIT_CLAIM, audit_claim_cubic_one_real },
    { "3.5", "§3, (3.5)",
      "With s = l - R^2: s^3 - rho mu M^2 R^2/(pi k^2) s^2 - 2 rho mu M^2 R^4/(pi k^2) s - rho mu M^2 R^6/(pi k^2) = 0",
      "s^3 - rho*mu*M^2*R^2/(pi*k^2)*s^2 - 2*rho*mu*M^2*R^4/(pi*k^2)*s - rho*mu*M^2*R^6/(pi*k^2)", NULL, NULL, NULL, NULL,
      "at(-diff(Hpd, r), pphi, k)", "s = r^2 - R^2", "r", AUDIT_EQUATION, NULL },
    { "3.5-positive", "§3, after (3.5)",
      "The free term of (3.5) is negative for k != 0, M != 0, so the product of the roots is positive and the real root is always positive",
      NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, AUDIT_CLAIM, audit_claim_cubic_positive },
    { "3-unstable", "§3, phase portraits (Fig. 13)",
      "An unstable fixed point arises at any nonzero value k of the angular momentum",
      NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, AUDIT_CLAIM, audit_claim_dipole_unstable },
    { "2-unstable", "§2.1, §2.2 and the conclusion",
      "The fixed points (critical points of U) are always unstable",
      NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, AUDIT_CLAIM, audit_claim_unstable },
    { "2-fig5-curve", "§2, Fig. 5",
      "The curve separating the left and right basins (p = 0) is smooth, presumably an invariant manifold on which the "
      "dynamics is not asymptotic, and has fixed points of (1.5); its existence and the dynamics on it remain open",
      NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, AUDIT_CLAIM, audit_claim_fig5_curve },
};

long audit_items_count(void)
{
    return (long) (sizeof audit_items / sizeof audit_items[0]);
}
