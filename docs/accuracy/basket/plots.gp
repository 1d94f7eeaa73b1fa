set terminal pngcairo size 900,600 font 'Sans,11'
set logscale xy
set grid
set key bottom right
set format x '10^{%L}'
set format y '10^{%L}'
set output 'docs/accuracy/basket/work_precision.png'
set title 'scenes/basket.toml' noenhanced
set xlabel 'wall time (s)'
set ylabel 'RMS position error at the end (m)'
plot 'docs/accuracy/basket/explicit_euler.dat' using 3:2 with linespoints lw 2 title 'explicit_euler' noenhanced, 'docs/accuracy/basket/symplectic_euler.dat' using 3:2 with linespoints lw 2 title 'symplectic_euler' noenhanced, 'docs/accuracy/basket/midpoint.dat' using 3:2 with linespoints lw 2 title 'midpoint' noenhanced, 'docs/accuracy/basket/rk4.dat' using 3:2 with linespoints lw 2 title 'rk4' noenhanced, 'docs/accuracy/basket/implicit_euler.dat' using 3:2 with linespoints lw 2 title 'implicit_euler' noenhanced
set output 'docs/accuracy/basket/convergence.png'
set title 'scenes/basket.toml' noenhanced
set xlabel 'time step dt (s)'
set ylabel 'RMS position error at the end (m)'
plot 'docs/accuracy/basket/explicit_euler.dat' using 1:2 with linespoints lw 2 title 'explicit_euler (order 0.33)' noenhanced, 'docs/accuracy/basket/symplectic_euler.dat' using 1:2 with linespoints lw 2 title 'symplectic_euler (order 0.77)' noenhanced, 'docs/accuracy/basket/midpoint.dat' using 1:2 with linespoints lw 2 title 'midpoint (order 0.77)' noenhanced, 'docs/accuracy/basket/rk4.dat' using 1:2 with linespoints lw 2 title 'rk4 (order 0.77)' noenhanced, 'docs/accuracy/basket/implicit_euler.dat' using 1:2 with linespoints lw 2 title 'implicit_euler (order 0.32)' noenhanced
