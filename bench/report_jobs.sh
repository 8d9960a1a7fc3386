#!/usr/bin/env bash
# The full report with one experiment at a time and with --jobs 2: wall and CPU time of each (and
# how idle the machine's cores were meanwhile, from /proc/stat), and whether the two pages are the
# same but for the command and the timings; from the serial run's log, each child's CPU time and the
# best 2-job makespan of them (longest first; what the 2-job wall can reach on an idle machine).
# usage: bench/report_jobs.sh [BUILD] [OUT]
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

# each child's CPU time from the serial run's log ("done LABEL: exit N, W s wall, C s CPU"): the
# experiments, the merges of parts, the figures (the three phases, one after the other), each scheduled
# longest first on 2 cores by CPU time (a child's CPU, not its wall: the rendering and ffmpeg use more
# than one core when alone, at most one beside another child), plus the report's own work (the serial
# wall less its children's walls): the 2-job wall an idle machine can reach
children() { sed -n -E 's/^mmcsim report: done (.*): exit [0-9-]+, ([0-9.]+) s wall, ([0-9.]+) s CPU$/\3\t\2\t\1/p' "$1"; }
echo "children of report --jobs 1, the 6 costliest (CPU s, wall s, what):"
children "$out/jobs1.log" | sort -t$'\t' -k1,1 -rn | head -6 | sed 's/^/  /'
children "$out/jobs1.log" | sort -t$'\t' -k1,1 -rn | awk -F'\t' -v w1="$w1" '
  { ph = ($3 ~ /^gnuplot /) ? 3 : ($3 ~ /parts merged$/) ? 2 : 1
    if (a[ph] <= b[ph]) a[ph] += $1; else b[ph] += $1
    cpu[ph] += $1; n[ph]++; walls += $2 }
  END { split("experiments merges figures", name, " ")
    for (p = 1; p <= 3; p++) {
      m[p] = a[p] > b[p] ? a[p] : b[p]; tot += m[p]
      printf "%-12s %3d children, CPU %.1f s, longest first on 2 cores %.1f s\n", name[p] ":", n[p], cpu[p], m[p] }
    own = w1 - walls; if (own < 0) own = 0
    printf "the report itself (serial wall %.1f s - its children'"'"'s walls %.1f s): %.1f s\n", w1, walls, own
    printf "best 2-job wall from these: %.1f s, %.2f of the serial wall\n", tot + own, (tot + own) / w1 }'
