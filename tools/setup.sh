# Shared by tools/run and tools/test: install missing system packages, configure and
# build Release into build/. Sourced, not executed. Quick when nothing changed.
set -euo pipefail
SB_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
SB_BUILD="${SB_BUILD_DIR:-$SB_ROOT/build}"
# ccache hits across clones in other folders (CI clones afresh).
export CCACHE_BASEDIR="$SB_ROOT"
SB_PACKAGES=(build-essential cmake ninja-build pkg-config ccache libbullet-dev libbullet-extras-dev
  libeigen3-dev libpcl-dev libfcl-dev libccd-dev libcgal-dev libosmesa6-dev nlohmann-json3-dev
  libcli11-dev libfmt-dev libspdlog-dev libgtest-dev libbenchmark-dev libtbb-dev libpng-dev
  graphviz parallel liborocos-kdl-dev liburdfdom-dev coinor-libclp-dev pybind11-dev python3-dev
  python3-pytest python3-numpy libode-dev libompl-dev libmujoco-dev
  python3-pip python3-setuptools python3-wheel python3-pandas python3-networkx python3-matplotlib
  python3-mypy python3-nbconvert python3-ipykernel
  python3-pil python3-open3d assimp-utils liburdfdom-tools chromium)

# Packages: one dpkg query says which are missing; install only those (as root), else say how.
# dpkg-query exits 1 when any named package is unknown or not installed, even though it
# prints the rest: under `set -e -o pipefail` that would end this script silently, so its
# exit status is ignored and only its output counts.
sb_missing=()
sb_query="$(dpkg-query -W -f='${db:Status-Abbrev} ${Package}\n' "${SB_PACKAGES[@]}" 2>/dev/null || true)"
sb_installed=" $(awk '$1 == "ii" { print $2 }' <<<"$sb_query" | tr '\n' ' ') "
for p in "${SB_PACKAGES[@]}"; do
  [[ "$sb_installed" == *" $p "* ]] || sb_missing+=("$p")
done
if ((${#sb_missing[@]})); then
  sb_cmd="apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends ${sb_missing[*]}"
  if [[ $(id -u) -ne 0 ]]; then
    echo "supportbench: missing system packages: ${sb_missing[*]}" >&2
    echo "Install them as root, then re-run:" >&2
    echo "  sudo sh -c '$sb_cmd'" >&2
    exit 1
  fi
  echo "supportbench: installing ${#sb_missing[@]} missing system packages..." >&2
  sh -c "$sb_cmd" >&2
fi

# Configure once (Release, Ninja: a no-op build takes well under a second), then build
# incrementally with both cores; a build/ made by another generator is configured afresh.
# The compiler's output goes to build/build.log and is shown only when the build fails.
mkdir -p "$SB_BUILD"
SB_LOG="$SB_BUILD/build.log"
if [[ -f "$SB_BUILD/CMakeCache.txt" ]] && ! grep -q "^CMAKE_GENERATOR:INTERNAL=Ninja$" "$SB_BUILD/CMakeCache.txt"; then
  rm -rf "$SB_BUILD/CMakeCache.txt" "$SB_BUILD/CMakeFiles"
fi
if [[ ! -f "$SB_BUILD/CMakeCache.txt" ]]; then
  # SB_CMAKE_ARGS (set by `tools/test --sanitize`) adds to or overrides these settings; the
  # last -DCMAKE_BUILD_TYPE= wins, as in cmake itself.
  sb_type=Release
  for a in ${SB_CMAKE_ARGS:-}; do
    [[ "$a" == -DCMAKE_BUILD_TYPE=* ]] && sb_type="${a#-DCMAKE_BUILD_TYPE=}"
  done
  echo "supportbench: configuring ${SB_BUILD#"$SB_ROOT"/}/ ($sb_type)..." >&2
  if ! cmake -S "$SB_ROOT" -B "$SB_BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release ${SB_CMAKE_ARGS:-} >"$SB_LOG" 2>&1; then
    cat "$SB_LOG" >&2
    exit 1
  fi
fi
# A build that takes longer than 5 s says so, with ninja's [done/total] from the log every
# 30 s (a fresh machine builds for about 13 min); a no-op build prints nothing. Interrupting
# this script stops the build too, so no ninja is left running in build/.
cmake --build "$SB_BUILD" -j "$(nproc)" >"$SB_LOG" 2>&1 &
sb_build_pid=$!
trap 'pkill -TERM -P "$sb_build_pid" 2>/dev/null; kill "$sb_build_pid" 2>/dev/null; wait "$sb_build_pid" 2>/dev/null; exit 130' INT TERM
sb_waited=0
while kill -0 "$sb_build_pid" 2>/dev/null; do
  sleep 1
  sb_waited=$((sb_waited + 1))
  if ((sb_waited % 30 == 5)); then
    sb_step=$(tail -c 4096 "$SB_LOG" 2>/dev/null | grep -o '\[[0-9]*/[0-9]*\]' | tail -n 1 || true)
    echo "supportbench: building ${SB_BUILD#"$SB_ROOT"/}/ ${sb_step:+$sb_step }(${sb_waited} s; log: ${SB_LOG#"$SB_ROOT"/})" >&2
  fi
done
sb_build_status=0
wait "$sb_build_pid" || sb_build_status=$?
trap - INT TERM
if ((sb_build_status != 0)); then
  grep -E "error|Error|FAILED" -A5 "$SB_LOG" | head -60 >&2
  echo "supportbench: build failed; full log in $SB_LOG" >&2
  exit 1
fi
