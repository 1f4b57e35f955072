#!/usr/bin/env bash
# make_polar.sh: an XFOIL polar (standard saved-polar text format) from airfoil coordinates,
# with Debian's xfoil, headless.
#
#   tools/make_polar.sh AIRFOIL.dat RE OUT.pol [ALPHA_MIN ALPHA_MAX STEP [NCRIT]]
#   e.g. tools/make_polar.sh data/airfoils/as6092.dat 180000 /tmp/as6092_Re180k.pol -10 16 0.5
#
# Two fresh xfoil sessions sweep from alpha = 0 up to ALPHA_MAX and from 0 down to ALPHA_MIN
# (starting at 0 converges best), Mach 0, Ncrit NCRIT (default 9), ITER 200, repanelled with
# PANE; the two polars are merged, sorted by alpha, into OUT.pol (header of the upward sweep),
# which flapsim's polar reader (src/flapsim/polar/xfoil_file.hpp) reads. Points xfoil did not
# converge are simply absent (gaps are interpolated across). For the full recovery procedure
# used for the shipped AS6092 polars see data/airfoils/make_polars.py and its README.
#
# Headless: Debian's xfoil 6.99 dies with SIGFPE when graphics are turned off (PLOP G), so the
# graphics stay on and xfoil runs on a private Xvfb display (xvfb-run -a). Packages:
# xfoil xvfb xauth xfonts-base (scripts/install-deps.sh); without xfonts-base xfoil aborts with
# "X_OpenFont BadName". Each session is killed after 120 s (this xfoil can loop forever on a
# diverged point; rows already written are kept).
set -euo pipefail

if [[ $# -lt 3 ]]; then
  sed -n '2,9p' "$0" >&2
  exit 2
fi
airfoil=$1 re=$2 out=$3
amin=${4:--10} amax=${5:-16} step=${6:-0.5} ncrit=${7:-9}
for tool in xfoil xvfb-run timeout awk; do
  command -v "$tool" >/dev/null || { echo "make_polar.sh: '$tool' not found (scripts/install-deps.sh)" >&2; exit 2; }
done
[[ -r $airfoil ]] || { echo "make_polar.sh: cannot read $airfoil" >&2; exit 2; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$airfoil" "$work/airfoil.dat"   # xfoil truncates long file names: use a short one

sweep() {  # sweep NAME FROM TO STEP
  cat >"$work/$1.in" <<XF
LOAD airfoil.dat
PANE
OPER
VISC $re
MACH 0
VPAR
N $ncrit

ITER 200
PACC
$1.pol

ASEQ $2 $3 $4
PACC

QUIT
XF
  (cd "$work" && GFORTRAN_UNBUFFERED_ALL=1 xvfb-run -a timeout 120 xfoil <"$1.in" >"$1.log" 2>&1) ||
    echo "make_polar.sh: xfoil session '$1' ended with status $? (rows written so far are kept)" >&2
}

sweep up 0 "$amax" "$step"
sweep dn 0 "$amin" "-$step"
[[ -s $work/up.pol ]] || { echo "make_polar.sh: xfoil wrote no polar; see the log:" >&2; tail -20 "$work/up.log" >&2; exit 1; }

# Header (everything up to the dashed line) from the upward sweep, then all rows of both sweeps
# sorted by alpha, alpha = 0 once.
awk '{print} /^ *-----/{exit}' "$work/up.pol" >"$out"
{
  awk 'f && NF {print} /^ *-----/{f=1}' "$work/up.pol"
  [[ -s $work/dn.pol ]] && awk 'f && NF {print} /^ *-----/{f=1}' "$work/dn.pol"
} | sort -g -k1,1 | awk '!seen[$1+0]++' >>"$out"
rows=$(awk 'f && NF {n++} /^ *-----/{f=1} END {print n+0}' "$out")
echo "make_polar.sh: wrote $out ($rows rows, Re $re, alpha $amin..$amax step $step, Ncrit $ncrit)"
