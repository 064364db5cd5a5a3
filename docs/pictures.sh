#!/bin/sh
# Regenerates the pictures under docs/pictures/ that README shows (run from the
# repository root): `sh docs/pictures.sh`.
set -e
bbfm=${BBFM:-target/release/bbfm}
[ -x "$bbfm" ] || cargo build --release
out=docs/pictures
mkdir -p "$out"
"$bbfm" plot rules/bbfm.bbfm d_f omega --set d_f=0.9 --out "$out" --format png
"$bbfm" surface rules/bbfm.bbfm --x d_f --y alpha --output omega \
  --set d_l=4 --set d_r=4 --set rho=5 --set e_d=0 --grid 81 --out "$out/surface-omega.png"
"$bbfm" eval rules/bbfm.bbfm --set d_l=4 --set d_f=0.6 --set d_r=1.2 --set alpha=0.3 \
  --set rho=5 --set e_d=-0.1 --plot "$out/fusion.png"
"$bbfm" eval rules/bbfm.bbfm --fusion cdb --set d_l=4 --set d_f=0.6 --set d_r=1.2 \
  --set alpha=0.3 --set rho=5 --set e_d=-0.1 --plot "$out/fusion-cdb.png"
sed 's/^     6: N N M -  => M No/     6: N N M -  => M Po/' rules/bbfm.bbfm > target/bbfm-edited.bbfm
"$bbfm" diff rules/bbfm.bbfm target/bbfm-edited.bbfm --grid 7 --plot "$out/diff-omega.png" || true
"$bbfm" sim scenarios/scenario3.toml --controller rules/bbfm.bbfm --out target/pictures-sim > /dev/null
cp target/pictures-sim/scenario3-paths.png "$out/sim-paths.png"
cp target/pictures-sim/scenario3-seed1-velocities.png "$out/sim-velocities.png"
"$bbfm" compare scenarios/scenario3.toml --out target/pictures-compare > /dev/null
cp target/pictures-compare/scenario3-compare.png "$out/compare.png"
