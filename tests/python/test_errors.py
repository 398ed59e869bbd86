"""Bad input raises ValueError naming the bad value (the library's message,
the one the command line prints after its option name); floats are refused
as exact inputs; the computations release the GIL and give the same results
from several threads."""
import threading
import time
from fractions import Fraction

from harness import check, cli, done

import foilx


def raises(f, *words, **kw):
    try:
        f(**kw)
    except ValueError as e:
        msg = str(e)
        check(all(w in msg for w in words) and "\n" not in msg, f"{kw}: message {msg!r} lacks {words}")
        return msg
    except Exception as e:  # noqa: BLE001 - any other type is a failure
        check(False, f"{kw}: {type(e).__name__} {e}, want ValueError")
        return None
    check(False, f"{kw}: no ValueError")
    return None


# the library's message, as the CLI prints it after "--a 0: "
m = raises(foilx.equilibria, "a = 0", "positive", a=0)
st, out, err = cli("equilibria", "--a", "0", check=False)
check(st == 2 and m is not None and m in err, f"CLI message {err!r} does not contain {m!r}")
raises(foilx.equilibria, "R", R="-1")
raises(foilx.equilibria, "q1", "q2", q1=0, q2=0)
raises(foilx.equilibria, "m", m=Fraction(-1, 3))
raises(foilx.equilibria, "q1", "'1/0'", q1="1/0")
raises(foilx.equilibria, "a", "'1.4.3'", a="1.4.3")
raises(foilx.equilibria, "a", "too large", a="1/" + "3" * 300)
raises(foilx.equilibria, "a = 1.43", "float", a=1.43)
raises(foilx.equilibria, "q2", q2=True)
raises(foilx.equilibria, "digits", digits=0)
raises(foilx.bifurcation, "a_range", "'x'", a_range=(0, "x"))
raises(foilx.bifurcation, "q1", q1="1/" + "7" * 60)
raises(foilx.bifurcation, "a_range", a_range=(0.5, 2))
raises(foilx.trajectory, "inside a contact disc", x0=2, y0=0)
raises(foilx.trajectory, "stepper", "'rk99'", "rk8pd", x0=0.5, y0=2, stepper="rk99")
raises(foilx.trajectory, "x0", "'abc'", x0="abc", y0=2)
raises(foilx.trajectory, "tmax", x0=0.5, y0=2, tmax=-1)
raises(foilx.basins, "grid", "0", n=0)
raises(foilx.basins, "10^8", n=20000)
raises(foilx.basins, "stride", n=8, stride=3)
raises(foilx.basins, "init", "'moving'", n=8, init="moving")
raises(foilx.scatter, "E -1", E=-1, n=3)
raises(foilx.scatter, "inside a contact disc", E=1, n=3, b0=(-2, 2), y0=0)
raises(foilx.scatter, "n", E=1, n=0)
# a refused input leaves nothing half-done: the next call works
check(foilx.equilibria().count == 3, "a call after errors")

# exact values come back exactly, whatever the input form
big = Fraction(10 ** 40 + 1, 3 ** 50)
check(foilx.equilibria(a=big).params.a == big, "a large exact a comes back exactly")

# the GIL is released: another Python thread runs while a basin grid computes
ticks, span = [], []


def work():
    t0 = time.monotonic()
    foilx.basins(48, stride=1, early=False, tmax=100)
    span.extend([t0, time.monotonic()])


th = threading.Thread(target=work)
th.start()
while th.is_alive():
    ticks.append(time.monotonic())
    time.sleep(0.001)
th.join()
t0, t1 = span
mid = [t for t in ticks if t0 + 0.25 * (t1 - t0) < t < t0 + 0.75 * (t1 - t0)]
check(t1 - t0 > 0.05 and len(mid) >= 5, f"only {len(mid)} ticks of the main thread in the middle of a {t1 - t0:.2f} s computation")

# threads: the same answers as one after another
want = [foilx.equilibria(a=a, q1=1, q2=q2) for a, q2 in (("3/2", 1), ("2", "1/3"), ("7/5", 2), ("5/2", 1))]
got = [None] * 4


def one(k, a, q2):
    got[k] = foilx.equilibria(a=a, q1=1, q2=q2)


ths = [threading.Thread(target=one, args=(k, a, q2)) for k, (a, q2) in enumerate((("3/2", 1), ("2", "1/3"), ("7/5", 2), ("5/2", 1)))]
for t in ths:
    t.start()
for t in ths:
    t.join()
check(got == want, "equilibria from 4 threads differ from the sequential results")
done("py_test_errors")
