#!/usr/bin/env bash
# Builds the rendered documentation and takes a screenshot of one page with
# headless Chromium (Debian's `chromium` package), to check the formulas as a
# reader sees them: rates with their dot over the θ, matrices in brackets.
#
#   scripts/screenshot-docs.sh [TYPE] [ZOOM]
#
# TYPE is a sequence type (default Body321), ZOOM the device scale factor
# (default 1; 2 to read the accents). Writes target/docs-screenshot/TYPE.png.
set -euo pipefail
cd "$(dirname "$0")/.."
page=${1:-Body321}
zoom=${2:-1}
browser=$(command -v chromium || true)
if [ -z "$browser" ]; then
  echo "needs Chromium: apt-get install chromium" >&2
  exit 2
fi
cargo doc -p kinematics --no-deps
out=target/docs-screenshot
mkdir -p "$out"
profile=$(mktemp -d)
trap 'rm -rf "$profile"' EXIT
"$browser" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
  --disable-background-networking --disable-component-update --disable-sync \
  --user-data-dir="$profile" --window-size=1200,3000 --force-device-scale-factor="$zoom" \
  --screenshot="$out/$page.png" \
  "file://$PWD/target/doc/kinematics/sequences/struct.$page.html" 2>/dev/null
echo "$out/$page.png"
