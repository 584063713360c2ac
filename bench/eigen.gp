# TKMath-lite benchmarks: time per call of OCCT, the clone and Eigen where Eigen has the same operation,
# one panel per user build. gnuplot -e "datafile='eigen.dat'; outfile='bench-eigen.png'" eigen.gp
# datafile (analyse.py): one block per build, a row per operation: label (the OCCT member), OCCT ns,
# clone ns, Eigen ns, the build's description. Panels two by two, bars on a logarithmic time axis.
stats datafile using (1) nooutput
blocks = STATS_blocks
rows = STATS_records / blocks
array build_what[blocks]
do for [b = 1:blocks] {
  stats datafile index (b - 1) every ::0::0 using (what = strcol(5), 1) nooutput
  build_what[b] = what
}
stats datafile using ($2 < $3 ? ($2 < $4 || !valid(4) ? $2 : $4) : ($3 < $4 || !valid(4) ? $3 : $4)) nooutput
low_ns = STATS_min
stats datafile using ($2 > $3 ? ($2 > $4 || !valid(4) ? $2 : $4) : ($3 > $4 || !valid(4) ? $3 : $4)) nooutput
top_ns = STATS_max

columns = blocks > 1 ? 2 : 1
lines = (blocks + columns - 1) / columns
row = 21
head = 90
page_title = 40
width = 700 * columns
height = lines * (rows * row + head) + page_title
set terminal pngcairo size width,height font "DejaVu Sans,9" noenhanced
set output outfile

set logscale x 10
set xrange [low_ns / 1.3:top_ns * 1.3]
set xtics ("0.5" 0.5, "1" 1, "2" 2, "5" 5, "10" 10, "20" 20, "50" 50, "100" 100, "200" 200) font ",8"
set mxtics 10
set grid xtics
set lmargin 30
set rmargin 2
set key above horizontal font ",8"
set xlabel "ns per call, logarithmic (smallest CPU time of the passes)" font ",8"
set style fill solid 0.85 border -1
bar = 0.26

set multiplot title "OCCT 7.6.3, TKMath-lite and Eigen 3.4: time per call of the same operation (shorter is faster)" \
    font ",11"
panel_w = 1.0 / columns
panel_h = (rows * row + head) / (height * 1.0)
do for [b = 1:blocks] {
  c = (b - 1) % columns
  l = (b - 1) / columns
  set origin c * panel_w, 1.0 - page_title / (height * 1.0) - (l + 1) * panel_h
  set size panel_w, panel_h
  set title build_what[b] font ",10"
  set yrange [rows - 0.5:-0.5]
  plot datafile index (b - 1) using 2:($0 - bar):(low_ns / 1.3):2:($0 - 1.5 * bar):($0 - 0.5 * bar):ytic(1) \
         with boxxyerror lc rgb "#7a7a7a" title "OCCT", \
       '' index (b - 1) using 3:($0):(low_ns / 1.3):3:($0 - 0.5 * bar):($0 + 0.5 * bar) \
         with boxxyerror lc rgb "#1f5fa8" title "TKMath-lite", \
       '' index (b - 1) using 4:($0 + bar):(low_ns / 1.3):4:($0 + 0.5 * bar):($0 + 1.5 * bar) \
         with boxxyerror lc rgb "#d08020" title "Eigen"
}
unset multiplot
