// Stage 2: integer-ulp search minimising the number of samples whose output bits differ.
#include "samples.h"
#include <algorithm>
static std::vector<Sample> S;
static long evals=0;
static long f(const double c[6], long stop){ evals++; return count_bad(S,c,stop); }
int main(int argc,char**argv){
  double c[6]; FILE*fi=fopen(argc>1?argv[1]:"lsq.txt","r"); for(int k=0;k<6;k++) fscanf(fi,"%la",&c[k]); fclose(fi);
  int nlog = argc>2?atoi(argv[2]):100000, nuni = argc>3?atoi(argv[3]):100000;
  S = make_samples(777, nlog, nuni);
  // put the most discriminating (large t) samples first for early exit
  std::sort(S.begin(),S.end(),[](const Sample&a,const Sample&b){return a.t>b.t;});
  long best = f(c,1L<<62);
  printf("start: %ld bad of %zu\n",best,S.size()); fflush(stdout);
  bool improved=true; int sweep=0;
  while (improved){
    improved=false; sweep++;
    // coordinate moves with growing steps
    for(int k=0;k<6;k++){
      for(int dir=-1;dir<=1;dir+=2){
        long st=1;
        while (st<=(1L<<24)){
          double d[6]; memcpy(d,c,sizeof d); d[k]=ulpstep(c[k],dir*st);
          long v=f(d,best);
          if(v<best){best=v; memcpy(c,d,sizeof d); improved=true; st=1; continue;}
          st*=2;
        }
      }
    }
    // pairwise moves (a,b) in [-R,R]^2 scaled by 2^s
    for(int j=0;j<6;j++) for(int k=j+1;k<6;k++) for(long sc=1; sc<=(1L<<16); sc*=4)
      for(int a=-3;a<=3;a++) for(int b=-3;b<=3;b++){ if(!a&&!b) continue;
        double d[6]; memcpy(d,c,sizeof d); d[j]=ulpstep(c[j],a*sc); d[k]=ulpstep(c[k],b*sc);
        long v=f(d,best); if(v<best){best=v; memcpy(c,d,sizeof d); improved=true;} }
    printf("sweep %d: bad %ld evals %ld  ",sweep,best,evals);
    for(int k=0;k<6;k++) printf("%a ",c[k]); printf("\n"); fflush(stdout);
    if(best==0) break;
  }
  FILE*fo=fopen("search_out.txt","w"); for(int k=0;k<6;k++) fprintf(fo,"%a\n",c[k]); fclose(fo);
}
