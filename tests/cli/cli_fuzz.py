#!/usr/bin/env python3
"""Seeded command-line fuzzer of foilx (issue 9, "Keep it fixed").

Builds random command lines (at most 200 characters) from each command's own
--help: options with valid, malformed, huge, escaped and path values, stray
arguments, repeated options. Runs each in a fresh directory and flags:
  crash      killed by a signal, or a sanitizer report on stderr
  exit       an exit status outside the rule 0 / 1 / 2
  message    exit 2 without exactly one line on stderr
  stdout     output on stdout after an error (exit 2)
  leftover   files left by a failed run (exit 2: any; otherwise temporaries)
  hang       no exit within the time limit and nothing said on stderr
Usage: cli_fuzz.py FOILX [N]; N defaults to 120 x FOILX_TEST_MULTIPLIER;
the seed is FOILX_FUZZ_SEED (default 1). Exit 1 lists each defect as a
reproducible shell line."""
import os, random, re, shlex, shutil, signal, subprocess, sys, tempfile, time

foilx = os.path.abspath(sys.argv[1])
mult = max(1, int(os.environ.get("FOILX_TEST_MULTIPLIER", "1") or 1))
n_runs = int(sys.argv[2]) if len(sys.argv) > 2 else 120 * mult
seed = int(os.environ.get("FOILX_FUZZ_SEED", "1"))
time_limit = float(os.environ.get("FOILX_FUZZ_TIMEOUT", "60"))
rng = random.Random(seed)

def run(args, cwd, timeout):
    p = subprocess.Popen([foilx] + args, cwd=cwd, stdin=subprocess.DEVNULL,
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, start_new_session=True)
    try:
        out, err = p.communicate(timeout=timeout)
        return p.returncode, out, err, False
    except subprocess.TimeoutExpired:
        os.killpg(p.pid, signal.SIGKILL)
        out, err = p.communicate()
        return None, out, err, True

top = subprocess.run([foilx, "--help"], capture_output=True, text=True).stdout
commands = re.findall(r"^  ([a-z]+)\s{2,}", top, re.M)
options = {}
for c in commands:
    h = subprocess.run([foilx, c, "--help"], capture_output=True, text=True).stdout
    opts = []
    for name, meta in re.findall(r"^  --([a-z0-9-]+)(?: ([A-Z][A-Z0-9_:.,\[\]-]*))?", h, re.M):
        if name != "help":
            opts.append((name, bool(meta)))
    options[c] = opts
if not commands:
    print("cli_fuzz: could not read the command list from foilx --help")
    sys.exit(1)

good = ["2", "1", "5", "-1", "0.5", "3/2", "1.43", "143/100", "2.5e-3", "0", "10", "1:3", "0.5:2",
        "text", "json", "csv", "latex", "png", "svg", "x", "a", "q2", "fall", "1,2", "4"]
bad = ["", " 2", "2 ", "0x10", "nan", "inf", "-inf", "1/0", "1e-400", "1e400", "1e10001", "--",
       "2\n", "a\tb", "\x01", "é", "\xff", "1..2", "1:2:3", ":", "-0", "1e", "e1", "+-1",
       "9" * 150, "1/" + "3" * 120, "0." + "0" * 100 + "1", "2," * 30, "-5", "-1/3", "1e-9",
       "99999999999999999999", "100000", "1e6"]
paths = ["out.csv", "out.json", "o.png", "o.svg", "o.pdf", "d/x.csv", "", ".",
         "nodir/f.csv", "x" * 120 + ".csv", "same.png", "-"]

valid_only = False

def value(meta_name):
    r = rng.random() * (0.7 if valid_only else 1.0)
    if "out" in meta_name or "grid" in meta_name or meta_name in ("csv", "json", "figure", "batch"):
        return rng.choice(paths)
    if r < 0.7:
        return rng.choice(good)
    if r < 0.9:
        return rng.choice(bad)
    v = list(rng.choice(good))
    for _ in range(rng.randint(1, 3)):
        pos = rng.randint(0, len(v))
        v.insert(pos, rng.choice("0123456789.-+/e:, x"))
    return "".join(v)

def command_line():
    global valid_only
    valid_only = rng.random() < 0.5   # half the lines use plausible values only
    c = rng.choice(commands)
    args = [c]
    opts = options[c]
    for _ in range(rng.randint(0, 4)):
        r = rng.random()
        if r < 0.95 and opts:
            name, takes = rng.choice(opts)
            if takes:
                v = value(name)
                if rng.random() < 0.2:
                    args.append("--%s=%s" % (name, v))
                else:
                    args += ["--" + name, v]
            else:
                args.append("--" + name)
        elif r < 0.975 and not valid_only:
            args.append(rng.choice(["--nonsense", "-x", "stray", "--", "--a"]))
        elif not valid_only:
            args.append(rng.choice(bad))
    # keep the work small: cheap grids unless the fuzzer chose a size itself
    if c in ("basins", "scatter", "surface", "streamlines", "hill", "portrait") and "--n" not in args \
            and any(o == "n" for o, _ in opts):
        args += ["--n", rng.choice(["4", "6", "8"])]
    # the options a command cannot run without, in plausible lines
    if valid_only:
        names = {o for o, _ in opts}
        for need, v in (("out", rng.choice(["o.png", "o.svg", "o.csv"])), ("xc", "2.5"), ("yc", "0.5"),
                        ("x", "0"), ("y", "3"), ("a", "1:3") if c in ("diagram", "continue") else ("", "")):
            if need in names and "--" + need not in args and not any(a.startswith("--%s=" % need) for a in args):
                if need != "out" or c not in ("equilibria", "eval", "system", "bifurcation", "audit", "dipole"):
                    args += ["--" + need, v]
    if c == "reproduce" and "--only" not in args:
        args += ["--only", "equilibria"]
    line = " ".join(shlex.quote(a) for a in args)
    if len(line) > 200:
        return command_line()
    return args

defects = []
counts = {}
start = time.time()
for i in range(n_runs):
    args = command_line()
    d = tempfile.mkdtemp(prefix="foilx-fuzz-")
    os.mkdir(os.path.join(d, "d"))
    rc, out, err, timed_out = run(args, d, time_limit)
    line = "foilx " + " ".join(shlex.quote(a) for a in args)
    errs = err.decode("utf-8", "replace")
    left = sorted(f for f in os.listdir(d) if f != "d") + sorted("d/" + f for f in os.listdir(os.path.join(d, "d")))
    def flag(kind, why):
        defects.append((kind, line, why))
    if timed_out:
        if not errs.strip():
            flag("hang", "no exit within %g s and nothing on stderr" % time_limit)
    elif rc < 0:
        flag("crash", "killed by signal %d" % -rc)
    elif "Sanitizer" in errs or "runtime error:" in errs:
        flag("crash", "sanitizer report: " + errs.strip().splitlines()[0][:160])
    elif rc not in (0, 1, 2):
        flag("exit", "exit status %d" % rc)
    else:
        if rc == 2:
            nl = errs.count("\n")
            if nl != 1 or not errs.strip():
                flag("message", "exit 2 with %d lines on stderr: %r" % (nl, errs[:200]))
            if out:
                flag("stdout", "exit 2 with %d bytes on stdout" % len(out))
            if left:
                flag("leftover", "exit 2 left %s" % ", ".join(left[:5]))
        tmp = [f for f in left if ".tmp" in f or os.path.basename(f).startswith(".foilx")]
        if tmp:
            flag("leftover", "temporary files left: %s" % ", ".join(tmp[:5]))
    counts[rc if not timed_out else "timeout"] = counts.get(rc if not timed_out else "timeout", 0) + 1
    shutil.rmtree(d, ignore_errors=True)

elapsed = time.time() - start
summary = ", ".join("%s: %d" % (k, v) for k, v in sorted(counts.items(), key=lambda kv: str(kv[0])))
print("cli_fuzz: %d invocations (seed %d) in %.1f s; exit statuses %s" % (n_runs, seed, elapsed, summary))
if defects:
    kinds = {}
    for k, _, _ in defects:
        kinds[k] = kinds.get(k, 0) + 1
    print("cli_fuzz: %d defects (%s)" % (len(defects), ", ".join("%s %d" % kv for kv in sorted(kinds.items()))))
    seen = set()
    for k, l, why in defects:
        if (k, l) in seen:
            continue
        seen.add((k, l))
        print("  [%s] %s\n      %s" % (k, l, why))
    sys.exit(1)
print("cli_fuzz: PASS, 0 defects")
