set terminal pngcairo size 900,600 font 'Sans,11'
set logscale xy
set grid
set key bottom right
set format x '10^{%L}'
set format y '10^{%L}'
set output 'work_precision.png'
set title 'scenes/basket.toml' noenhanced
set xlabel 'wall time (s)'
set ylabel 'RMS position error at the end (m)'
plot 'explicit_euler.dat' using 3:2 with linespoints lw 2 pt 7 lc rgb '#D55E00' title 'explicit_euler' noenhanced, 'symplectic_euler.dat' using 3:2 with linespoints lw 2 pt 5 lc rgb '#0072B2' title 'symplectic_euler' noenhanced, 'midpoint.dat' using 3:2 with linespoints lw 2 pt 9 lc rgb '#009E73' title 'midpoint' noenhanced, 'rk4.dat' using 3:2 with linespoints lw 2 pt 13 lc rgb '#000000' title 'rk4' noenhanced, 'implicit_euler.dat' using 3:2 with linespoints lw 2 pt 11 lc rgb '#CC79A7' title 'implicit_euler' noenhanced, 'local_global.dat' using 3:2 with linespoints lw 2 pt 15 lc rgb '#E69F00' title 'local_global' noenhanced
set output 'convergence.png'
set title 'scenes/basket.toml' noenhanced
set xlabel 'time step dt (s)'
set ylabel 'RMS position error at the end (m)'
plot 'explicit_euler.dat' using 1:2 with linespoints lw 2 pt 7 lc rgb '#D55E00' title 'explicit_euler (order 0.053)' noenhanced, 'explicit_euler_unstable.dat' using 1:2 with points pt 2 ps 2.5 lw 2 lc rgb '#D55E00' title 'unstable from here', 'symplectic_euler.dat' using 1:2 with linespoints lw 2 pt 5 lc rgb '#0072B2' title 'symplectic_euler (order -0.083)' noenhanced, 'symplectic_euler_unstable.dat' using 1:2 with points pt 2 ps 2.5 lw 2 lc rgb '#0072B2' notitle, 'midpoint.dat' using 1:2 with linespoints lw 2 pt 9 lc rgb '#009E73' title 'midpoint (order -0.098)' noenhanced, 'midpoint_unstable.dat' using 1:2 with points pt 2 ps 2.5 lw 2 lc rgb '#009E73' notitle, 'rk4.dat' using 1:2 with linespoints lw 2 pt 13 lc rgb '#000000' title 'rk4 (order -0.1)' noenhanced, 'rk4_unstable.dat' using 1:2 with points pt 2 ps 2.5 lw 2 lc rgb '#000000' notitle, 'implicit_euler.dat' using 1:2 with linespoints lw 2 pt 11 lc rgb '#CC79A7' title 'implicit_euler (order 0.79)' noenhanced, 'local_global.dat' using 1:2 with linespoints lw 2 pt 15 lc rgb '#E69F00' title 'local_global (order 0.58)' noenhanced, 2.578093154 * x**1 with lines lw 1 dt 2 lc rgb '#9A9A9A' title 'order 1', 4835.136255 * x**2 with lines lw 1 dt 2 lc rgb '#9A9A9A' title 'order 2', 1.70070481e+10 * x**4 with lines lw 1 dt 2 lc rgb '#9A9A9A' title 'order 4'
set output 'iterations.png'
set title 'scenes/basket.toml: local-global at dt 0.0167 s, 1 to 20 iterations' noenhanced
set xlabel 'wall time (s)'
set ylabel 'RMS position error at the end (m)'
plot 'local_global_plain.dat' using 1:2 with linespoints lw 2 pt 7 lc rgb '#E69F00' title 'plain', '' using 1:2:3 with labels offset 0.8,0.8 notitle, 'local_global_chebyshev.dat' using 1:2 with linespoints lw 2 pt 5 lc rgb '#0072B2' title 'Chebyshev', '' using 1:2:3 with labels offset 0.8,-0.8 notitle
