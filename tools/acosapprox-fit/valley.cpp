// Stage 4b: scan far along the two nearly-degenerate directions of the Gram matrix
// (eigenvectors with the smallest eigenvalues, printed by search2), with a +-2 ulp box in c2..c5
// around every rounded point, to make sure no distant coefficient set is also bit-exact.
#include "samples.h"
int main(int argc,char**argv){
  double c[6]; FILE*fi=fopen(argv[1],"r"); for(int k=0;k<6;k++) fscanf(fi,"%la",&c[k]); fclose(fi);
  int M = argc>2?atoi(argv[2]):2000;
  auto S = make_samples(4711, 200000, 1800000);
  const long double V[2][6]={{0,0,-0.078L,0.453L,-0.784L,0.418L},{0,-0.011L,0.337L,-0.711L,-0.136L,0.601L}};
  const long double u5 = ulpstep(fabs(c[5]),1)-fabs(c[5]);
  long tested=0, zero=0;
  for(int d=0;d<2;d++) for(int m=-M;m<=M;m++){ if(!m) continue;
    long double s = m*u5/V[d][5];
    double b[6]; for(int k=0;k<6;k++) b[k]=(double)((long double)c[k]+s*V[d][k]);
    for(int i=-2;i<=2;i++) for(int j=-2;j<=2;j++) for(int k=-2;k<=2;k++) for(int l=-2;l<=2;l++){
      double e[6]={b[0],b[1],ulpstep(b[2],i),ulpstep(b[3],j),ulpstep(b[4],k),ulpstep(b[5],l)};
      if(!memcmp(e,c,sizeof e)) continue;
      tested++; if(count_bad(S,e,1)==0){ zero++; printf("ALSO EXACT dir %d m %d box %d %d %d %d\n",d,m,i,j,k,l);} }
  }
  printf("valley candidates tested %ld, also-exact %ld\n",tested,zero);
}
