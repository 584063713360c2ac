# TKMath-lite benchmarks: per-member speed ratio OCCT/clone in every user build (above 1: the clone is faster).
# gnuplot -e "datafile='ratio.dat'; buildsfile='builds.dat'; outfile='bench-ratio.png'" ratio.gp
# datafile (analyse.py): one block per group (gnuplot's "index"), a row per member: label, group, then per
# build its time ratio and its instruction ratio. buildsfile: a row per build: name, description, geometric
# mean of the time ratios over the core group and over all members. One panel per group, a row per
# member, one dot per build (time: filled, instructions: open), all on a common logarithmic ratio axis.
stats buildsfile using (1) nooutput
builds = STATS_records
array build_name[builds]
array build_core[builds]
array build_all[builds]
do for [k = 1:builds] {
  stats buildsfile every ::(k - 1)::(k - 1) using (name = strcol(1), core = $3, all = $4, 1) nooutput
  build_name[k] = name
  build_core[k] = core
  build_all[k] = all
}
stats datafile using (1) nooutput
blocks = STATS_blocks
members = STATS_records
# The range of every ratio column (NaN where a build was not timed or not counted).
low_ratio = 1.0
top_ratio = 1.0
do for [c = 3:(2 + 2 * builds)] {
  stats datafile using (valid(c) ? column(c) : 1.0) nooutput
  low_ratio = STATS_min < low_ratio ? STATS_min : low_ratio
  top_ratio = STATS_max > top_ratio ? STATS_max : top_ratio
}
array group_name[blocks]
array group_size[blocks]
do for [b = 1:blocks] {
  stats datafile index (b - 1) using (group = strcol(2), 1) nooutput
  group_name[b] = group
  group_size[b] = STATS_records
}

# Heights in pixels: a row per member, a head per panel (its title, key and axis labels), the page title.
row = 15
head = 100
page_title = 40
height = members * row + blocks * head + page_title
set terminal pngcairo size 1150,height font "DejaVu Sans,9" noenhanced
set output outfile

# One colour per build, in the order of buildsfile.
array colour[4] = ["#1f5fa8", "#d08020", "#2a9a4a", "#b03050"]
set logscale x 2
set logscale x2 2
x_low = (low_ratio < 0.5 ? low_ratio : 0.5) / 1.05
x_top = (top_ratio > 2 ? top_ratio : 2) * 1.05
set xrange [x_low:x_top]
set x2range [x_low:x_top]
ratio_tics = '("0.25" 0.25, "0.35" 0.35, "0.5" 0.5, "0.7" 0.7, "0.85" 0.85, "1" 1, "1.2" 1.2, "1.5" 1.5, "2" 2, ' . \
             '"3" 3, "4" 4, "6" 6, "8" 8, "12" 12, "16" 16, "32" 32)'
set xtics @ratio_tics nomirror font ",8"
set x2tics @ratio_tics font ",8"
set grid xtics
set lmargin 44
set rmargin 3
set key above horizontal font ",8"
set xlabel "OCCT / clone, logarithmic (time: smallest CPU time of the passes, filled; instructions: callgrind, open)" \
    font ",8"
set arrow 1 from 1, graph 0 to 1, graph 1 nohead lc rgb "black" lw 2 back
set arrow 2 from 0.95, graph 0 to 0.95, graph 1 nohead lc rgb "#e00000" dt 2 lw 2 back
offset(k) = (k - (builds + 1) / 2.0) * 0.16

set multiplot title "TKMath-lite vs OCCT 7.6.3: speed ratio OCCT / clone per member and user build " . \
    "(> 1: clone faster; red: 0.95)" font ",11"
bottom = 1.0 - page_title / (height * 1.0)
do for [b = 1:blocks] {
  n = group_size[b]
  panel = (n * row + head) / (height * 1.0)
  bottom = bottom - panel
  set origin 0, bottom
  set size 1, panel
  set title sprintf("%s: %d members", group_name[b], n) font ",10"
  set yrange [n - 0.5:-0.5]
  # The member names as tics at the row itself (an invisible series), the builds' points around it.
  plot datafile index (b - 1) using (NaN):($0):ytic(1) with points notitle, \
       for [k = 1:builds] datafile index (b - 1) using (column(1 + 2 * k)):($0 + offset(k)) \
         with points pt 7 ps 0.55 lc rgb colour[k] \
         title sprintf("%s (core geomean %.2f, all %.2f)", build_name[k], build_core[k], build_all[k]), \
       for [k = 1:builds] datafile index (b - 1) using (column(2 + 2 * k)):($0 + offset(k)) \
         with points pt 6 ps 0.55 lc rgb colour[k] notitle
}
unset multiplot
