// Diagnostic for valley.cpp: smallest mismatch count found near selected points of the valley.
#include "samples.h"
int main(int argc,char**argv){
  double c[6]; FILE*fi=fopen(argv[1],"r"); for(int k=0;k<6;k++) fscanf(fi,"%la",&c[k]); fclose(fi);
  auto S = make_samples(4711, 200000, 1800000);
  const long double V[2][6]={{0,0,-0.078L,0.453L,-0.784L,0.418L},{0,-0.011L,0.337L,-0.711L,-0.136L,0.601L}};
  const long double u5 = ulpstep(fabs(c[5]),1)-fabs(c[5]);
  for(int d=0;d<2;d++) for(int m: {-1000,-100,-10,-1,1,10,100,1000}){
    long double s = m*u5/V[d][5]; double b[6]; for(int k=0;k<6;k++) b[k]=(double)((long double)c[k]+s*V[d][k]);
    long mn=1L<<62;
    for(int i=-2;i<=2;i++) for(int j=-2;j<=2;j++) for(int k=-2;k<=2;k++) for(int l=-2;l<=2;l++){
      double e[6]={b[0],b[1],ulpstep(b[2],i),ulpstep(b[3],j),ulpstep(b[4],k),ulpstep(b[5],l)};
      if(!memcmp(e,c,sizeof e)) continue; long v=count_bad(S,e,mn); if(v<mn) mn=v; }
    printf("dir %d  c5 moved %+5d ulps: min mismatches in box = %ld of %zu\n",d,m,mn,S.size());
  }
}
