set terminal pngcairo size 1100,450 font 'Sans,11'
set output 'fig3_4_reference.png'
set multiplot layout 1,2 title '11.30 g, 1.73 m/s, ρ = 0.2 g/cm³'
set grid
set xlabel 't [s]'
set ylabel 'depth z [cm]'
plot 'fig3_reference.dat' using 1:($2*100) with lines lw 2 notitle
set ylabel 'v_z [m/s] (negative: downward)'
plot 'fig3_reference.dat' using 1:3 with lines lw 2 notitle
unset multiplot
unset output
