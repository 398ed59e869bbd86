"""foilx.equilibria gives what the command line gives (same library, another
path through it), and the closed-form counts of q1 = q2."""
import sys
from fractions import Fraction

sys.path.insert(0, __import__("os").path.dirname(__file__))
from harness import check, cli_json, done

import foilx


def compare(args, kw, digits=15):
    """Python result for kw against 'foilx equilibria ARGS --format json --all'."""
    j = cli_json("equilibria", *args, "--format", "json", "--all", "--digits", str(digits))
    r = foilx.equilibria(**kw, digits=digits)
    tag = f"equilibria({kw})"
    check(r.status == j["status"], f"{tag}: status {r.status} vs {j['status']}")
    check(r.count == j["count"], f"{tag}: count {r.count} vs {j['count']}")
    check(r.count_certified == j["count_certified"], f"{tag}: count_certified")
    check(r.reason == j["reason"], f"{tag}: reason {r.reason!r} vs {j['reason']!r}")
    for k, v in j["parameters_exact"].items():
        check(getattr(r.params, k) == Fraction(v), f"{tag}: parameter {k} = {getattr(r.params, k)} vs {v}")
    for i, (e, c) in enumerate(zip(r.equilibria, j["equilibria"])):
        t = f"{tag} equilibrium {i}"
        check(e.x == (c["x"], c["x_radius"]), f"{t}: x {e.x} vs {c['x']} +/- {c['x_radius']}")
        check(e.y == (c["y"], c["y_radius"]), f"{t}: y {e.y} vs {c['y']} +/- {c['y_radius']}")
        check(e.U == (c["U"], c["U_radius"]), f"{t}: U {e.U} vs {c['U']}")
        check([h.mid for h in e.h] == c["hessian_eigenvalues"], f"{t}: h {e.h}")
        lam = [(re.mid, im.mid) for re, im in e.flow_eigenvalues]
        check(lam == [(ev["re"], ev["im"]) for ev in c["eigenvalues"][0::2]], f"{t}: lambda {lam}")
        check((e.potential, e.phase, e.on_axis) == (c["potential_type"], c["phase_type"], c["on_axis"]),
              f"{t}: types {e.potential} {e.phase} {e.on_axis}")
        # a ball is an interval around its midpoint
        check(e.x.lower <= Fraction(e.x.mid) <= e.x.upper and e.x.contains(e.x.mid), f"{t}: ball ends")
    check([(x.x.mid, x.y.mid, x.reason) for x in r.excluded] == [(x["x"], x["y"], x["reason"]) for x in j["excluded"]],
          f"{tag}: excluded roots")
    return r


# (2.1): three equilibria, a maximum on the axis and two saddles, certified
r = compare([], {})
check(r.status == "certified" and r.count == 3, "(2.1): certified, 3")
check([e.potential for e in r.equilibria] == ["maximum", "saddle", "saddle"], "(2.1): types")
check(r.equilibria[1].x == r.equilibria[2].x and r.equilibria[1].y.mid == "-" + r.equilibria[2].y.mid,
      "(2.1): the off-axis pair is mirror-symmetric")
# the same as explicit exact inputs of every kind
for kw in ({"a": 2, "q1": 5, "q2": 1}, {"a": "2", "q1": "5", "q2": "1"},
           {"a": Fraction(2), "q1": Fraction(10, 2), "q2": "1/1", "R": 1, "rho": "1.0", "m": "1e0"}):
    s = foilx.equilibria(**kw)
    check(s.equilibria == r.equilibria and s.params == r.params, f"(2.1) as {kw}")
# another precision, another exact input form: 1.43 is 143/100 exactly
compare(["--a", "1.43", "--q2", "2/7"], {"a": "1.43", "q2": Fraction(2, 7)}, digits=30)
check(foilx.equilibria(a="1.43").params.a == Fraction(143, 100), "a = '1.43' is 143/100")

# q1 = q2 (R = 1): 0 for a <= 1, 1 on (1, sqrt 2), 5 on (sqrt 2, sqrt(1 + sqrt 2)), 3 beyond
for a, n in (("1/2", 0), ("1", 0), ("5/4", 1), ("3/2", 5), ("8/5", 3), ("3", 3)):
    e = compare(["--a", a, "--q1", "1", "--q2", "1"], {"a": a, "q1": 1, "q2": 1})
    check(e.status == "certified" and e.count == n, f"q1 = q2, a = {a}: count {e.count} ({e.status}), want {n}")
    # every equilibrium on x = 0 or y = 0 (the settled question of section 2.1)
    for q in e.equilibria:
        check(q.on_axis or q.x.mid == "0", f"q1 = q2, a = {a}: an equilibrium off both axes: {q}")
done("py_test_equilibria")
