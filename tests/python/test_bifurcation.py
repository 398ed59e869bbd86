"""foilx.bifurcation against 'foilx bifurcation --format json', and the
closed forms of q1 = q2: critical values sqrt(2) (fold) and sqrt(1 + sqrt 2)
(pitchfork), counts 0 | 1 | 5 | 3 across a = 1, sqrt 2, sqrt(1 + sqrt 2)."""
from fractions import Fraction

from harness import check, cli_json, done

import foilx


def compare(args, kw):
    j = cli_json("bifurcation", *args, "--format", "json")
    t = foilx.bifurcation(**kw)
    tag = f"bifurcation({kw})"
    check(t.status == j["status"], f"{tag}: status {t.status} vs {j['status']}")
    check(t.critical_polynomials == j["critical_polynomials"], f"{tag}: critical polynomials")
    check(len(t.critical_values) == len(j["critical_values"]), f"{tag}: number of critical values")
    for c, d in zip(t.critical_values, j["critical_values"]):
        check(c.polynomial == d["polynomial"] and c.value.mid == d["value"] and c.closed_form == d["closed_form"]
              and c.origin == d["origin"], f"{tag}: critical value {c} vs {d}")
        check(c.interval == tuple(Fraction(v) for v in d["interval"]), f"{tag}: interval of {c.polynomial}")
        # the ball and the isolating interval are two enclosures of one root: they meet
        check(c.value.lower <= c.interval[1] and c.interval[0] <= c.value.upper, f"{tag}: {c.polynomial} ball vs interval")
        # the coefficients are the polynomial's: it changes sign across the interval (or vanishes at it)
        f = lambda x: sum(k * x ** i for i, k in enumerate(c.coefficients))
        lo, hi = c.interval
        check(f(lo) * f(hi) <= 0, f"{tag}: {c.polynomial} has no sign change on its interval")
        a, b = c.at_value, d["at_value"]
        check((a.status, a.count, a.on_axis, a.off_axis, a.saddle, a.maximum, a.minimum, a.degenerate, a.text)
              == (b["status"], b["count"], b["on_axis"], b["off_axis"], b["saddle"], b["maximum"], b["minimum"],
                  b["degenerate"], b["text"]), f"{tag}: at the value {c.polynomial}: {a} vs {b}")
    for cell, d in zip(t.cells, j["cells"]):
        check((str(cell.witness), cell.status, cell.count, cell.on_axis, cell.off_axis, cell.saddle, cell.maximum,
               cell.minimum) == (d["witness"], d["status"], d["count"], d["on_axis"], d["off_axis"], d["saddle"],
                                 d["maximum"], d["minimum"]), f"{tag}: cell {cell.witness} vs {d}")
    claim = j.get("claim_only_axes")
    check((t.claim_only_axes is None) == (claim is None), f"{tag}: the q1 = q2 claim present in one only")
    if claim is not None and t.claim_only_axes is not None:
        check(t.claim_only_axes == (claim["proven"], claim["certificate"]), f"{tag}: claim")
    return t


t = compare(["--q1", "1", "--q2", "1", "--a-range", "0:5"], {"q1": 1, "q2": 1})
check(t.status == "certified" and t.claim_only_axes is not None and t.claim_only_axes[0],
      "q1 = q2: certified, the claim 'equilibria on the axes only' proven")
by_form = {c.closed_form: c for c in t.critical_values}
s2 = by_form.get("Sqrt(2)")
s12 = by_form.get("Sqrt(Add(1, Sqrt(2)))")
check(s2 is not None and s12 is not None and "1" in by_form, "q1 = q2: critical values 1, sqrt 2, sqrt(1 + sqrt 2)")
if s2 and s12:
    # exact containment: x^2 - 2 and (x^2 - 1)^2 - 2 are increasing on x > 1
    check(s2.value.lower ** 2 <= 2 <= s2.value.upper ** 2, f"sqrt 2 not in {s2.value}")
    g = lambda x: (x * x - 1) ** 2 - 2
    check(s12.value.lower > 1 and g(s12.value.lower) <= 0 <= g(s12.value.upper), f"sqrt(1 + sqrt 2) not in {s12.value}")
    check(Fraction(s2.value.rad) < Fraction(1, 10 ** 18) and Fraction(s12.value.rad) < Fraction(1, 10 ** 18),
          "20-digit balls are narrow")
    # the counts between the events: 0 up to a = 1, then 1, 5, 3
    for cell in t.cells:
        w = cell.witness
        want = 0 if w < 1 else 1 if w * w < 2 else 5 if (w * w - 1) ** 2 < 2 else 3
        check(cell.count == want and cell.status == "certified", f"q1 = q2: count {cell.count} at a = {w}, want {want}")
        # and the certified enumeration at the witness agrees
        e = foilx.equilibria(a=w, q1=1, q2=1)
        check(e.count == cell.count and e.status == "certified", f"q1 = q2: equilibria at a = {w}: {e.count}")
    # at the values themselves (Sec. 2.1 closed forms): at sqrt 2 the origin and the fold pair (0, +-1);
    # at sqrt(1 + sqrt 2) the pitchfork centre at the origin and the saddles (0, +-sqrt 2)
    av = s2.at_value
    check((av.certified, av.count, av.on_axis, av.off_axis, av.saddle, av.degenerate) == (True, 3, 1, 2, 1, 2),
          f"q1 = q2 at a = sqrt 2: {av}")
    av = s12.at_value
    check((av.certified, av.count, av.on_axis, av.off_axis, av.saddle, av.maximum, av.degenerate)
          == (True, 3, 1, 2, 2, 0, 1), f"q1 = q2 at a = sqrt(1 + sqrt 2): {av}")
    check(all(c.at_value.certified and c.at_value.count == c.at_value.saddle + c.at_value.maximum
              + c.at_value.minimum + c.at_value.degenerate for c in t.critical_values), "q1 = q2: every value counted")
    # the cell bounds are the critical values in order
    check(all(t.cells[i].upper is t.critical_values[i] for i in range(len(t.critical_values))), "cell bounds")
check(t.a_range == (0, 5), f"default a range {t.a_range}")

# the paper's (q1, q2) = (5, 1) on a narrower range with exact ends
compare(["--q1", "5", "--q2", "1", "--a-range", "3/2:2.5"], {"q1": 5, "q2": 1, "a_range": ("3/2", Fraction(5, 2))})
done("py_test_bifurcation")
