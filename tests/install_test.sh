#!/usr/bin/env bash
# An installed toolkit works on its own: from a folder outside the source tree, with only
# PREFIX/bin on PATH, generate and run a shipped case, print the analytic tables and write
# the quick validation report. ctest runs it on `cmake --install build --prefix TMP`; run it
# as `tests/install_test.sh /usr` after installing the .deb.
# usage: install_test.sh PREFIX [WORK_DIR]
set -euo pipefail
prefix=$(readlink -f "$1")
work=${2:-$(mktemp -d /tmp/intusph-install-test.XXXXXX)}
rm -rf "$work"
mkdir -p "$work"
cd "$work"
unset INTUSPH_DATA INTUSPH_SHARE
export PATH="$prefix/bin:/usr/bin:/bin"
share="$prefix/share/intusph"
for tool in intusph-gen intusph-sph intusph-analytic intusph-post; do
  [ "$(command -v $tool)" = "$prefix/bin/$tool" ] || { echo "install test: $tool is not in $prefix/bin" >&2; exit 1; }
done
intusph-gen "$share/cases/hydrostatic_tank_2d/case.yaml" -o run > gen.log
intusph-sph run --steps 5 --quiet > sph.log
grep -q '"exit_reason": "step limit"' run/summary.json
grep -q '"steps": 5,' run/summary.json
# The installed AVX2 build is found beside intusph-sph and chosen where the CPU runs it.
if [ -x "$prefix/bin/intusph-sph-x86-64-v3" ] && grep -qw avx2 /proc/cpuinfo &&
   grep -qw fma /proc/cpuinfo && grep -qw bmi2 /proc/cpuinfo; then
  grep -q '"isa": "x86-64-v3"' run/summary.json
fi
# The Python API from the installed package: the .pth in PREFIX/lib/python3/dist-packages
# (a site folder of Debian's python3 when PREFIX is /usr or /usr/local) names its folder.
/usr/bin/python3 -c "import site, sys; site.addsitedir(sys.argv[1]); import intusph_post
r = intusph_post.open_run('run'); assert r.summary['steps'] == 5 and r.diagnostics.unit('time') == 's', r
assert intusph_post.__file__.startswith(sys.argv[2]), intusph_post.__file__" \
  "$prefix/lib/python3/dist-packages" "$share/python/"
intusph-analytic tables -o tables.csv 2> tables.log
grep -q '^B08ISO,' tables.csv
grep -q 'mean absolute percentage error' tables.log
intusph-post report --quick -o report > report.log
test -s report/index.html
test -s report/report.md
grep -q '| pass |' report/report.md
# A toolkit whose share/intusph was moved away: one line and exit 2, not a Python traceback.
mv "$share/python" "$share/python.moved"
status=0
intusph-post --help > moved.out 2> moved.err || status=$?
mv "$share/python.moved" "$share/python"
[ "$status" -eq 2 ] && [ "$(wc -l < moved.err)" -eq 1 ] && grep -q "intusph_post: not found" moved.err ||
  { echo "install test: intusph-post without its share/ exited $status: $(cat moved.err)" >&2; exit 1; }
echo "install test: $prefix works from $work"
rm -rf "$work"
