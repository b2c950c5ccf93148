#!/usr/bin/env bash
# Regenerates the README's pictures in docs/ from real runs:
#   docs/apartment.png         the Apartment (walls, furniture, doors, rooms, friction zones)
#   docs/kidnap_survival.png   Kaplan-Meier recovery curves of the README's 50-kidnap table
#   docs/kidnap_survival.svg   the same as SVG (font embedded)
#   docs/twin_rooms_replay.png a replay frame of the twin rooms: two clusters, one per room
#   docs/report.png            the top of the report page of the 50-kidnap run
# Needs a release build and Debian's chromium (for the two page screenshots).
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release -q
bin=target/release/locbench
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
browser=${LOCBENCH_CHROMIUM:-$(command -v chromium || command -v chromium-headless-shell || true)}
[ -n "$browser" ] || { echo "no chromium on PATH (apt-get install chromium)" >&2; exit 1; }
shot() { # url out.png
  "$browser" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
    --disable-background-networking --disable-component-update --disable-sync \
    --force-device-scale-factor=1 --hide-scrollbars --user-data-dir="$work/profile" \
    --virtual-time-budget=8000 --window-size=1280,900 --screenshot="$2" "$1" 2>/dev/null
}

cargo run --release -q -p world --example render_apartment -- docs/apartment.png

"$bin" suite --only kidnapped --trials 50 --replay none --png --quiet --out "$work/kidnap"
cp "$work/kidnap/plots/survival_kidnapped.png" docs/kidnap_survival.png
cp "$work/kidnap/plots/survival_kidnapped.svg" docs/kidnap_survival.svg
shot "file://$work/kidnap/index.html" docs/report.png

"$bin" suite --only twin_rooms --trials 1 --replay all --quiet --out "$work/twin"
page=$(ls "$work"/twin/runs/twin_rooms/0/replay.html)
# Early in the run: the grid keeps a cluster in each twin room; AMCL has collapsed into one.
shot "file://$page#t=1.5&show=grid,amcl" docs/twin_rooms_replay.png
ls -l docs/*.png docs/*.svg
