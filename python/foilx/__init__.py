"""foilx from Python: certified equilibria and bifurcation tables of a balanced
circular foil between two fixed point sources, and its (heuristic,
floating-point) dynamics as numpy arrays. See notes/python.md.

Exact inputs: every parameter (a, q1, q2, R, rho, m, the ends of a_range) is
an exact rational given as an int, a fractions.Fraction, a decimal.Decimal or
a str ("2", "1.43", "143/100", "2.5e-3", read by the library's own parser).
A float is refused (ValueError): 1.43 is not 143/100; pass "1.43", or
Fraction(1.43) for the binary value exactly. Results give them back as
Fractions.

Balls: a certified number is a Ball(mid, rad) of two decimal strings: the
closed interval [mid - rad, mid + rad], the decimals read exactly, contains
the true value (mid is rounded to `digits` significant digits and rad, rounded
up, covers that rounding). float(ball) is the midpoint as a float (not
certified); ball.lower / ball.upper are the exact ends as Fractions.

Undecided is not an exception: results carry status "certified" or
"undecided" and the reason. Bad input raises ValueError naming the bad value.
The long computations release the GIL.

Initial conditions, energies and tolerances of the dynamics are floats (the
integration is floating point; an int, Fraction or str is rounded to the
nearest float).
"""
from __future__ import annotations

import dataclasses
import decimal
import numbers
from fractions import Fraction
from typing import NamedTuple, Optional, Tuple

import numpy as np

from . import _foilx

__all__ = [
    "Ball", "Params", "Equilibrium", "Excluded", "Equilibria", "AtValue", "CriticalValue", "Cell",
    "BifurcationTable", "Trajectory", "Basins", "CertifiedBasins", "Scatter",
    "equilibria", "bifurcation", "trajectory", "basins", "basins_certify", "scatter", "steppers",
    "LABELS", "Cancelled", "__version__",
]

__version__, _steppers = _foilx.info()

# raised when a basins or scattering run is stopped by its progress callback
Cancelled = _foilx.Cancelled

# basins labels and scattering outcomes (numpy uint8 codes)
LABELS = ("falls-left", "falls-right", "escapes", "undecided", "failed", "in-disc")

_PARAMS = ("a", "q1", "q2", "R", "rho", "m")


def steppers() -> Tuple[str, ...]:
    """The GSL steppers of the integrator; the first is the default."""
    return tuple(_steppers.split("|"))


class Ball(NamedTuple):
    """A certified enclosure: [mid - rad, mid + rad] (decimals read exactly)
    contains the true value."""
    mid: str
    rad: str

    @property
    def lower(self) -> Fraction:
        return Fraction(self.mid) - Fraction(self.rad)

    @property
    def upper(self) -> Fraction:
        return Fraction(self.mid) + Fraction(self.rad)

    def contains(self, value) -> bool:
        """Whether the exact value (int, Fraction, str, or a float read
        exactly) lies in the ball."""
        v = Fraction(value)
        return self.lower <= v <= self.upper

    def __float__(self) -> float:
        return float(Fraction(self.mid))

    def __str__(self) -> str:
        return f"{self.mid} +/- {self.rad}"


@dataclasses.dataclass(frozen=True)
class Params:
    """The exact parameters of (1.4): sources at (-a, 0) and (a, 0) of
    intensities q1, q2; foil radius R, fluid density rho, mass m."""
    a: Fraction
    q1: Fraction
    q2: Fraction
    R: Fraction
    rho: Fraction
    m: Fraction


@dataclasses.dataclass(frozen=True)
class Equilibrium:
    x: Ball
    y: Ball
    U: Ball
    h: Tuple[Ball, Ball]                 # eigenvalues of Hess U, h[0] <= h[1]
    flow_eigenvalues: Tuple[Tuple[Ball, Ball], Tuple[Ball, Ball]]  # +-lambda_i = (re, im)
    potential: str                       # "maximum", "minimum", "saddle", "degenerate", "undecided"
    phase: str                           # "saddle-saddle", "saddle-center", "center-center", ...
    on_axis: bool                        # y = 0 exactly


@dataclasses.dataclass(frozen=True)
class Excluded:
    """A root of the cleared system that is not an equilibrium, and why."""
    x: Ball
    y: Ball
    reason: str


@dataclasses.dataclass(frozen=True)
class Equilibria:
    params: Params
    status: str                          # "certified" (list proven complete) or "undecided"
    count_certified: bool                # the count is proven even if a type is undecided
    reason: str                          # why undecided ("" when certified)
    equilibria: Tuple[Equilibrium, ...]
    excluded: Tuple[Excluded, ...]
    prec: int                            # working precision (bits) that succeeded

    @property
    def count(self) -> int:
        return len(self.equilibria)

    @property
    def certified(self) -> bool:
        return self.status == "certified"


@dataclasses.dataclass(frozen=True)
class AtValue:
    """The equilibria at a critical value itself: certified for q1 = q2 (counted
    exactly on the axes) and at rational values where no equilibrium is
    degenerate; degenerate ones are in count and degenerate, not in the types."""
    status: str                          # "certified" or "undecided"
    count: int
    on_axis: int
    off_axis: int
    saddle: int
    maximum: int
    minimum: int
    degenerate: int
    text: str                            # the degenerate equilibria in words, or why not counted

    @property
    def certified(self) -> bool:
        return self.status == "certified"


@dataclasses.dataclass(frozen=True)
class CriticalValue:
    polynomial: str                      # irreducible, in a, e.g. "a^2-2"
    coefficients: Tuple[int, ...]        # of the polynomial, constant term first
    value: Ball                          # the certified critical value of a
    interval: Tuple[Fraction, Fraction]  # isolating interval, exact
    closed_form: str                     # e.g. "Sqrt(2)" (Calcium), or ""
    origin: str                          # which critical polynomials vanish there
    at_value: AtValue                    # the equilibria at the value itself


@dataclasses.dataclass(frozen=True)
class Cell:
    """An open interval of a between critical values, and the certified count
    at its witness."""
    lower: object                        # a Fraction (the range's end) or a CriticalValue
    upper: object
    witness: Fraction
    status: str                          # "certified" or "undecided"
    count: int
    on_axis: int
    off_axis: int
    off_axis_on_x0: int
    saddle: int
    maximum: int
    minimum: int
    type_undecided: int
    count_boxes_certified: bool
    count_core: int
    count_core_certified: bool
    reason: str


@dataclasses.dataclass(frozen=True)
class BifurcationTable:
    q1: Fraction
    q2: Fraction
    R: Fraction
    status: str                          # "certified" or "undecided"
    reason: str
    a_range: Tuple[Fraction, Fraction]
    critical_values: Tuple[CriticalValue, ...]
    cells: Tuple[Cell, ...]
    critical_polynomials: int
    claim_only_axes: Optional[Tuple[bool, str]]   # q1 = q2: (proven, certificate)
    seconds: float

    @property
    def counts(self) -> Tuple[int, ...]:
        return tuple(c.count for c in self.cells)


@dataclasses.dataclass(frozen=True)
class Trajectory:
    """HEURISTIC (floating-point GSL integration)."""
    params: Params
    outcome: str                         # "falls-left", "falls-right", "escapes", "undecided", "failed"
    reason: str
    t: float                             # event time (or the time reached)
    t_contact: float
    H0: float
    drift: float                         # relative energy drift
    nsteps: int
    states: np.ndarray                   # (n, 6): t, x, y, px, py, H at every accepted step


@dataclasses.dataclass(frozen=True)
class Basins:
    """HEURISTIC (floating-point GSL integration, refinement near boundaries)."""
    params: Params
    labels: np.ndarray                   # (ny, nx) uint8, codes of LABELS
    time: np.ndarray                     # (ny, nx) float32 event time, NaN where not integrated
    integrated: np.ndarray               # (ny, nx) uint8: 1 integrated, 2 decided early, 0 inferred
    x: np.ndarray                        # (nx,) pixel centres
    y: np.ndarray                        # (ny,)
    counts: dict                         # label name -> pixels
    ntraj: int
    nearly: int
    max_drift: float
    seconds: float


@dataclasses.dataclass(frozen=True)
class CertifiedBasins:
    """CERTIFIED: every pixel centre's outcome by validated Taylor integration
    in Arb balls from the exact rational centre (a theorem about the exact
    solution), or undecided / failed with the reason."""
    params: Params
    status: str                          # "certified" (every pixel outside the discs decided) or "undecided"
    labels: np.ndarray                   # (ny, nx) uint8, codes of LABELS ("in-disc" proven)
    certified: np.ndarray                # (ny, nx) bool: falls-left, falls-right or escapes proven
    pixel_pass: np.ndarray               # (ny, nx) uint8: the pass that decided (or the last tried), 0 none
    t_lo: np.ndarray                     # (ny, nx) falls: contact time in [t_lo, t_hi]; escapes: the time
    t_hi: np.ndarray                     #   the escape was proven; NaN where not integrated
    nsteps: np.ndarray                   # (ny, nx) int32 validated steps
    reason: np.ndarray                   # (ny, nx) uint8: 0 none, else the index of reasons
    reasons: Tuple[str, ...]             # reasons[0] == "", reasons[c] the text of code c
    x: np.ndarray                        # (nx,) pixel centres
    y: np.ndarray                        # (ny,)
    passes: Tuple[Tuple[str, int, int], ...]   # per pass: method, precision (bits), Taylor order
    runs: Tuple[int, ...]                # validated runs per pass
    counts: dict                         # label name -> pixels
    ndomain: int                         # pixels outside the discs
    ncert: int                           # certified pixels
    hint: Optional[dict]                 # against the hint's labels: agree, disagree, undecided (or None)
    seconds: float
    cpu_seconds: float
    threads: int


@dataclasses.dataclass(frozen=True)
class Scatter:
    """HEURISTIC (floating-point GSL integration)."""
    params: Params
    b0: np.ndarray
    theta: np.ndarray                    # NaN for falls
    b1: np.ndarray                       # NaN for falls
    t: np.ndarray
    drift: np.ndarray
    outcome: np.ndarray                  # uint8 codes of LABELS
    nearly: int
    max_drift: float
    seconds: float


def _exact_text(name: str, v) -> str:
    """An exact rational input as the text the library parses."""
    if isinstance(v, bool) or v is None:
        raise ValueError(f"{name} = {v!r}: not a number")
    if isinstance(v, float):
        raise ValueError(f"{name} = {v!r} is a float: exact inputs only; pass a str such as "
                         f"'{v!r}' (read as the decimal) or Fraction({v!r}) (the binary value)")
    if isinstance(v, decimal.Decimal):
        if not v.is_finite():
            raise ValueError(f"{name} = {v!r}: not a finite number")
        v = Fraction(v)
    if isinstance(v, numbers.Rational):
        f = Fraction(v)
        return str(f.numerator) if f.denominator == 1 else f"{f.numerator}/{f.denominator}"
    if isinstance(v, str):
        return v
    raise ValueError(f"{name} = {v!r}: not an int, Fraction, Decimal or str")


def _float(name: str, v) -> float:
    """A floating-point input: a float, or an exact value rounded to nearest."""
    if isinstance(v, bool) or v is None:
        raise ValueError(f"{name} = {v!r}: not a number")
    if isinstance(v, float):
        return v
    if isinstance(v, str):
        q = _foilx.rational(v)
        if q is None:
            raise ValueError(f"{name} = {v!r} is not a rational number (an integer, a decimal such as 1.43 "
                             f"or 2.5e-3, or a fraction such as 143/100)")
        return float(Fraction(q))
    if isinstance(v, (numbers.Rational, decimal.Decimal)):
        return float(Fraction(v))
    if isinstance(v, numbers.Real):
        return float(v)
    raise ValueError(f"{name} = {v!r}: not a number")


def _params_arg(a, q1, q2, R, rho, m) -> tuple:
    vals = (a, q1, q2, R, rho, m)
    return tuple(None if v is None else _exact_text(n, v) for n, v in zip(_PARAMS, vals))


def _params(t) -> Params:
    return Params(*(Fraction(s) for s in t))


def _ball(t) -> Ball:
    return Ball(*t)


def equilibria(a=None, q1=None, q2=None, R=None, rho=None, m=None, *, digits: int = 15) -> Equilibria:
    """Every equilibrium strictly outside both contact discs, each in a box
    proven to hold exactly one; the count proven complete when status is
    "certified". Parameters left out take the paper's (2.1): a = 2, q1 = 5,
    q2 = 1, R = rho = m = 1."""
    r = _foilx.equilibria(_params_arg(a, q1, q2, R, rho, m), int(digits))
    p, status, count_cert, reason, prec, eqs, exc = r
    out = []
    for e in eqs:
        x, y, U, h0, h1, l0r, l0i, l1r, l1i, pot, phase, on_axis = e
        out.append(Equilibrium(_ball(x), _ball(y), _ball(U), (_ball(h0), _ball(h1)),
                               ((_ball(l0r), _ball(l0i)), (_ball(l1r), _ball(l1i))),
                               pot, phase, bool(on_axis)))
    return Equilibria(_params(p), "certified" if status == 0 else "undecided", bool(count_cert), reason,
                      tuple(out), tuple(Excluded(_ball(x), _ball(y), why) for x, y, why in exc), prec)


def bifurcation(q1=None, q2=None, R=None, *, a_range=(0, 5), prec: int = 128,
                digits: int = 20) -> BifurcationTable:
    """The certified critical values of a in a_range (exact ends, lo >= 0) and
    the certified count of equilibria on every cell between them, for exact
    q1, q2, R (defaults 5, 1, 1)."""
    lo, hi = a_range
    r = _foilx.bifurcation(_params_arg(None, q1, q2, R, None, None), _exact_text("a_range low end", lo),
                           _exact_text("a_range high end", hi), int(prec), int(digits))
    p, status, reason, lo_s, hi_s, npolys, seconds, crit, cells, claim_checked, claim_proven, claim_text = r
    cv = []
    for poly, coeffs, value, ilo, ihi, closed, origin, at in crit:
        c = tuple(int(w) for w in coeffs.split()[1:])
        av = AtValue("certified" if at[0] == 0 else "undecided", *at[1:])
        cv.append(CriticalValue(poly, c, _ball(value), (Fraction(ilo), Fraction(ihi)), closed, origin, av))
    lo_f, hi_f = Fraction(lo_s), Fraction(hi_s)
    cl = []
    for i, (wit, st, n_axis, n_off, n_off_x0, n_s, n_max, n_min, n_und, n_core, own, core, why) in enumerate(cells):
        cl.append(Cell(lo_f if i == 0 else cv[i - 1], hi_f if i == len(cv) else cv[i], Fraction(wit),
                       "certified" if st == 0 else "undecided", n_axis + n_off, n_axis, n_off, n_off_x0,
                       n_s, n_max, n_min, n_und, bool(own), int(n_core), bool(core), why))
    pp = _params(p)
    return BifurcationTable(pp.q1, pp.q2, pp.R, "certified" if status == 0 else "undecided", reason,
                            (lo_f, hi_f), tuple(cv), tuple(cl), npolys,
                            (bool(claim_proven), claim_text) if claim_checked else None, seconds)


def _dyn_opts(tmax_default, tmax, stepper, epsabs, epsrel, contact_gap, r_far, max_steps) -> tuple:
    d = list(_foilx.dyn_defaults(float(tmax_default)))
    if stepper is not None:
        if not isinstance(stepper, str):
            raise ValueError(f"stepper = {stepper!r}: not a str")
        d[0] = stepper
    for k, (n, v) in enumerate((("epsabs", epsabs), ("epsrel", epsrel), ("tmax", tmax),
                                ("contact_gap", contact_gap), ("r_far", r_far)), start=1):
        if v is not None:
            d[k] = _float(n, v)
    if max_steps is not None:
        d[6] = _int("max_steps", max_steps)
    return tuple(d)


def _int(name: str, v) -> int:
    if isinstance(v, bool) or not isinstance(v, numbers.Integral):
        raise ValueError(f"{name} = {v!r}: not an integer")
    v = int(v)
    if not -2**31 < v < 2**31:
        raise ValueError(f"{name} = {v}: out of range")
    return v


def trajectory(x0, y0, px0=0.0, py0=0.0, *, a=None, q1=None, q2=None, R=None, rho=None, m=None,
               tmax=200.0, stepper=None, epsabs=None, epsrel=None, contact_gap=None, r_far=None,
               max_steps=None, max_points: int = 10**7) -> Trajectory:
    """One trajectory of (1.5) from (x0, y0, px0, py0) (HEURISTIC: GSL
    odeiv2, as `foilx orbit`), every accepted state in `states`."""
    s0 = tuple(_float(n, v) for n, v in (("x0", x0), ("y0", y0), ("px0", px0), ("py0", py0)))
    o = _dyn_opts(200.0, tmax, stepper, epsabs, epsrel, contact_gap, r_far, max_steps)
    r = _foilx.trajectory(_params_arg(a, q1, q2, R, rho, m), s0, o, int(max_points))
    p, outcome, reason, t, tc, H0, drift, nsteps, npoints, states = r
    arr = np.frombuffer(states, dtype=np.float64).reshape(npoints, 6)
    return Trajectory(_params(p), outcome, reason, t, tc, H0, drift, nsteps, arr)


def _range(name, v) -> Tuple[float, float]:
    try:
        lo, hi = v
    except (TypeError, ValueError):
        raise ValueError(f"{name} = {v!r}: not a pair (lo, hi)") from None
    return _float(name + " low end", lo), _float(name + " high end", hi)


def _check_progress(progress):
    if progress is not None and not callable(progress):
        raise TypeError(f"progress = {progress!r}: not callable (stage, done, total)")


def basins(n: int = 200, *, nx=None, ny=None, x=(-5, 5), y=(-4, 4), init: str = "rest", V=1.5,
           stride: int = 8, halo: int = 1, symmetry: bool = True, early: bool = True,
           a=None, q1=None, q2=None, R=None, rho=None, m=None, tmax=200.0, stepper=None,
           epsabs=None, epsrel=None, contact_gap=None, r_far=None, max_steps=None, progress=None) -> Basins:
    """The outcome of the trajectory from every pixel centre of an nx x ny
    grid of initial positions (as `foilx basins`): init "rest" (p = 0, Fig. 5)
    or "aimed" (speed V at the origin, Fig. 6). HEURISTIC.
    progress: called as progress(stage, done, total) now and then (stages
    "basins, stride 8" .. "basins, stride 1"); a true return raises
    Cancelled, an exception it raises propagates; Ctrl-C stops the run
    (KeyboardInterrupt). Nothing partial is returned."""
    if init not in ("rest", "aimed"):
        raise ValueError(f"init = {init!r}: must be 'rest' or 'aimed'")
    nx = _int("nx", n if nx is None else nx)
    ny = _int("ny", n if ny is None else ny)
    xlo, xhi = _range("x", x)
    ylo, yhi = _range("y", y)
    bo = (nx, ny, xlo, xhi, ylo, yhi, 1 if init == "aimed" else 0, _float("V", V), _int("stride", stride),
          _int("halo", halo), 1 if symmetry else 0, 1 if early else 0)
    o = _dyn_opts(200.0, tmax, stepper, epsabs, epsrel, contact_gap, r_far, max_steps)
    _check_progress(progress)
    r = _foilx.basins(_params_arg(a, q1, q2, R, rho, m), o, bo, progress)
    p, nx, ny, lab, tim, integ, xs, ys, counts, ntraj, nearly, max_drift, seconds = r[:13]
    shape = (ny, nx)
    return Basins(_params(p), np.frombuffer(lab, dtype=np.uint8).reshape(shape),
                  np.frombuffer(tim, dtype=np.float32).reshape(shape),
                  np.frombuffer(integ, dtype=np.uint8).reshape(shape),
                  np.frombuffer(xs, dtype=np.float64), np.frombuffer(ys, dtype=np.float64),
                  dict(zip(LABELS, counts)), ntraj, nearly, max_drift, seconds)


def scatter(E, *, b0=(-6, 6), n: int = 1201, y0=-30, early: bool = True,
            a=None, q1=None, q2=None, R=None, rho=None, m=None, tmax=2000.0, stepper=None,
            epsabs=None, epsrel=None, contact_gap=None, r_far=None, max_steps=None, progress=None) -> Scatter:
    """Scattering runs from (b0_k, y0) upwards at energy E for n impact
    parameters b0_k evenly over the range b0 (as `foilx scatter`): the angle
    theta and the final impact parameter b1 of each escaping run. HEURISTIC.
    r_far defaults to 300, as in the command. progress: as for basins
    (stage "scatter")."""
    blo, bhi = _range("b0", b0)
    if r_far is None:
        r_far = 300.0   # the command's escape radius for scattering (y0 = -30 is far out)
    so = (_float("E", E), _float("y0", y0), blo, bhi, _int("n", n), 1 if early else 0)
    o = _dyn_opts(2000.0, tmax, stepper, epsabs, epsrel, contact_gap, r_far, max_steps)
    _check_progress(progress)
    r = _foilx.scatter(_params_arg(a, q1, q2, R, rho, m), o, so, progress)
    p, n, b0s, th, b1, t, drift, outc, nearly, max_drift, seconds = r
    f = lambda b: np.frombuffer(b, dtype=np.float64)
    return Scatter(_params(p), f(b0s), f(th), f(b1), f(t), f(drift), np.frombuffer(outc, dtype=np.uint8),
                   nearly, max_drift, seconds)


def basins_certify(n: int = 20, *, nx=None, ny=None, x=(-5, 5), y=(-4, 4), init: str = "rest", V=1.5,
                   passes: int = 2, method: str = "direct", tmax=200.0, a=None, q1=None, q2=None, R=None,
                   rho=None, m=None, hint=None, progress=None) -> CertifiedBasins:
    """The CERTIFIED basins (as `foilx basins --certify`): every pixel centre
    of an nx x ny grid (init "rest" or "aimed", V) gets the outcome of a
    validated integration in Arb balls up to tmax, a theorem about the exact
    solution, or "undecided" / "failed" with its reason (reason codes, the
    texts in .reasons). Pass 1 by method ("direct" or "lohner"); undecided
    pixels are retried by the later passes (Lohner, then twice the precision).
    About 5 ms per pixel and core: at most 400000 pixels. hint: the labels of
    a floating-point foilx.basins of the same grid (a Basins or an (ny, nx)
    array), only compared (.hint), never used as a proof. progress: as for
    basins (stages "certify, pass 1 (direct 64)", ...); Ctrl-C stops
    (KeyboardInterrupt); nothing partial is returned."""
    if init not in ("rest", "aimed"):
        raise ValueError(f"init = {init!r}: must be 'rest' or 'aimed'")
    if method not in ("direct", "lohner"):
        raise ValueError(f"method = {method!r}: must be 'direct' or 'lohner'")
    nx = _int("nx", n if nx is None else nx)
    ny = _int("ny", n if ny is None else ny)
    xlo, xhi = _range("x", x)
    ylo, yhi = _range("y", y)
    d = _foilx.basins_defaults()
    bo = (nx, ny, xlo, xhi, ylo, yhi, 1 if init == "aimed" else 0, _float("V", V)) + tuple(d[8:])
    co = (_int("passes", passes), 1 if method == "lohner" else 0, _float("tmax", tmax))
    h = None
    if hint is not None:
        lab = hint.labels if isinstance(hint, Basins) else np.asarray(hint)
        if lab.shape != (ny, nx):
            raise ValueError(f"hint: labels of shape {lab.shape} for a grid of ny x nx = ({ny}, {nx})")
        h = np.ascontiguousarray(lab, dtype=np.uint8).tobytes()
    _check_progress(progress)
    r = _foilx.basins_certify(_params_arg(a, q1, q2, R, rho, m), bo, co, h, progress)
    (p, nx, ny, lab, pas, tlo, thi, nst, rea, reasons, xs, ys, pinfo, counts, ndomain, ncert, nrun,
     agree, disagree, hund, seconds, cpu, threads) = r
    shape = (ny, nx)
    labels = np.frombuffer(lab, dtype=np.uint8).reshape(shape)
    f = lambda b, t: np.frombuffer(b, dtype=t).reshape(shape)
    return CertifiedBasins(_params(p), "certified" if ncert == ndomain else "undecided", labels,
                           labels <= 2, f(pas, np.uint8), f(tlo, np.float64), f(thi, np.float64),
                           f(nst, np.intc), f(rea, np.uint8), ("",) + tuple(reasons),
                           np.frombuffer(xs, dtype=np.float64), np.frombuffer(ys, dtype=np.float64),
                           tuple(pinfo), tuple(nrun[:len(pinfo)]), dict(zip(LABELS, counts)), ndomain, ncert,
                           None if h is None else {"agree": agree, "disagree": disagree, "undecided": hund},
                           seconds, cpu, threads)
