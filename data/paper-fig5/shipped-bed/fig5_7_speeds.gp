set terminal pngcairo size 1500,450 font 'Sans,11'
set output 'fig5_7_speeds.png'
set multiplot layout 1,3
set grid
set key bottom right
set xlabel 't [s]'
set ylabel 'depth z [cm]'
plot 'fig5_u0.80.dat' using 1:($2*100) with lines lw 2 title 'u_0 = 0.80 m/s', 'fig5_u1.19.dat' using 1:($2*100) with lines lw 2 title 'u_0 = 1.19 m/s', 'fig5_u1.49.dat' using 1:($2*100) with lines lw 2 title 'u_0 = 1.49 m/s', 'fig5_u1.73.dat' using 1:($2*100) with lines lw 2 title 'u_0 = 1.73 m/s'
set key top right
set ylabel 'v_z [m/s]'
plot 'fig5_u0.80.dat' using 1:3 with lines lw 2 title 'u_0 = 0.80 m/s', 'fig5_u1.19.dat' using 1:3 with lines lw 2 title 'u_0 = 1.19 m/s', 'fig5_u1.49.dat' using 1:3 with lines lw 2 title 'u_0 = 1.49 m/s', 'fig5_u1.73.dat' using 1:3 with lines lw 2 title 'u_0 = 1.73 m/s'
set key bottom right
set xlabel 'u_0 [m/s]'
set ylabel 'final depth D [cm]'
set xrange [-0.1:*]
plot 'fig5_depth_vs_speed.dat' using 1:2:3 with yerrorbars pt 7 ps 1.3 title 'mean ± se', 100*((0.011299131*9.8) + sqrt((0.011299131*9.8)**2 + 1.9006209*0.011299131*x**2))/1.9006209 with lines lw 2 dt 2 title "m z'' = m g - k z, k = 1.9 N/m"
unset multiplot
unset output
