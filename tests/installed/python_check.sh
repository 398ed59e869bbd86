#!/bin/sh
# The Python package from a fresh install: 'cmake --install' into a scratch
# prefix, then the worked example of notes/python.md is run from there (only
# PYTHONPATH set, outside the build tree) and its output compared with the
# output printed below it in the notes; the package and libfoilx must be the
# installed ones.
#   sh tests/installed/python_check.sh BUILD SOURCE PYTHON
set -eu
build=$1; src=$2; py=$3
prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT
cmake --install "$build" --prefix "$prefix" >/dev/null
site=$prefix/$("$py" -c 'import sys; print("lib/python%d.%d/site-packages" % sys.version_info[:2])')
ls "$site"/foilx/_foilx*.so "$site"/foilx/__init__.py >/dev/null \
    || { echo "installed_python: the package is not in $site"; exit 1; }
notes=$src/notes/python.md
awk '/<!-- example -->/ {f = 1; next} f && /^```python/ {c = 1; next} c && /^```/ {exit} c' "$notes" > "$prefix/example.py"
awk '/<!-- example -->/ {f = 1} f && /^```text/ {c = 1; next} c && /^```/ {exit} c' "$notes" > "$prefix/expected.txt"
[ -s "$prefix/example.py" ] && [ -s "$prefix/expected.txt" ] \
    || { echo "installed_python: no example (or no output) in $notes"; exit 1; }
cat > "$prefix/where.py" <<'PYEOF'
import sys, foilx
prefix = sys.argv[1]
build = sys.argv[2]
libs = [l.split()[-1] for l in open("/proc/self/maps") if "libfoilx" in l or "_foilx" in l]
assert foilx.__file__.startswith(prefix), "foilx imported from " + foilx.__file__
# the extension, and libfoilx unless the extension holds the core itself (static)
assert any("_foilx" in l for l in libs), "no extension mapped"
assert all(l.startswith(prefix) and not l.startswith(build) for l in libs), "loaded: %s" % set(libs)
print("installed_python: foilx", foilx.__version__, "from", foilx.__file__[len(prefix):])
PYEOF
cd "$prefix"
env -u LD_LIBRARY_PATH PYTHONPATH="$site" PYTHONDONTWRITEBYTECODE=1 "$py" where.py "$prefix" "$(cd "$build" && pwd)"
env -u LD_LIBRARY_PATH PYTHONPATH="$site" PYTHONDONTWRITEBYTECODE=1 "$py" example.py > got.txt
if ! diff -u expected.txt got.txt; then
    echo "installed_python: the example's output differs from notes/python.md"
    exit 1
fi
echo "installed_python: PASS"
