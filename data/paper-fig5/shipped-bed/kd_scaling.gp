set terminal pngcairo size 1000,750 font 'Sans,11'
set output 'kd_scaling.png'
set multiplot layout 2,2
set grid
set xlabel 'mass [g]'
set ylabel 'k [N/m]'
plot 'kd_fits.dat' using 1:4 with points pt 7 notitle
set ylabel 'd_1 [cm]'
plot 'kd_fits.dat' using 1:5 with points pt 7 notitle
set xlabel 'ρ [g/cm³]'
set ylabel 'k [N/m]'
plot 'kd_fits.dat' using 3:4 with points pt 7 notitle
set ylabel 'd_1 [cm]'
plot 'kd_fits.dat' using 3:5 with points pt 7 notitle
unset multiplot
unset output
