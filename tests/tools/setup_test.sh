#!/usr/bin/env bash
# tests/tools/setup_test.sh SOURCE_DIR BUILD_DIR: tools/setup.sh (through tools/run) on a
# machine where one system package is missing, without touching the real package database or
# rebuilding anything. PATH shims stand in for the system:
#   dpkg-query  the real answer with one package (graphviz) filtered out, exit 1 (as the real
#               one exits for a package that is not installed)
#   apt-get     records its arguments, installs nothing
#   cmake       records its arguments, builds nothing (BUILD_DIR is already built: the
#               recorded call shows that setup went on to the build step)
#   id          `id -u` answers $SHIM_UID (root or not, whoever runs the test)
# Checks: as root, apt-get is asked for exactly graphviz, the build step runs on BUILD_DIR and
# `supportbench --version` prints; not root, the missing list and the one install command are
# printed, nothing is installed or built, exit 1; nothing missing, apt-get is never called.
set -u
src=$1
build=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
fail() {
  echo "FAIL: $*" >&2
  failures=$((failures + 1))
}

# The shims.
real_dpkg_query=$(command -v dpkg-query) || {
  echo "FAIL: no dpkg-query on PATH" >&2
  exit 1
}
mkdir "$work/bin"
cat >"$work/bin/dpkg-query" <<EOF
#!/usr/bin/env bash
if [[ -z "\$SHIM_MISSING" ]]; then exec "$real_dpkg_query" "\$@"; fi
"$real_dpkg_query" "\$@" 2>/dev/null | grep -v " \$SHIM_MISSING\$"
exit 1
EOF
cat >"$work/bin/apt-get" <<EOF
#!/usr/bin/env bash
echo "\$*" >>"$work/apt.log"
EOF
cat >"$work/bin/cmake" <<EOF
#!/usr/bin/env bash
echo "\$*" >>"$work/cmake.log"
EOF
cat >"$work/bin/id" <<EOF
#!/usr/bin/env bash
if [[ "\${1-}" == "-u" ]]; then echo "\$SHIM_UID"; else exec "$(command -v id)" "\$@"; fi
EOF
chmod +x "$work/bin/"*

# Runs `tools/run --version` with the shims; leaves rc, out, err, apt.log, cmake.log in $work.
run_setup() {
  rm -f "$work/apt.log" "$work/cmake.log"
  touch "$work/apt.log" "$work/cmake.log"
  env PATH="$work/bin:$PATH" SB_BUILD_DIR="$build" "$@" timeout 60 "$src/tools/run" --version \
    >"$work/out" 2>"$work/err"
  rc=$?
}

# As root, one package missing: exactly it is installed, then the build and the command go on.
run_setup SHIM_UID=0 SHIM_MISSING=graphviz
[[ $rc -eq 0 ]] || fail "root, graphviz missing: exit $rc; stderr: $(head -c 400 "$work/err")"
expected_apt=$'update\ninstall -y --no-install-recommends graphviz'
[[ "$(cat "$work/apt.log")" == "$expected_apt" ]] ||
  fail "root: apt-get was called as [$(cat "$work/apt.log")], expected [$expected_apt]"
grep -qx -- "--build $build -j [0-9]*" "$work/cmake.log" ||
  fail "root: the build step did not run on $build (cmake calls: $(cat "$work/cmake.log"))"
grep -q "^supportbench [0-9]" "$work/out" ||
  fail "root: 'supportbench --version' did not print (stdout: $(head -c 200 "$work/out"))"

# Not root: the missing list and the one command to run, nothing installed or built, exit 1.
run_setup SHIM_UID=1000 SHIM_MISSING=graphviz
[[ $rc -eq 1 ]] || fail "not root: exit $rc, expected 1"
grep -q "missing system packages: graphviz$" "$work/err" ||
  fail "not root: the missing list is not printed (stderr: $(head -c 400 "$work/err"))"
grep -q "sudo sh -c 'apt-get update && .*apt-get install -y --no-install-recommends graphviz'" \
  "$work/err" || fail "not root: the install command is not printed"
[[ ! -s "$work/apt.log" && ! -s "$work/cmake.log" && ! -s "$work/out" ]] ||
  fail "not root: apt-get, cmake or the command ran"

# Nothing missing: apt-get is never called, the build and the command go on.
run_setup SHIM_UID=0 SHIM_MISSING=
[[ $rc -eq 0 && ! -s "$work/apt.log" ]] ||
  fail "nothing missing: exit $rc, apt-get calls [$(cat "$work/apt.log")]"
[[ -s "$work/cmake.log" ]] || fail "nothing missing: the build step did not run"

((failures == 0)) && echo "setup_test: all checks passed"
exit $((failures > 0))
