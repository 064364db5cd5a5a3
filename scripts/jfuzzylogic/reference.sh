#!/usr/bin/env bash
# Regenerates jFuzzyLogic's own numbers for bbfm's FCL fixtures
# (tests/data/fcl/jfuzzylogic/reference/*.fcl -> *.fld next to each), which
# tests/integration/jfuzzylogic.rs checks `--profile jfuzzylogic` against.
#
#   scripts/jfuzzylogic/reference.sh [JFUZZYLOGIC_CHECKOUT]
#
# It builds jFuzzyLogic from its public source (pcingola/jFuzzyLogic on
# GitHub: a checkout given as the argument or in $JFUZZYLOGIC_SRC, else a
# shallow clone) with the JDK (Debian: openjdk-17-jdk-headless), compiles
# the driver beside this script (Evaluate.java, bbfm's own) and evaluates
# each fixture on its grid of inputs, rows in order. Nothing of jFuzzyLogic
# is copied into the repository. Where Java or the source is missing it
# says SKIPPED and changes nothing.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
fixtures="$root/tests/data/fcl/jfuzzylogic/reference"
skip() {
  echo "*** SKIPPED: jFuzzyLogic reference data not regenerated: $1 ***" >&2
  exit 0
}
command -v javac >/dev/null && command -v java >/dev/null \
  || skip "no JDK (apt-get install openjdk-17-jdk-headless)"
work="${BBFM_JFUZZYLOGIC_WORK:-${TMPDIR:-/tmp}/bbfm-jfuzzylogic}"
mkdir -p "$work"
src="${1:-${JFUZZYLOGIC_SRC:-}}"
if [ -z "$src" ]; then
  src="$work/jFuzzyLogic"
  if [ ! -d "$src/src/net" ]; then
    git clone --quiet --depth 1 https://github.com/pcingola/jFuzzyLogic "$src" 2>/dev/null \
      || skip "cannot fetch jFuzzyLogic's source (give a checkout as the argument)"
  fi
fi
[ -d "$src/src/net/sourceforge/jFuzzyLogic" ] || skip "$src is no jFuzzyLogic checkout"
# jFuzzyLogic's ANTLR 3 runtime ships as class files at its root, its
# charts' libraries in lib/.
classpath="$work/classes:$src:$src/lib/*"
if [ ! -f "$work/classes/net/sourceforge/jFuzzyLogic/FIS.class" ]; then
  mkdir -p "$work/classes"
  find "$src/src" -name '*.java' > "$work/sources.txt"
  javac -nowarn -encoding UTF-8 -d "$work/classes" -cp "$src:$src/lib/*" @"$work/sources.txt" 2>/dev/null
fi
javac -nowarn -d "$work/classes" -cp "$classpath" "$here/Evaluate.java"
echo "jFuzzyLogic $(git -C "$src" rev-parse --short HEAD 2>/dev/null || echo '(no git)'), $(javac -version 2>&1)"

# fixture, block, inputs, outputs, then the grid as an awk program.
evaluate() {
  local name="$1" block="$2" inputs="$3" outputs="$4" grid="$5"
  awk "BEGIN { $grid }" \
    | java -cp "$classpath" Evaluate "$fixtures/$name.fcl" "$block" "$inputs" "$outputs" \
    > "$fixtures/$name.fld"
  echo "$name.fld: $(($(wc -l < "$fixtures/$name.fld") - 1)) rows"
}
evaluate points_default points_default quality,price score \
  'for (i = 0; i <= 20; i++) for (j = 0; j <= 10; j++) print i * 0.5, j'
evaluate shapes_last_value shapes_last_value distance,angle speed \
  'for (i = 0; i <= 20; i++) for (j = 0; j <= 12; j++) print i * 0.5, -90 + j * 15'
evaluate ranges_in_declarations ranges_in_declarations level valve \
  'for (i = 0; i <= 40; i++) print i * 2.5'
