#!/bin/sh
# Dynamics commands on bad input: one line on stderr naming the bad value,
# exit status 2, and no file written (not even a temporary one).
foilx=$1
. "$2/tests/cli/lib.sh"
bad "orbit inside the left disc" "inside a contact disc" orbit --x0 -2 --y0 0.5 --out o.png
bad "orbit inside the right disc" "inside a contact disc" orbit --x0 2.5 --y0 0 --csv o.csv
bad "orbit negative tolerance" "tolerances" orbit --x0 0 --y0 1 --epsabs -1e-9 --csv o.csv
bad "orbit unknown stepper" "euler" orbit --x0 0 --y0 1 --stepper euler --out o.svg
bad "orbit bad number" "1.2.3" orbit --x0 1.2.3 --y0 1 --csv o.csv
bad "orbit bad format" "o.bmp" orbit --x0 0 --y0 1 --out o.bmp
bad "orbit tmax 0" "tmax" orbit --x0 0 --y0 1 --tmax 0 --csv o.csv
bad "basins empty grid" "empty grid" basins --n 0 --out b.png
bad "basins reversed range" "reversed" basins --x 2:1 --out b.png
bad "basins bad stride" "stride" basins --n 20 --stride 3 --out b.png
bad "basins unknown init" "init" basins --n 20 --init fast --out b.png
bad "basins negative V" "speed V" basins --n 20 --init aimed --V -1 --out b.png
bad "basins negative epsrel" "tolerances" basins --n 20 --epsrel -1 --out b.png
bad "scatter negative energy" "E" scatter --E -1 --out s.png
bad "scatter empty set" "empty" scatter --n 0 --out s.png
bad "scatter unknown stepper" "rk9" scatter --stepper rk9 --out s.png
bad "scatter start in a disc" "contact disc" scatter --b0 1:3 --y0 0 --n 5 --out s.png
bad "portrait both kinds" "exclude" portrait --line --dipole --out p.png
bad "portrait dipole M = 0" "dipole strength" portrait --dipole --q1 0 --out p.png
bad "hill bad energy" "x1" hill --E x1 --out h.png
bad "surface positive clip" "clip" surface --clip 1 --out s.png
bad "streamlines foil over a source" "inside a contact disc" streamlines --xc 2 --yc 0.5 --out f.png
bad "streamlines missing position" "--xc" streamlines --out f.png
bad "parameters R = 0" "R" orbit --R 0 --x0 0 --y0 1 --csv o.csv
if [ $fail = 0 ]; then echo "cli_dyn_bad_input: PASS"; else echo "cli_dyn_bad_input: FAIL"; fi
exit $fail
