// Stage 3: bit-exact verification of the full function (both halves) against TKernel's ACosApprox.
#include "common.h"
#include <limits>
int main(int argc,char**argv){
  double c[6]; FILE*fi=fopen(argv[1],"r"); for(int k=0;k<6;k++) fscanf(fi,"%la",&c[k]); fclose(fi);
  long N = argc>2?atol(argv[2]):2000000; uint64_t seed = argc>3?strtoull(argv[3],0,10):20240601ULL;
  std::mt19937_64 rng(seed); std::uniform_real_distribution<double> U(0,1);
  long cnt[5]={0}, bad[5]={0};
  auto check=[&](int cls,double x){ cnt[cls]++; double a=ACosApprox(x), b=model(x,c);
    if(!same(a,b)){ if(bad[cls]++<5) printf("  MISMATCH cls %d x=%a lib=%a model=%a\n",cls,x,a,b);} };
  for(long i=0;i<N;i++){
    switch(i%4){
      case 0: check(0, -1.0 + 2.0*U(rng)); break;                                   // uniform (-1,1)
      case 1: { double t=std::exp(-53*std::log(2.0)*U(rng)); check(1, 1.0 - t); break; } // near +1
      case 2: { double t=std::exp(-53*std::log(2.0)*U(rng)); check(2, -1.0 + t); break; } // near -1
      case 3: { double m=std::exp(-1074*std::log(2.0)*U(rng)); check(3, (rng()&1)? m : -m); break; } // near 0, log-uniform
    }
  }
  // random bit patterns (any double, including |x|>1, inf, nan, subnormals)
  for(long i=0;i<N/4;i++){ uint64_t u=rng(); double x; memcpy(&x,&u,8); check(4,x); }
  const double sp[]={0.0,-0.0,1.0,-1.0,0.5,-0.5,DBL_MIN,-DBL_MIN,4.9e-324,-4.9e-324,
    std::numeric_limits<double>::infinity(),-std::numeric_limits<double>::infinity(),
    std::numeric_limits<double>::quiet_NaN(),1.0000000000000002,-1.0000000000000002,0.99999999999999989,-0.99999999999999989,2.0,-2.0,1e308,-1e308};
  for(double x: sp) check(4,x);
  const char* nm[5]={"uniform(-1,1)","x->+1 (log t)","x->-1 (log t)","x->0 (log |x|)","raw bits+specials"};
  long tc=0,tb=0; for(int k=0;k<5;k++){ printf("%-20s %9ld points, %ld mismatches\n",nm[k],cnt[k],bad[k]); tc+=cnt[k]; tb+=bad[k]; }
  printf("TOTAL %ld points, %ld mismatches\n",tc,tb);
  return tb!=0;
}
