#!/bin/sh
# Reproduce the derivation end to end (single-threaded; ~1-3 minutes).
set -e
cd "$(dirname "$0")"
CXX="g++ -O2 -ffp-contract=off -I/usr/include/opencascade"
for p in fit search search2 verify uniq valley; do $CXX $p.cpp -o $p -lTKernel -lquadmath; done
./fit                                   # -> lsq.txt   (weighted least squares, __float128)
./search lsq.txt 100000 100000          # -> search_out.txt (integer-ulp coordinate descent)
cp search_out.txt pass0.txt
i=0
while :; do                             # eigenbasis / residual-direction / random-direction passes
  ./search2 pass$i.txt 100000 300000 pass$((i+1)).txt | tail -1
  i=$((i+1))
  ./verify pass$i.txt 400000 >/dev/null && break
  [ $i -ge 8 ] && { echo "did not converge"; exit 1; }
done
cp pass$i.txt derived_coeffs.txt
./verify derived_coeffs.txt 4000000     # fresh 5M-point bit-exact check, both halves + specials
./uniq derived_coeffs.txt 2 3           # no integer-ulp neighbour in the box is also exact
./valley derived_coeffs.txt 2000        # nor anything along the two near-degenerate directions
printf '%s\n' "derived coefficients:"; cat derived_coeffs.txt
