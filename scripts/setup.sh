#!/usr/bin/env bash
# One-command, idempotent set-up: Debian packages, .venv with pinned wheels, colcon build.
#
# The runtime only (what `make demo` and `make test` need, ~1.5 GB installed): no torch. The YOLO
# training dependencies (torch, ultralytics; ~3 GB download, 5.4 GB installed) are added only
# with HRRT_TRAIN_DEPS=1, which `make setup-train` and `make test-train` set.
#
# Two underlays are supported:
#   * default: a Python 3.11 venv (.venv) holding ROS 2 Jazzy from the ros-jazzy-* PyPI wheels;
#   * a sourced system ROS 2 Jazzy (/opt/ros/jazzy, ROS_DISTRO=jazzy): the workspace builds
#     against it and the venv (created with --system-site-packages) only adds the Python deps.
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
cd "$ROOT"
VENV=$ROOT/.venv
PY=${PYTHON:-python3.11}
ROS_WHEELS=${ROS_WHEELS:-$ROOT/third_party/ros-wheels}
STAMP=$VENV/.setup-stamp
log() { printf '\033[1;34m[setup]\033[0m %s\n' "$*"; }

# --- Debian packages: EGL/Mesa for headless MuJoCo rendering, cmake + ninja for the interfaces.
APT_PKGS="libegl1 libegl-mesa0 libgl1-mesa-dri libgbm1 cmake ninja-build g++"
missing=""
for p in $APT_PKGS; do dpkg -s "$p" >/dev/null 2>&1 || missing="$missing $p"; done
if [ -n "$missing" ]; then
  SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  log "installing Debian packages:$missing"
  $SUDO apt-get update -qq && $SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $missing
fi

# uv (pinned in the lock; pip bootstraps it) installs the pinned sets: from its cache the runtime
# takes a few seconds where pip took a minute
UV_VERSION=$(grep -E '^uv==' requirements.lock.txt | cut -d= -f3)
ensure_uv() {
  "$VENV/bin/uv" --version 2>/dev/null | grep -qF " $UV_VERSION" \
    || "$VENV/bin/pip" install -q --disable-pip-version-check "uv==$UV_VERSION"
}
uv_install() { "$VENV/bin/uv" pip install -q --python "$VENV/bin/python" "$@"; }

SYSTEM_ROS=0
if [ "${ROS_DISTRO:-}" = "jazzy" ] && [ -z "${_HRRT_VENV_UNDERLAY:-}" ] && [ -z "${HRRT_FORCE_WHEELS:-}" ] \
   && [ -d "${AMENT_PREFIX_PATH%%:*}" ]; then
  SYSTEM_ROS=1
fi

# --- Python environment (re-done only when a requirements file changed).
DOCS_REQ=$ROOT/requirements-docs.txt  # mkdocs-material: `make docs` and the docs test
want=$(cat requirements.lock.txt "$ROS_WHEELS/requirements-local.txt" "$ROS_WHEELS/SHA256SUMS" \
  $([ -f "$DOCS_REQ" ] && echo "$DOCS_REQ") | sha256sum | cut -c1-16)-$SYSTEM_ROS
if [ ! -f "$STAMP" ] || [ "$(cat "$STAMP")" != "$want" ]; then
  if [ ! -x "$VENV/bin/python" ]; then
    log "creating $VENV with $PY"
    if [ $SYSTEM_ROS = 1 ]; then "$PY" -m venv --system-site-packages "$VENV"; else "$PY" -m venv "$VENV"; fi
  fi
  if [ $SYSTEM_ROS = 1 ]; then
    log "system ROS 2 Jazzy found: installing only the non-ROS Python dependencies"
    grep -v -E '^(ros-|colcon|catkin|osrf|empy|lark|rosidl)' requirements.lock.txt > "$VENV/requirements.non-ros.txt"
    "$VENV/bin/pip" install -q -r "$VENV/requirements.non-ros.txt"
  else
    log "installing pinned runtime wheels (requirements.lock.txt: ROS 2 Jazzy, MuJoCo, OpenCV, ..."
    log "  about 400 MB to download, 1.1 GB installed; no torch)"
    ensure_uv
    # the lock is the whole closure (make lock freezes it from a working venv): exactly its pins
    uv_install --no-deps -r requirements.lock.txt
    log "installing the ROS tool wheels from $ROS_WHEELS (launch, launch_testing, ros2cli)"
    (cd "$ROS_WHEELS" && sha256sum --quiet -c SHA256SUMS)
    "$VENV/bin/pip" install -q --no-index --no-deps --find-links "$ROS_WHEELS" -r "$ROS_WHEELS/requirements-local.txt"
    # The ros-jazzy-* wheels' CMake exports name the include dirs of the machine they were built
    # on; point them at this interpreter's and numpy's (see third_party/ros-wheels/README.md).
    PYINC=$("$VENV/bin/python" -c 'import sysconfig; print(sysconfig.get_paths()["include"])')
    NPINC=$("$VENV/bin/python" -c 'import numpy; print(numpy.get_include())')
    { grep -l '/opt/python/cp311-cp311' "$VENV"/share/*/cmake/*.cmake || true; } | xargs -r sed -i \
      -e "s#/opt/python/cp311-cp311/include/python3.11#$PYINC#g" \
      -e "s#/opt/python/cp311-cp311/lib/python3.11/site-packages/numpy/_core/include#$NPINC#g"
  fi
  if [ -f "$DOCS_REQ" ]; then
    log "installing the docs tools (requirements-docs.txt: mkdocs-material, a few MB)"
    if [ $SYSTEM_ROS = 1 ]; then "$VENV/bin/pip" install -q -r "$DOCS_REQ"
    else uv_install --no-deps -r "$DOCS_REQ"; fi
  fi
  echo "$want" > "$STAMP"
fi

# --- YOLO training dependencies (requirements-train.txt: torch, ultralytics, onnx; ~3 GB download,
# 5.4 GB installed), for `make test-train` and `hrrt train-detector`. No node imports them.
# Installed only with HRRT_TRAIN_DEPS=1, and then only when a pin is missing or differs.
# pins_satisfied VENV FILE: exit 0 when every name==version line of FILE is installed in VENV.
pins_satisfied() {
  "$1/bin/python" - "$2" <<'PY'
import importlib.metadata as md, sys
bad = []
for line in open(sys.argv[1], encoding='utf-8'):
    line = line.split('#', 1)[0].strip()
    if not line:
        continue
    name, sep, version = line.partition('==')
    if not sep:
        sys.exit(f'{sys.argv[1]}: expected name==version, got {line!r}')
    try:
        have = md.version(name.strip())
    except md.PackageNotFoundError:
        have = None
    if have != version.strip():
        bad.append(f'{name.strip()} (want {version.strip()}, have {have})')
if bad:
    print(f'{len(bad)} training pin(s) not satisfied, e.g. {", ".join(bad[:3])}')
    sys.exit(1)
PY
}
TRAIN_REQ=$ROOT/requirements-train.txt
if [ "${HRRT_TRAIN_DEPS:-0}" = "0" ]; then
  : # the runtime only; `make setup-train` adds the training dependencies
elif ! why=$(pins_satisfied "$VENV" "$TRAIN_REQ"); then
  log "installing the YOLO training dependencies (requirements-train.txt: torch, ultralytics;"
  log "  ~3 GB download, 5.4 GB installed; $why)"
  ensure_uv
  uv_install --no-deps -r "$TRAIN_REQ" \
    || { log "installing requirements-train.txt failed; rerun make setup-train"; exit 1; }
  pins_satisfied "$VENV" "$TRAIN_REQ" >/dev/null \
    || { log "requirements-train.txt still not satisfied after pip install"; exit 1; }
fi

# --- colcon workspace (sources found through base-paths in ros2_ws/colcon_defaults.yaml).
log "building the colcon workspace"
# shellcheck disable=SC1091
source "$ROOT/scripts/env.sh" --underlay-only
cd "$ROOT/ros2_ws"
COLCON_DEFAULTS_FILE="$ROOT/ros2_ws/colcon_defaults.yaml" "$VENV/bin/colcon" build \
  --cmake-args -DPython3_EXECUTABLE="$VENV/bin/python" -DBUILD_TESTING=OFF -G Ninja \
  --event-handlers console_cohesion- summary+ status- >"$ROOT/ros2_ws/build.log" 2>&1 \
  || { tail -n 60 "$ROOT/ros2_ws/build.log"; exit 1; }
tail -n 3 "$ROOT/ros2_ws/build.log"
log "done. Use: source scripts/env.sh"
