// Histogram of mismatches by binade of t, with signed ulp error of p.
#include "samples.h"
#include <map>
#include <array>
int main(int argc,char**argv){
  double c[6]; FILE*fi=fopen(argv[1],"r"); for(int k=0;k<6;k++) fscanf(fi,"%la",&c[k]); fclose(fi);
  auto S = make_samples(999, 200000, 200000);
  std::map<int,std::array<long,4>> h; // n, low, high, maxulps
  for(auto&s:S){ int e; frexp(s.t,&e); auto&a=h[e]; a[0]++; double p=horner(s.t,c);
    if(p<s.plo){a[1]++; long d=ulpdiff(p,s.plo); if(d>a[3])a[3]=d;}
    if(p>s.phi){a[2]++; long d=ulpdiff(s.phi,p); if(d>a[3])a[3]=d;} }
  for(auto&[e,a]:h) printf("t~2^%4d n=%7ld low=%6ld high=%6ld maxulp=%ld\n",e,a[0],a[1],a[2],a[3]);
}
