#!/usr/bin/env bash
# The full report with one experiment at a time and with --jobs 2: wall and CPU time of each (and
# how idle the machine's cores were meanwhile, from /proc/stat), and whether the two pages are the
# same but for the command and the timings.  usage: bench/report_jobs.sh [BUILD] [OUT]
set -euo pipefail
build=${1:-build}
out=${2:-$(mktemp -d /tmp/mmc_report_jobs_XXXXXX)}
mkdir -p "$out"
mmcsim=$build/mmcsim
busy() { awk '/^cpu /{print $2+$3+$4+$6+$7+$8, $2+$3+$4+$5+$6+$7+$8}' /proc/stat; }
run() { # jobs -> "wall_s cpu_s cores_busy_with_others'_work"
  local b0 b1 t0 t1
  b0=$(busy); t0=$(date +%s.%N)
  /usr/bin/time -f '%U %S' -o "$out/time$1.txt" "$mmcsim" report --jobs "$1" --out "$out/jobs$1" >/dev/null 2>"$out/jobs$1.log"
  t1=$(date +%s.%N); b1=$(busy)
  read -r u s < "$out/time$1.txt"
  # the cores other processes kept busy over the run (0: the machine was ours)
  awk -v t0="$t0" -v t1="$t1" -v u="$u" -v s="$s" -v b0="$b0" -v b1="$b1" 'BEGIN {
    split(b0, x, " "); split(b1, y, " "); busy = (y[1] - x[1]) / (y[2] - x[2]);
    printf "%.1f %.1f %.2f\n", t1 - t0, u + s, busy * 2 - (u + s) / (t1 - t0) }'
}
# the children's CPU time is in /usr/bin/time's user and system (it counts waited-for children)
r1=$(run 1); r2=$(run 2)
# (the convergence table's last column is each case's CPU time: dropped)
untimed() { grep -v -e ' wall' -e '<th>date (UTC)</th>' -e '<th>command</th>' -e 'wall_s' "$1" |
  sed -E -e "s|$out/jobs[12]|OUT|g" -e 's/^(  (euler|rk4) .*[^ ]) +[0-9.]+$/\1/'; }
same=no
cmp -s <(untimed "$out/jobs1/index.html") <(untimed "$out/jobs2/index.html") && same=yes
read -r w1 c1 b1 <<< "$r1"
read -r w2 c2 b2 <<< "$r2"
echo "report --jobs 1: wall $w1 s, CPU $c1 s, other processes $b1 cores"
echo "report --jobs 2: wall $w2 s, CPU $c2 s, other processes $b2 cores"
awk -v a="$w2" -v b="$w1" 'BEGIN { printf "ratio jobs 2 / jobs 1: %.2f\n", a / b }'
echo "same page but for the command and the timings: $same"
