#!/usr/bin/env bash
# Installs everything a fresh Debian 12 machine lacks to build, test and run
# hyperspring: the Debian packages, a virtual environment in .venv with the
# pinned Python tooling, and the hyperspring Python package itself (built by
# scikit-build-core, incrementally, in build/py-*). Idempotent: a second run
# only rebuilds what changed.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
# ccache (when installed) shares compilations between this checkout's builds and other
# clones of the project on the machine: paths are taken relative to the checkout.
export CCACHE_BASEDIR="$root"

debs=(build-essential cmake ninja-build pkg-config libeigen3-dev libbox2d-dev libompl-dev
      libgtest-dev libgmock-dev libbenchmark-dev libyaml-cpp-dev ccache)
missing=()
for p in "${debs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "[setup] installing Debian packages: ${missing[*]}"
  sudo_cmd=""
  [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# Runs a command, hiding pip's harmless warnings about this machine's missing
# local index folders, and returns the command's own exit status.
quiet() {
  set +e
  "$@" 2>&1 | grep -v "is neither a file nor a directory"
  local status=${PIPESTATUS[0]}
  set -e
  return "$status"
}

python_bin="${PYTHON:-python3}"
if [ ! -x .venv/bin/python ]; then
  echo "[setup] creating .venv"
  "$python_bin" -m venv .venv
fi
stamp=.venv/.hyperspring-requirements
want="$(sha256sum requirements-dev.txt | cut -d' ' -f1)"
if [ "$(cat "$stamp" 2>/dev/null || true)" != "$want" ]; then
  echo "[setup] installing Python packages (requirements-dev.txt)"
  quiet .venv/bin/python -m pip install -q --upgrade pip
  quiet .venv/bin/python -m pip install -q -r requirements-dev.txt
  .venv/bin/python -c "import pybind11, scikit_build_core, numpy, scipy, pytest, hypothesis, matplotlib, yaml, PIL, pybind11_stubgen, dask, distributed, pyarrow, pandas, mcap, mcap_ros2, mypy, build, atheris, optuna, sqlalchemy, rclpy, nav_msgs.msg, sensor_msgs.msg, geometry_msgs.msg, visualization_msgs.msg, diagnostic_msgs.msg, rosgraph_msgs.msg, auditwheel, elftools"
  echo "$want" > "$stamp"
fi

echo "[setup] building and installing the hyperspring Python package"
quiet .venv/bin/python -m pip install -q --no-build-isolation --no-deps .
# tf2_msgs (the ROS 2 nodes' live /tf) has no wheel: built once with the rosidl generator wheels into
# .venv (about 30 s; skipped when installed). Without it the nodes run, with no /tf (docs/ros.md).
if ! nice .venv/bin/python -m hyperspring.ros.tf2_build --build build/tf2_msgs; then
  echo "[setup] warning: tf2_msgs could not be built (build/tf2_msgs/build.log): the ROS 2 nodes publish no /tf"
fi
.venv/bin/python -c "import hyperspring, sys; print('[setup] hyperspring', hyperspring.__version__, 'ready in', sys.prefix)"
