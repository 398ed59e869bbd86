"""Trajectories, basins and scattering as numpy arrays: the same numbers as
'foilx orbit/basins/scatter' (one library, two clients), energy conserved
along the trajectory array with H checked against the certified U of
'foilx eval', the contact event where it is declared."""
import math

import numpy as np

from harness import check, cli, done

import foilx

# ---- one trajectory: (1.5) from (0.5, 2) at rest, (2.1) ----
tr = foilx.trajectory(0.5, 2.0)
S = tr.states
check(S.dtype == np.float64 and S.ndim == 2 and S.shape[1] == 6 and S.shape[0] >= 10, f"states shape {S.shape}")
check(tr.outcome == "falls-left", f"outcome {tr.outcome}")
check(tuple(S[0]) == (0.0, 0.5, 2.0, 0.0, 0.0, tr.H0), f"first state {S[0]}, H0 {tr.H0}")
check(S[-1, 0] == tr.t and np.all(np.diff(S[:, 0]) > 0), "times increase to the event time")
# the CLI's CSV of the same run, %.17g: the very same doubles
st, out, err = cli("orbit", "--x0", "0.5", "--y0", "2", "--csv", "-")
rows = np.array([[float(v) for v in l.split(",")] for l in out.splitlines() if l and l[0] not in "#t"])
check(rows.shape == S.shape and np.array_equal(rows, S), f"CLI CSV {rows.shape} vs {S.shape}")
# energy conservation along the array, relative to T(0) + |U(0)| as the drift is defined
H = S[:, 5]
check(np.max(np.abs(H - tr.H0)) / abs(tr.H0) <= tr.drift * (1 + 1e-12) and tr.drift < 1e-9,
      f"energy drift {np.max(np.abs(H - tr.H0))}, reported {tr.drift}")
# H = |p|^2 / (2 mu) + U, mu = m + rho pi R^2, with U from the certified evaluation
mu = 1 + math.pi
for k in (0, len(S) // 2, len(S) - 2):
    t, x, y, px, py, h = S[k]
    st, out, err = cli("eval", "--x", repr(x), "--y", repr(y), "--format", "json")
    U = float(__import__("json").loads(out)["U"])
    Hk = (px * px + py * py) / (2 * mu) + U
    check(abs(Hk - h) <= 1e-12 * (abs(h) + (px * px + py * py) / (2 * mu)), f"H at state {k}: {h} vs {Hk}")
    check(abs(Hk - tr.H0) <= 1e-9 * abs(tr.H0), f"energy at state {k}: {Hk} vs H0 {tr.H0}")
# the fall onto the left source is declared at d = R (1 + contact_gap)
x, y = S[-1, 1], S[-1, 2]
d = math.hypot(x + 2, y)
check(abs(d - (1 + 1e-4)) < 1e-9, f"contact distance {d}")
# undecided at tmax is a status, not an exception
u = foilx.trajectory(0.5, 2.0, tmax=1)
check(u.outcome == "undecided" and u.t == 1 and len(u.states) > 2, f"tmax = 1: {u.outcome} at {u.t}")
short = foilx.trajectory(0.5, 2.0, max_points=5)
check(short.outcome == "undecided" and len(short.states) == 5 and "max_points" in short.reason, "max_points")
# another stepper and parameters, exact inputs: same as the CLI
kw = dict(a="3/2", q1=1, q2="1/2", stepper="rkf45", epsabs="1e-10", epsrel=1e-10, tmax=50)
o = foilx.trajectory(0.0, 1.5, 0.1, 0, **kw)
st, out, err = cli("orbit", "--x0", "0", "--y0", "1.5", "--px0", "0.1", "--a", "3/2", "--q1", "1", "--q2", "1/2",
                   "--stepper", "rkf45", "--epsabs", "1e-10", "--epsrel", "1e-10", "--tmax", "50", "--csv", "-")
rows = np.array([[float(v) for v in l.split(",")] for l in out.splitlines() if l and l[0] not in "#t"])
check(rows.shape == o.states.shape and np.array_equal(rows, o.states), f"rkf45 run vs CLI: {rows.shape} {o.states.shape}")
check(o.params.a == __import__("fractions").Fraction(3, 2), "exact a back")

# ---- basins on a small grid against 'foilx basins --csv' ----
for extra, kw in (([], {}), (["--init", "aimed", "--V", "1.5", "--stride", "1", "--a", "5/2"],
                             {"init": "aimed", "V": 1.5, "stride": 1, "a": "5/2"})):
    b = foilx.basins(nx=12, ny=9, x=(-4, 4), y=("-3", 3), **kw)
    check(b.labels.shape == (9, 12) and b.time.shape == (9, 12) and b.integrated.shape == (9, 12)
          and b.labels.dtype == np.uint8 and b.x.shape == (12,) and b.y.shape == (9,), f"basins shapes {extra}")
    st, out, err = cli("basins", "--nx", "12", "--ny", "9", "--x", "-4:4", "--y", "-3:3", "--no-progress",
                       "--csv", "-", *extra)
    lines = [l.split(",") for l in out.splitlines() if l and l[0].isdigit()]
    check(len(lines) == 12 * 9, f"basins CSV rows {len(lines)}")
    bad = 0
    for i, j, x, y, lab, t, integ in lines:
        i, j = int(i), int(j)
        ok = (foilx.LABELS[b.labels[j, i]] == lab and abs(b.x[i] - float(x)) <= 1e-9 * (1 + abs(float(x)))
              and abs(b.y[j] - float(y)) <= 1e-9 * (1 + abs(float(y))) and b.integrated[j, i] == int(integ)
              and ((t == "" and math.isnan(b.time[j, i])) or (t != "" and abs(float(t) - b.time[j, i]) <= 1e-6 * abs(float(t)))))
        if not ok and bad < 5:
            print(f"  pixel ({i}, {j}): CLI {lab} {t} {integ}; python {foilx.LABELS[b.labels[j, i]]} {b.time[j, i]} {b.integrated[j, i]}")
        bad += not ok
    check(bad == 0, f"basins {extra}: {bad} pixels differ from the CLI")
    check(sum(b.counts.values()) == 12 * 9 and all(b.counts[foilx.LABELS[k]] == int(np.sum(b.labels == k)) for k in range(6)),
          f"basins counts {b.counts}")
    # in-disc exactly at the pixel centres inside a contact disc
    a = float(b.params.a)
    X, Y = np.meshgrid(b.x, b.y)
    inside = ((X - a) ** 2 + Y ** 2 <= 1) | ((X + a) ** 2 + Y ** 2 <= 1)
    check(np.array_equal(inside, b.labels == 5), "in-disc pixels")

# ---- scattering runs against 'foilx scatter --csv' ----
s = foilx.scatter(1, n=7, b0=(-6, "6"))
st, out, err = cli("scatter", "--E", "1", "--n", "7", "--b0", "-6:6", "--csv", "-", "--no-progress")
rows = [l.split(",") for l in out.splitlines() if l and l[0].isdigit()]
check(len(rows) == 7 and s.b0.shape == (7,) and s.outcome.dtype == np.uint8, "scatter shapes")
for k, (E, b0, outc, th, b1, t, drift) in enumerate(rows):
    same = (abs(s.b0[k] - float(b0)) < 1e-12 and foilx.LABELS[s.outcome[k]] == outc
            and (th == "" and math.isnan(s.theta[k]) or th != "" and abs(float(th) - s.theta[k]) < 1e-10)
            and (b1 == "" and math.isnan(s.b1[k]) or b1 != "" and abs(float(b1) - s.b1[k]) < 1e-9)
            and abs(float(t) - s.t[k]) <= 1e-8 * float(t))
    check(same, f"scatter run {k}: CLI {rows[k]} vs python {s.b0[k]} {s.outcome[k]} {s.theta[k]} {s.b1[k]} {s.t[k]}")
# mirror symmetry of (2.1)? no: q1 != q2; but b0 -> the outgoing b1 = b0 far away (free motion)
check(abs(s.b1[0] - s.b0[0]) < 0.5, f"b1 of the farthest run {s.b1[0]} near b0 {s.b0[0]}")

# ---- progress and cancellation (the library's hooks) ----
calls = []
ref = foilx.basins(nx=40, ny=30, x=(-4, 4), y=(-3, 3))
b = foilx.basins(nx=40, ny=30, x=(-4, 4), y=(-3, 3), progress=lambda st, d, n: calls.append((st, d, n)))
check(np.array_equal(b.labels, ref.labels) and np.array_equal(b.integrated, ref.integrated), "progress changes nothing")
stages = [c[0] for c in calls]
check(len(calls) >= 4 and stages[0] == "basins, stride 8" and stages[-1] == "basins, stride 1", f"stages {sorted(set(stages))}")
ok = all(calls[k][1] <= calls[k + 1][1] for k in range(len(calls) - 1) if calls[k][0] == calls[k + 1][0])
ends = all(calls[k][1] == calls[k][2] for k in range(len(calls)) if k + 1 == len(calls) or calls[k + 1][0] != calls[k][0])
check(ok and ends, f"counts non-decreasing within a stage and ending at the total: {calls[:6]}")
n = []
try:
    foilx.basins(nx=40, ny=30, x=(-4, 4), y=(-3, 3), progress=lambda st, d, t: n.append(d) or len(n) >= 2)
    check(False, "a true return of progress did not cancel")
except foilx.Cancelled:
    check(len(n) == 2, f"cancelled at the 2nd call, {len(n)} calls")
try:
    foilx.scatter(1, n=600, progress=lambda st, d, t: 1 / 0 if d > 0 else None)
    check(False, "an exception in progress did not propagate")
except ZeroDivisionError:
    pass
try:
    foilx.scatter(1, n=7, progress=3)
    check(False, "a progress that is not callable was taken")
except TypeError as e:
    check("progress = 3" in str(e), str(e))
sc = []
s2 = foilx.scatter(1, n=7, b0=(-6, "6"), progress=lambda st, d, t: sc.append((st, d, t)))
check(np.array_equal(s2.outcome, s.outcome) and sc and sc[-1] == ("scatter", 7, 7), f"scatter progress {sc}")
done("py_test_dynamics")
