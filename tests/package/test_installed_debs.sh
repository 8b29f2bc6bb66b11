#!/usr/bin/env bash
# LabLight's .debs in DEB_DIR installed with apt on a clean Debian (scripts/ci-packages runs it in
# a chroot, as root) and used as a user would: lablight renders the demo scene headless,
# examples/embed builds against liblablight-dev and runs, python3-lablight renders, the man page
# and the bash completion are where man and bash look.
#   test_installed_debs.sh DEB_DIR
set -euo pipefail
debs=$(realpath "$1")
source=$(cd "$(dirname "$0")/../.." && pwd)
export DEBIAN_FRONTEND=noninteractive
# What an earlier run installed goes first, with what it pulled in: the system is as debootstrap left it.
apt-get purge -y -qq lablight liblablight0 liblablight-dev python3-lablight >/dev/null 2>&1 || true
apt-get autoremove --purge -y -qq >/dev/null
apt-get update -qq
apt-get install -y -qq "$debs"/*.deb >/dev/null
unset DISPLAY
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
lablight --resolution 320,240 --output lab8.png
python3 "$source/tests/support/check_png.py" lab8.png 320 240
cmake -S "$source/examples/embed" -B embed >/dev/null
cmake --build embed >/dev/null
embed/lablight_embed embed.png
python3 "$source/tests/support/check_png.py" embed.png 640 480
LABLIGHT_TEST_BACKEND=egl python3 "$source/tests/package/test_python.py" "$work"
man -w lablight
# No RUNPATH anywhere: the libraries are found in the multiarch folder.
for file in /usr/bin/lablight /usr/lib/*/liblablight-*.so.* /usr/lib/python3/dist-packages/lablight/*.so; do
  ! readelf -d "$file" | grep -qE 'RPATH|RUNPATH' || { echo "$file: has a RUNPATH" >&2; exit 1; }
done
test -f /usr/share/bash-completion/completions/lablight
echo "test_installed_debs.sh: $(ls "$debs"/*.deb | wc -l) packages installed and used"
