# TKMath-lite benchmarks: bar chart of the per-member speed ratio OCCT/clone (above 1: the clone is faster).
# gnuplot -e "datafile='ratio.dat'; outfile='bench-ratio.png'" ratio.gp
set terminal pngcairo size 1000,2000 font "DejaVu Sans,10" noenhanced
set output outfile
stats datafile using 2 nooutput
n = STATS_records
set title "TKMath-lite vs OCCT 7.6.3: speed ratio OCCT time / clone time per member (> 1: clone faster)"
set style fill solid 0.8 border -1
set yrange [n - 0.5:-0.5]
set xrange [0:*]
set ytics scale 0 font ",8"
set xtics nomirror
set mxtics 2
set grid xtics mxtics
set key bottom right box opaque
set xlabel "OCCT / clone (time: Google Benchmark, min CPU time of the passes; instructions: callgrind)"
set arrow from 1, graph 0 to 1, graph 1 nohead lc rgb "black" lw 2 front
set arrow from 0.95, graph 0 to 0.95, graph 1 nohead lc rgb "red" dt 2 lw 1 front
plot datafile using 2:($0 - 0.2):(0):2:($0 - 0.4):($0):yticlabels(1) with boxxyerror lc rgb "#3070b0" title "time ratio", \
     datafile using 3:($0 + 0.2):(0):3:($0):($0 + 0.4) with boxxyerror lc rgb "#e09030" title "instruction ratio"
