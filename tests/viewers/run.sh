#!/usr/bin/env bash
# Viewer check: does an external toolchain understand a helidyn MCAP log?
#
#   tests/viewers/run.sh [--damaged-blade] [--screenshot OUT.png] LOG.mcap
#
# Creates tests/viewers/.venv (gitignored) on first use with the pinned packages of
# requirements.txt from PyPI (rerun-sdk ships the `rerun` CLI), then runs check_viewers.py:
# every message decoded from its schema record with mcap-protobuf-support, `rerun mcap
# convert` checked to give typed per-field columns and a Transform3D, the 3D scene's entities
# (with --damaged-blade: a shortened blade among them) and the Rerun blueprint's fields.
# With --screenshot, screenshot.py also takes a headless screenshot of the Rerun viewer showing
# the log with viewers/helidyn.rbl (Xvfb + Mesa's software Vulkan, installed from Debian's
# packages on first use when running as root) and checks it is not blank.
# Exits non-zero, loudly, if anything is not so.
set -euo pipefail

usage() {
    echo "usage: $0 [--damaged-blade] [--screenshot OUT.png] LOG.mcap" >&2
    exit 2
}
check_args=()
screenshot=""
while [ "$#" -gt 1 ]; do
    case "$1" in
        --damaged-blade) check_args+=("$1"); shift ;;
        --screenshot) screenshot="$2"; shift 2 ;;
        *) usage ;;
    esac
done
[ "$#" -eq 1 ] || usage
log="$1"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
venv="$here/.venv"
stamp="$venv/.requirements.sha256"
python="${PYTHON:-python3}"

wanted="$(sha256sum "$here/requirements.txt" | cut -d' ' -f1)"
if [ ! -x "$venv/bin/python" ] || [ "$(cat "$stamp" 2>/dev/null)" != "$wanted" ]; then
    echo "viewer check: creating $venv" >&2
    rm -rf "$venv"
    "$python" -m venv "$venv"
    "$venv/bin/python" -m pip install --quiet --disable-pip-version-check --no-input \
        -r "$here/requirements.txt"
    echo "$wanted" > "$stamp"
fi

# Keep rerun's config (analytics opt-out) inside the venv instead of the user's home; the
# machine has no network but the package registries, so there is nothing to send anyway.
export XDG_CONFIG_HOME="$venv/config" XDG_DATA_HOME="$venv/data" XDG_CACHE_HOME="$venv/cache"
export PATH="$venv/bin:$PATH"
if [ ! -f "$XDG_CONFIG_HOME/rerun/analytics.json" ]; then
    rerun analytics disable > /dev/null 2>&1 || true
fi

"$venv/bin/python" "$here/check_viewers.py" "${check_args[@]}" "$log"

if [ -n "$screenshot" ]; then
    # Xvfb and lavapipe (Mesa's CPU Vulkan driver, which wgpu uses for the viewer).
    lavapipe=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json
    if ! command -v Xvfb > /dev/null || [ ! -f "$lavapipe" ]; then
        if [ "$(id -u)" -ne 0 ]; then
            echo "viewer check: the screenshot needs Xvfb and mesa-vulkan-drivers:" \
                 "apt-get install xvfb mesa-vulkan-drivers libvulkan1" >&2
            exit 1
        fi
        echo "viewer check: installing xvfb mesa-vulkan-drivers libvulkan1" >&2
        apt-get update -qq
        DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
            xvfb xauth mesa-vulkan-drivers libvulkan1 > /dev/null
    fi
    "$venv/bin/python" "$here/screenshot.py" "$log" "$screenshot"
fi
