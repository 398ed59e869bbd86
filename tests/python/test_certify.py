"""foilx.basins_certify (the library's foilx_basins_certify): pixel by pixel
against `foilx basins --certify --csv -`, against the floating-point
foilx.basins where both decide, the reasons of the undecided pixels, the
counts, refused inputs, progress, cancellation and Ctrl-C."""
import math
import os
import signal
import sys
import threading
import time
from fractions import Fraction

import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
from harness import check, cli, done  # noqa: E402

import foilx  # noqa: E402

G = dict(nx=12, ny=9, x=(-4, 4), y=(-3, 3))
GCLI = ["--nx", "12", "--ny", "9", "--x", "-4:4", "--y", "-3:3"]


def consistent(c, name):
    """What holds for every certified grid: codes, counts, reasons, times."""
    lab = c.labels
    check(lab.shape == (c.y.size, c.x.size) and lab.dtype == np.uint8, f"{name}: shape {lab.shape}")
    check(np.array_equal(c.certified, lab <= 2), f"{name}: certified = falls or escapes")
    counts = np.bincount(lab.ravel(), minlength=6)
    check([c.counts[k] for k in foilx.LABELS] == list(counts), f"{name}: counts {c.counts} vs {counts}")
    check(c.ncert == int(c.certified.sum()) and c.ndomain == int((lab != 5).sum()),
          f"{name}: ncert {c.ncert}, ndomain {c.ndomain}")
    check(c.status == ("certified" if c.ncert == c.ndomain else "undecided"), f"{name}: status {c.status}")
    und = (lab == 3) | (lab == 4)
    check(bool(np.all(c.reason[und] > 0)) and bool(np.all(c.reason[~und] == 0)),
          f"{name}: a reason exactly on the undecided pixels: {c.reason[und]} / {c.reason[~und].max()}")
    check(c.reasons[0] == "" and all(r for r in c.reasons[1:]) and len(set(c.reasons)) == len(c.reasons)
          and int(c.reason.max()) < len(c.reasons), f"{name}: reasons {c.reasons}")
    falls = lab <= 1
    check(bool(np.all(c.t_lo[falls] <= c.t_hi[falls])) and bool(np.all(np.isfinite(c.t_hi[lab <= 4]))),
          f"{name}: t_lo <= t_hi on falls")
    check(bool(np.all(np.isnan(c.t_hi[lab == 5]))) and bool(np.all(c.pixel_pass[lab == 5] == 0))
          and bool(np.all(c.pixel_pass[lab != 5] >= 1)), f"{name}: in-disc pixels not integrated")
    check(len(c.passes) == len(c.runs) and all(p[0] in ("direct", "lohner") and p[1] >= 53 for p in c.passes),
          f"{name}: passes {c.passes}, runs {c.runs}")
    # the disc pixels from the disc equations, the centres of the window
    a, R = float(c.params.a), float(c.params.R)
    X, Y = np.meshgrid(c.x, c.y)
    check(np.array_equal(lab == 5, ((X - a) ** 2 + Y ** 2 <= R * R) | ((X + a) ** 2 + Y ** 2 <= R * R)),
          f"{name}: in-disc pixels")


# ---- against the floating-point basins, where both decide (labels and the hint counts) ----
fp = foilx.basins(**G)
c = foilx.basins_certify(**G, hint=fp)
consistent(c, "tmax 200")
both = (c.labels <= 2) & (fp.labels <= 2)
check(both.sum() > 0.5 * c.ndomain, f"both decide on {both.sum()} of {c.ndomain} pixels")
check(np.array_equal(c.labels[both], fp.labels[both]),
      f"certified = floating point where both decide: {np.argwhere(both & (c.labels != fp.labels))}")
check(np.array_equal(c.labels == 5, fp.labels == 5), "in-disc pixels as in the floating-point grid")
hint = {"agree": int((both & (c.labels == fp.labels)).sum()), "disagree": int((both & (c.labels != fp.labels)).sum()),
        "undecided": int(((c.labels <= 2) & (fp.labels >= 3) & (fp.labels <= 4)).sum())}
check(c.hint == hint, f"hint counts {c.hint} vs {hint}")
check(foilx.basins_certify(**G, hint=fp.labels).hint == hint, "hint as an array")
check(foilx.basins_certify(**G).hint is None, "no hint, no counts")
check(c.params == foilx.Params(*(Fraction(v) for v in (2, 5, 1, 1, 1, 1))), f"params {c.params}")
cp = foilx.basins_certify(nx=4, ny=3, a="21/10", q2="1.5")
check(cp.params.a == Fraction(21, 10) and cp.params.q2 == Fraction(3, 2), f"exact params {cp.params}")


# aimed starts (Fig. 6): escapes too, and the same agreement
fa = foilx.basins(**G, init="aimed", V=2)
ca = foilx.basins_certify(**G, init="aimed", V=2, hint=fa)
consistent(ca, "aimed")
both = (ca.labels <= 2) & (fa.labels <= 2)
check(ca.counts["escapes"] > 0 and np.array_equal(ca.labels[both], fa.labels[both])
      and ca.hint["disagree"] == 0 and ca.hint["agree"] == both.sum(), f"aimed: {ca.counts} {ca.hint}")
check(bool(np.all(ca.t_lo[ca.labels == 2] == ca.t_hi[ca.labels == 2])), "escapes: t_lo = t_hi (the proven time)")

# ---- a short time limit: undecided pixels with their reason; what is decided agrees ----
s = foilx.basins_certify(**G, tmax=8, passes=1)
consistent(s, "tmax 8")
check(s.counts["undecided"] > 0 and len(s.reasons) >= 2, f"tmax 8 leaves pixels undecided: {s.counts}")
dec = s.labels <= 2
check(np.array_equal(s.labels[dec], c.labels[dec]), "decided by tmax 8 = decided by tmax 200")
check(bool(np.all(s.t_lo[dec] <= 8)), "what tmax 8 decides happens before 8")
check(len(s.passes) == 1 and s.passes[0][0] == "direct", f"one direct pass: {s.passes}")

# ---- pixel by pixel against the command line (same library function, another client) ----
for kw, args in ((dict(tmax=8, passes=1), ["--tmax", "8", "--passes", "1"]), ({}, []),
                 (dict(init="aimed", V=2, method="lohner", passes=1), ["--init", "aimed", "--V", "2",
                                                                       "--valid-method", "lohner", "--passes", "1"])):
    r = foilx.basins_certify(**G, **kw)
    st, out, err = cli("basins", "--certify", *GCLI, *args, "--csv", "-", "--no-progress")
    rows = [l for l in out.splitlines() if l and l[0].isdigit()]
    check(len(rows) == 12 * 9, f"CLI rows {len(rows)}")
    for line in rows:
        f = line.split(",", 13)
        i, j = int(f[0]), int(f[1])
        why = f[13].strip('"')
        tlo = float(f[6]) if f[6] else math.nan
        thi = float(f[7]) if f[7] else math.nan
        same = (foilx.LABELS[r.labels[j, i]] == f[4] and int(f[5]) == int(r.certified[j, i])
                and int(f[10]) == r.pixel_pass[j, i] and int(f[11]) == r.nsteps[j, i]
                and r.reasons[r.reason[j, i]] == why and abs(float(f[2]) - r.x[i]) < 1e-8
                and abs(float(f[3]) - r.y[j]) < 1e-8
                # (the CLI prints t_lo of the decided pixels only)
                and (math.isnan(tlo) and (math.isnan(r.t_lo[j, i]) or r.labels[j, i] >= 3)
                     or abs(tlo - r.t_lo[j, i]) <= 1e-15 * abs(tlo))
                and (math.isnan(thi) and math.isnan(r.t_hi[j, i]) or abs(thi - r.t_hi[j, i]) <= 1e-15 * abs(thi)))
        check(same, f"{kw} pixel ({i}, {j}): CLI {f} vs python {r.labels[j, i]} {r.pixel_pass[j, i]} "
                    f"{r.t_lo[j, i]} {r.t_hi[j, i]} {r.reasons[r.reason[j, i]]!r}")

# ---- refused inputs: ValueError with the library's message, before any work ----
for kw, words in ((dict(nx=1000, ny=401), ("1000 x 401", "400000")), (dict(passes=5), ("passes = 5",)),
                  (dict(passes=0), ("passes = 0",)), (dict(tmax=0), ("tmax = 0",)),
                  (dict(method="rk4"), ("method = 'rk4'",)), (dict(a=0), ("a = 0",)),
                  (dict(n=4, hint=np.zeros((3, 4), np.uint8)), ("hint",)), (dict(R=1.5), ("R = 1.5", "float"))):
    t0 = time.monotonic()
    try:
        foilx.basins_certify(**kw)
        check(False, f"{kw} accepted")
    except ValueError as e:
        check(all(w in str(e) for w in words) and "\n" not in str(e), f"{kw}: {e}")
    check(time.monotonic() - t0 < 2, f"{kw} refused before the work")
try:
    foilx.basins_certify(4, progress="no")
    check(False, "a progress that is not callable was taken")
except TypeError as e:
    check("progress" in str(e), str(e))

# ---- progress and cancellation (the library's progress hook) ----
calls = []
p = foilx.basins_certify(**G, progress=lambda st, d, n: calls.append((st, d, n)))
check(np.array_equal(p.labels, c.labels) and np.array_equal(p.t_hi, c.t_hi, equal_nan=True), "progress changes nothing")
check(calls and calls[0][0].startswith("certify, pass 1") and calls[-1][1] == calls[-1][2],
      f"progress stages and the last count: {calls[:3]} .. {calls[-1:]}")
mono = all(calls[k][1] <= calls[k + 1][1] for k in range(len(calls) - 1) if calls[k][0] == calls[k + 1][0])
check(mono, f"counts non-decreasing within a stage: {calls}")
n = []
try:
    foilx.basins_certify(nx=40, ny=30, progress=lambda st, d, t: n.append(d) or len(n) >= 2)
    check(False, "a true return of progress did not cancel")
except foilx.Cancelled:
    check(len(n) == 2, f"cancelled at the 2nd call, {len(n)} calls")
try:
    foilx.basins_certify(nx=40, ny=30, progress=lambda st, d, t: 1 / 0)
    check(False, "an exception in progress did not propagate")
except ZeroDivisionError:
    pass

# Ctrl-C: SIGINT to the process while the main thread certifies a grid of
# about 10 core-seconds without a callback; the library's progress hook
# takes the GIL and raises KeyboardInterrupt within a few pixels.
timer = threading.Timer(0.3, os.kill, (os.getpid(), signal.SIGINT))
t0 = time.monotonic()
timer.start()
try:
    foilx.basins_certify(nx=60, ny=60, x=(-8, 8), y=(-6, 6))
    check(False, "Ctrl-C did not stop basins_certify")
except KeyboardInterrupt:
    check(time.monotonic() - t0 < 8, f"stopped {time.monotonic() - t0:.2f} s after the start")
timer.join()
done("py_test_certify")
