set terminal pngcairo size 900,600 font 'Sans,11'
set logscale xy
set grid
set key bottom right
set format x '10^{%L}'
set format y '10^{%L}'
set output 'docs/accuracy/swing/work_precision.png'
set title 'scenes/swing.toml' noenhanced
set xlabel 'wall time (s)'
set ylabel 'RMS position error at the end (m)'
plot 'docs/accuracy/swing/explicit_euler.dat' using 3:2 with linespoints lw 2 title 'explicit_euler' noenhanced, 'docs/accuracy/swing/symplectic_euler.dat' using 3:2 with linespoints lw 2 title 'symplectic_euler' noenhanced, 'docs/accuracy/swing/midpoint.dat' using 3:2 with linespoints lw 2 title 'midpoint' noenhanced, 'docs/accuracy/swing/rk4.dat' using 3:2 with linespoints lw 2 title 'rk4' noenhanced, 'docs/accuracy/swing/implicit_euler.dat' using 3:2 with linespoints lw 2 title 'implicit_euler' noenhanced
set output 'docs/accuracy/swing/convergence.png'
set title 'scenes/swing.toml' noenhanced
set xlabel 'time step dt (s)'
set ylabel 'RMS position error at the end (m)'
plot 'docs/accuracy/swing/explicit_euler.dat' using 1:2 with linespoints lw 2 title 'explicit_euler (order 1)' noenhanced, 'docs/accuracy/swing/symplectic_euler.dat' using 1:2 with linespoints lw 2 title 'symplectic_euler (order 1)' noenhanced, 'docs/accuracy/swing/midpoint.dat' using 1:2 with linespoints lw 2 title 'midpoint (order 2)' noenhanced, 'docs/accuracy/swing/rk4.dat' using 1:2 with linespoints lw 2 title 'rk4 (order 4.1)' noenhanced, 'docs/accuracy/swing/implicit_euler.dat' using 1:2 with linespoints lw 2 title 'implicit_euler (order 0.93)' noenhanced
