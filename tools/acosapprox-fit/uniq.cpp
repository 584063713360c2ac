// Stage 4: uniqueness check. Every integer-ulp neighbour in a box around the solution is
// tested on a fresh large sample; report which neighbours (if any) are also bit-exact.
#include "samples.h"
int main(int argc,char**argv){
  double c[6]; FILE*fi=fopen(argv[1],"r"); for(int k=0;k<6;k++) fscanf(fi,"%la",&c[k]); fclose(fi);
  int R01 = argc>2?atoi(argv[2]):2, R = argc>3?atoi(argv[3]):3;
  auto S = make_samples(31337, 500000, 1500000);
  printf("samples %zu, solution bad = %ld\n", S.size(), count_bad(S,c));
  // single-coefficient perturbations: how many samples detect them
  for(int k=0;k<6;k++){ printf("c%d:",k); for(int d=-3;d<=3;d++){ if(!d) continue; double e[6]; memcpy(e,c,sizeof e); e[k]=ulpstep(c[k],d); printf(" %+d:%ld",d,count_bad(S,e)); } printf("\n"); }
  long tested=0, zero=0; long minbad=1L<<62;
  for(int a=-R01;a<=R01;a++) for(int b=-R01;b<=R01;b++)
  for(int i=-R;i<=R;i++) for(int j=-R;j<=R;j++) for(int k=-R;k<=R;k++) for(int l=-R;l<=R;l++){
    if(!a&&!b&&!i&&!j&&!k&&!l) continue;
    double e[6]={ulpstep(c[0],a),ulpstep(c[1],b),ulpstep(c[2],i),ulpstep(c[3],j),ulpstep(c[4],k),ulpstep(c[5],l)};
    long v=count_bad(S,e,1); tested++;
    if(v==0){ zero++; printf("ALSO EXACT: offsets %d %d %d %d %d %d\n",a,b,i,j,k,l); }
  }
  printf("box neighbours tested %ld, also-exact %ld\n",tested,zero);
}
