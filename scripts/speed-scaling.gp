# The scaling plot of scripts/speed-table.sh --scaling: render time against image size (left)
# and against the number of triangles, with the BVH builds (right). Log-log, so a slope of 1
# is linear growth; a logarithmic cost in primitives is a line flattening to the right. The
# pixel blocks are in series-name order (speed_table.py writes them sorted): bunny, teapot_s12.
#   gnuplot -e "pixels='P.dat'; prims='Q.dat'; out='speed-scaling.png'" scripts/speed-scaling.gp
set terminal pngcairo size 1400,560 font ",11"
set output out
set multiplot layout 1,2
set logscale xy
set grid
set key top left
set format x "10^{%L}"
set xlabel "pixels"
set ylabel "seconds"
set title "Whitted render time against image size"
stats pixels nooutput
plot for [i=0:STATS_blocks-1] pixels index i using 1:2 with linespoints lw 2 pt 7 lc i+1 title sprintf("Luz, %s", i == 0 ? "bunny" : "teapot\\_s12"), \
     for [i=0:STATS_blocks-1] pixels index i using 1:3 with linespoints lw 1 dt 2 pt 6 lc i+1 title sprintf("anchor, %s", i == 0 ? "bunny" : "teapot\\_s12")
set xlabel "triangles (tetra\\_s4, split 4^k times: the same surface)"
set title "Render time and BVH build against scene size"
plot prims using 1:2 with linespoints lw 2 pt 7 lc 1 title "Luz render", \
     prims using 1:3 with linespoints lw 1 dt 2 pt 6 lc 1 title "anchor render", \
     prims using 1:4 with linespoints lw 2 pt 5 lc 3 title "Luz BVH build", \
     prims using 1:5 with linespoints lw 1 dt 2 pt 4 lc 3 title "Embree build (anchor)"
unset multiplot
