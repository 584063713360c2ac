# TKMath-lite benchmarks: bar chart of the per-member speed ratio OCCT/clone (above 1: the clone is faster).
# gnuplot -e "datafile='ratio.dat'; outfile='bench-ratio.png'" ratio.gp
# One panel per group of members (a block of the data file, as analyse.py writes it: label, time ratio,
# instruction ratio, group), one row per member, the panels on a common ratio axis.
stats datafile using (1) nooutput
blocks = STATS_blocks
members = STATS_records
# The range of the ratios; a run without callgrind has none in column 3 (NaN, not "valid").
stats datafile using (!valid(3) ? $2 : !valid(2) ? $3 : $2 > $3 ? $2 : $3) nooutput
top_ratio = STATS_max
stats datafile using (!valid(3) ? $2 : !valid(2) ? $3 : $2 < $3 ? $2 : $3) nooutput
low_ratio = STATS_min
# Per panel: its group, members and geometric means (stats ahead of the ranges below, which it obeys;
# a stats without a valid point leaves STATS_mean undefined).
array group_name[blocks]
array group_size[blocks]
array mean_time[blocks]
array mean_instr[blocks]
do for [b = 1:blocks] {
  stats datafile index (b - 1) using (group = strcol(4), 1) nooutput
  group_name[b] = group
  group_size[b] = STATS_records
  stats datafile index (b - 1) using (log($2)) nooutput
  mean_time[b] = exists("STATS_mean") ? exp(STATS_mean) : NaN
  stats datafile index (b - 1) using (log($3)) nooutput
  mean_instr[b] = exists("STATS_mean") ? exp(STATS_mean) : NaN
}

# Heights in pixels: a row per member, a head per panel (its title, key and axis labels), the page title.
row = 16
head = 95
page_title = 40
height = members * row + blocks * head + page_title
set terminal pngcairo size 1100,height font "DejaVu Sans,9" noenhanced
set output outfile

set style fill solid 0.8 border -1
# A logarithmic ratio axis, each bar drawn from 1 to its ratio: 2 and 0.5 lie as far from 1, and the
# many members near 1 stay apart from one another however large the largest ratio is. The same axis
# on top of each panel, for its upper rows.
ratio_tics = '("0.25" 0.25, "0.35" 0.35, "0.5" 0.5, "0.7" 0.7, "0.85" 0.85, "1" 1, "1.2" 1.2, "1.5" 1.5, "2" 2, ' . \
             '"3" 3, "4" 4, "6" 6, "8" 8, "12" 12, "16" 16, "32" 32)'
set logscale x 2
set logscale x2 2
set xrange [(low_ratio < 0.5 ? low_ratio : 0.5) / 1.05:(top_ratio > 2 ? top_ratio : 2) * 1.05]
set x2range [(low_ratio < 0.5 ? low_ratio : 0.5) / 1.05:(top_ratio > 2 ? top_ratio : 2) * 1.05]
set xtics @ratio_tics nomirror font ",8"
set x2tics @ratio_tics font ",8"
set grid xtics
set lmargin 42
set rmargin 3
set key above horizontal
set xlabel "OCCT / clone, logarithmic (time: Google Benchmark, min CPU time of the passes; instructions: callgrind)" \
    font ",8"
set arrow 1 from 1, graph 0 to 1, graph 1 nohead lc rgb "black" lw 2 front
set arrow 2 from 0.95, graph 0 to 0.95, graph 1 nohead lc rgb "#e00000" dt 2 lw 2 front

set multiplot title "TKMath-lite vs OCCT 7.6.3: speed ratio OCCT / clone per member (> 1: clone faster; red: 0.95)" \
    font ",11"
bottom = 1.0 - page_title / (height * 1.0)
do for [b = 1:blocks] {
  n = group_size[b]
  panel = (n * row + head) / (height * 1.0)
  bottom = bottom - panel
  set origin 0, bottom
  set size 1, panel
  set title sprintf("%s: %d members; geometric mean OCCT/clone: time %.3f, instructions %.3f", \
                    group_name[b], n, mean_time[b], mean_instr[b]) font ",10"
  set yrange [n - 0.5:-0.5]
  plot datafile index (b - 1) using 2:($0 - 0.2):($2 < 1 ? $2 : 1):($2 > 1 ? $2 : 1):($0 - 0.4):($0):yticlabels(1) \
         with boxxyerror lc rgb "#3070b0" title "time ratio", \
       datafile index (b - 1) using 3:($0 + 0.2):($3 < 1 ? $3 : 1):($3 > 1 ? $3 : 1):($0):($0 + 0.4) \
         with boxxyerror lc rgb "#e09030" title "instruction ratio"
}
unset multiplot
