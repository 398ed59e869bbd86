#!/bin/sh
# A printed ball is a ball (issue 9): every "midpoint +/- radius" the command line prints
# encloses the true value, the rounding of the printed midpoint included. For the commands
# that print balls (equilibria in text, JSON, CSV and LaTeX, eval in text and JSON, dipole in
# text and JSON, bifurcation) and several parameter sets, random rationals from a fixed seed
# among them, each interval printed at the default digits must contain the interval printed
# at high digits (which contains the true value); bifurcation (fixed digits) is checked
# against its roots refined exactly from the JSON's isolating intervals. Decimals are read
# exactly (python3 fractions). The printed boxes of distinct equilibria must be disjoint.
set -u
foilx=$1
if ! command -v python3 > /dev/null 2>&1; then
    echo "cli_enclosures: FAIL (python3 not found; tools/foilx-dev installs it)"
    exit 1
fi
python3 - "$foilx" <<'EOF'
import json, random, re, subprocess, sys
from fractions import Fraction as F

foilx = sys.argv[1]
fails = 0
checked = 0
per = {}
NUM = r'(-?[0-9]+(?:\.[0-9]*)?(?:e[-+]?[0-9]+)?)'
BALL = re.compile(NUM + r' \+/- ([0-9.]+e[-+][0-9]+|inf)')

def dec(s):
    return None if s == 'inf' else F(s)

def run(args):
    p = subprocess.run([foilx] + args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True)
    if p.returncode not in (0, 1):
        raise RuntimeError('exit %d: %s' % (p.returncode, p.stderr.strip()))
    return p.stdout

def fail(msg):
    global fails
    fails += 1
    if fails <= 40:
        print('FAIL: ' + msg, file=sys.stderr)

def contains(lo_ball, hi_ball):
    """[m - r, m + r] of lo_ball contains the whole of hi_ball (an exact rational interval);
    a point (r = 0, an exact value such as x = 0 on the axis) must lie in hi_ball."""
    (m, r), (a, b) = lo_ball, hi_ball
    if r is None:
        return True
    if b is None:
        return False
    if r == 0:
        return a - b <= m <= a + b
    return m - r <= a - b and a + b <= m + r

def compare(what, low, high):
    """low, high: lists of (label, midpoint string, radius string), paired in order."""
    global checked
    if len(low) != len(high) or not low:
        fail('%s: %d balls at low digits, %d at high digits' % (what, len(low), len(high)))
        return
    for (ln, lm, lr), (hn, hm, hr) in zip(low, high):
        checked += 1
        per[what.split()[0]] = per.get(what.split()[0], 0) + 1
        if ln != hn:
            fail('%s: labels differ: %s vs %s' % (what, ln, hn))
        elif not contains((dec(lm), dec(lr)), (dec(hm), dec(hr))):
            fail('%s: %s = %s +/- %s does not contain %s +/- %s' % (what, ln, lm, lr, hm, hr))

def text_balls(out):
    return [('#%d' % i, m, r) for i, (m, r) in enumerate(BALL.findall(out))]

def json_balls(obj, prefix=''):
    res = []
    if isinstance(obj, dict):
        for k, v in obj.items():
            if isinstance(v, str) and k + '_radius' in obj:
                res.append((prefix + k, v, obj[k + '_radius']))
            elif isinstance(v, (dict, list)):
                res += json_balls(v, prefix + k + '.')
    elif isinstance(obj, list):
        for i, v in enumerate(obj):
            res += json_balls(v, prefix + str(i) + '.')
    return res

def csv_balls(out):
    lines = out.strip().split('\n')
    head = lines[0].split(',')
    res = []
    for i, line in enumerate(lines[1:]):
        row = dict(zip(head, line.split(',')))
        if row.get('kind') == 'equilibrium':
            for k in ('x', 'y'):
                res.append(('%d.%s' % (i, k), row[k], row[k + '_radius']))
    return res

def latex_nums(out):
    """x_c and y_c of each row of the LaTeX table, as exact rationals."""
    res = []
    for line in out.split('\n'):
        if line.startswith('$') and ' & ' in line and 'x_c' not in line:
            cells = line.split(' & ')[:2]
            for c in cells:
                c = c.strip('$ ')
                m = re.match(NUM + r'(?: \\times 10\^\{(-?[0-9]+)\})?$', c)
                if not m:
                    fail('latex cell %r not a number' % c)
                    continue
                v = F(m.group(1)) * (F(10) ** int(m.group(2)) if m.group(2) else 1)
                res.append(v)
    return res

def rat(rng, lo, hi, den=7):
    """a random rational in [lo, hi] with a small denominator"""
    q = rng.randint(1, den)
    return F(rng.randint(int(lo * q), int(hi * q)), q)

def fs(x):
    return str(x.numerator) if x.denominator == 1 else '%d/%d' % (x.numerator, x.denominator)

rng = random.Random(20240909)

# ---- equilibria: text, JSON, CSV, LaTeX
eq_sets = [['--a', '2', '--q1', '5', '--q2', '1'], ['--a', '2', '--q1', '1', '--q2', '1'],
           ['--a', '1.4242', '--q1', '1', '--q2', '1'], ['--a', '2', '--q1', '1', '--q2', '-1']]
for _ in range(6):
    a = rat(rng, 1.1, 4)
    q1 = rat(rng, -4, 4)
    q2 = rat(rng, -4, 4)
    if q1 == 0 and q2 == 0:
        q2 = F(1)
    eq_sets.append(['--a', fs(a), '--q1', fs(q1), '--q2', fs(q2), '--R', fs(rat(rng, 0.5, 1))])
for ps in eq_sets:
    for digits in ([], ['--digits', '40']):
        base = ['equilibria'] + ps + digits
        hi = ['equilibria'] + ps + ['--digits', '80']
        what = ' '.join(base)
        try:
            rl, th = text_balls(run(base)), text_balls(run(hi))
            compare(what + ' (text)', rl, th)
            jl, jh = json.loads(run(base + ['--format', 'json'])), json.loads(run(hi + ['--format', 'json']))
            if jl['count'] > 0:
                compare(what + ' --format json', json_balls(jl), json_balls(jh))
                # the printed boxes of distinct equilibria are disjoint
                boxes = [[(dec(e[k]), dec(e[k + '_radius'])) for k in ('x', 'y')] for e in jl['equilibria']]
                for i in range(len(boxes)):
                    for j in range(i):
                        if all(r1 is None or r2 is None or abs(m1 - m2) <= r1 + r2
                               for (m1, r1), (m2, r2) in zip(boxes[i], boxes[j])):
                            fail('%s: the printed boxes of equilibria %d and %d meet' % (what, j + 1, i + 1))
                compare(what + ' --format csv', csv_balls(run(base + ['--format', 'csv'])),
                        csv_balls(run(hi + ['--format', 'csv'])))
                # LaTeX prints the midpoints only: they are the text's, so the text's radii cover them
                tl = latex_nums(run(base + ['--format', 'latex']))
                if len(tl) != len(th) or len(tl) != len(rl):
                    fail('%s --format latex: %d numbers, %d balls' % (what, len(tl), len(th)))
                else:
                    for v, (n, lm, lr), (_, hm, hr) in zip(tl, rl, th):
                        checked += 1
                        if v != dec(lm) or not contains((v, dec(lr)), (dec(hm), dec(hr))):
                            fail('%s --format latex: %s printed (text radius %s) does not cover %s +/- %s'
                                 % (what, v, lr, hm, hr))
        except Exception as e:
            fail('%s: %s' % (what, e))

# ---- eval: text and JSON, at the issue's point and random points outside the discs
ev_sets = [['--x', '0', '--y', '3'], ['--x', '4', '--y', '0'], ['--x', '1/3', '--y', '2', '--a', '3/2']]
while len(ev_sets) < 10:
    a, R = rat(rng, 1.1, 3), rat(rng, 0.5, 1)
    x, y = rat(rng, -5, 5, 9), rat(rng, -5, 5, 9)
    if (x - a) ** 2 + y ** 2 <= R * R or (x + a) ** 2 + y ** 2 <= R * R:
        continue
    ev_sets.append(['--x', fs(x), '--y', fs(y), '--a', fs(a), '--R', fs(R),
                    '--q1', fs(rat(rng, -3, 3)), '--q2', fs(rat(rng, -3, 3))])
for ps in ev_sets:
    for digits in ([], ['--digits', '5'], ['--digits', '30']):
        base = ['eval'] + ps + digits
        hi = ['eval'] + ps + ['--digits', '80']
        what = ' '.join(base)
        try:
            compare(what, text_balls(run(base)), text_balls(run(hi)))
            compare(what + ' --format json', json_balls(json.loads(run(base + ['--format', 'json']))),
                    json_balls(json.loads(run(hi + ['--format', 'json']))))
        except Exception as e:
            fail('%s: %s' % (what, e))

# ---- dipole: text and JSON
dp_sets = [['--M', '1', '--k', '1'], ['--M', '1', '--k', '1/10'], ['--M', '3', '--k', '5/2', '--rho', '2']]
for _ in range(4):
    dp_sets.append(['--M', fs(rat(rng, 0.2, 4)), '--k', fs(rat(rng, 0.1, 5)), '--R', fs(rat(rng, 0.5, 2))])
for ps in dp_sets:
    for digits in ([], ['--digits', '6']):
        base = ['dipole'] + ps + digits
        hi = ['dipole'] + ps + ['--digits', '60']
        what = ' '.join(base)
        try:
            lo_o, hi_o = run(base), run(hi)
            if 'certified balls' in lo_o:
                compare(what, text_balls(lo_o), text_balls(hi_o))
                compare(what + ' --format json', json_balls(json.loads(run(base + ['--format', 'json']))),
                        json_balls(json.loads(run(hi + ['--format', 'json']))))
        except Exception as e:
            fail('%s: %s' % (what, e))

# ---- bifurcation: the ball of each critical value against its root, refined exactly
def poly_eval(pol, a):
    return eval(pol.replace('^', '**'), {'__builtins__': {}}, {'a': a})

def refine(pol, lo, hi, width):
    if lo == hi:
        return lo, hi
    slo = poly_eval(pol, lo)
    if slo == 0:
        return lo, lo
    if poly_eval(pol, hi) == 0:
        return hi, hi
    while hi - lo > width:
        mid = (lo + hi) / 2
        sm = poly_eval(pol, mid)
        if sm == 0:
            return mid, mid
        if (sm > 0) == (slo > 0):
            lo, slo = mid, sm
        else:
            hi = mid
    return lo, hi

bif_sets = [['--q1', '5', '--q2', '1'], ['--q1', '1', '--q2', '1'], ['--q1', '3', '--q2', '-2', '--R', '1/2']]
for ps in bif_sets:
    cmd = ['bifurcation'] + ps
    what = ' '.join(cmd)
    try:
        # --all: the text lists every critical value (by default only those where the count changes)
        balls = re.findall(r'the only root of (\S+) in the ball ' + NUM + r' \+/- (\S+) ', run(cmd + ['--all']))
        crit = json.loads(run(cmd + ['--format', 'json']))['critical_values']
        if len(balls) != len(crit) or not crit:
            fail('%s: %d balls, %d critical values' % (what, len(balls), len(crit)))
            continue
        for (pol, m, r), c in zip(balls, crit):
            checked += 1
            per['bifurcation'] = per.get('bifurcation', 0) + 1
            lo, hi = refine(c['polynomial'], F(c['interval'][0]), F(c['interval'][1]), F(1, 10 ** 40))
            if not contains((dec(m), dec(r)), ((lo + hi) / 2, (hi - lo) / 2)):
                fail('%s: %s: %s +/- %s does not contain the root in [%s, %s]'
                     % (what, c['name'], m, r, float(lo), float(hi)))
    except Exception as e:
        fail('%s: %s' % (what, e))

print('cli_enclosures: %d printed balls checked (%s), %d failures'
      % (checked, ', '.join('%s %d' % kv for kv in sorted(per.items())), fails))
for cmd in ('equilibria', 'eval', 'dipole', 'bifurcation'):
    if per.get(cmd, 0) == 0:
        fail('no ball of %s was checked' % cmd)
print('cli_enclosures: ' + ('PASS' if fails == 0 else 'FAIL'))
sys.exit(1 if fails else 0)
EOF
