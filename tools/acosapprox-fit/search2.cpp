// Stage 2b: descent in the eigenbasis of the ulp-weighted Gram matrix (well-conditioned
// directions), coefficients rounded to nearest double; objective = #samples with wrong bits.
#include "samples.h"
#include <algorithm>
typedef long double LD;
static std::vector<Sample> S;
static long evals=0;
static long f(const double c[6], long stop){ evals++; return count_bad(S,c,stop); }
static void jacobi(LD A[6][6], LD V[6][6], LD ev[6]){
  for(int i=0;i<6;i++) for(int j=0;j<6;j++) V[i][j]=(i==j);
  for(int sweep=0;sweep<100;sweep++){
    LD off=0; for(int i=0;i<6;i++) for(int j=i+1;j<6;j++) off+=A[i][j]*A[i][j];
    if(off<1e-60L) break;
    for(int p=0;p<6;p++) for(int q=p+1;q<6;q++){
      if(fabsl(A[p][q])<1e-300L) continue;
      LD th=(A[q][q]-A[p][p])/(2*A[p][q]); LD t=(th>=0?1:-1)/(fabsl(th)+sqrtl(th*th+1));
      LD c=1/sqrtl(t*t+1), s=t*c;
      for(int k=0;k<6;k++){ LD akp=A[k][p], akq=A[k][q]; A[k][p]=c*akp-s*akq; A[k][q]=s*akp+c*akq; }
      for(int k=0;k<6;k++){ LD apk=A[p][k], aqk=A[q][k]; A[p][k]=c*apk-s*aqk; A[q][k]=s*apk+c*aqk; }
      for(int k=0;k<6;k++){ LD vkp=V[k][p], vkq=V[k][q]; V[k][p]=c*vkp-s*vkq; V[k][q]=s*vkp+c*vkq; }
    }
  }
  for(int i=0;i<6;i++) ev[i]=A[i][i];
}
int main(int argc,char**argv){
  double c0[6]; FILE*fi=fopen(argv[1],"r"); for(int k=0;k<6;k++) fscanf(fi,"%la",&c0[k]); fclose(fi);
  int nlog = argc>2?atoi(argv[2]):100000, nuni = argc>3?atoi(argv[3]):100000;
  const char* out = argc>4?argv[4]:"search2_out.txt";
  S = make_samples(777, nlog, nuni);
  std::sort(S.begin(),S.end(),[](const Sample&a,const Sample&b){return a.t>b.t;});
  // Gram matrix weighted by 1/ulp(p)^2, normalised per sample
  LD G[6][6]={{0}};
  for(auto&s:S){ LD u=ulpstep(fabs(s.phi),1)-fabs(s.phi); if(u==0) continue; LD w=1/(u*u); LD ph[6]; ph[0]=1; for(int k=1;k<6;k++) ph[k]=ph[k-1]*s.t;
    for(int a=0;a<6;a++) for(int b=0;b<6;b++) G[a][b]+=w*ph[a]*ph[b]; }
  for(int a=0;a<6;a++) for(int b=0;b<6;b++) G[a][b]/=S.size();
  LD V[6][6], ev[6]; jacobi(G,V,ev);
  for(int m=0;m<6;m++){ printf("eig %d: %Lg  v=",m,ev[m]); for(int k=0;k<6;k++) printf("% .3Lf ",V[k][m]); printf("\n"); }
  LD base[6]; for(int k=0;k<6;k++) base[k]=c0[k];
  LD del[6]={0};
  auto mk=[&](const LD d[6], double c[6]){ for(int k=0;k<6;k++) c[k]=(double)(base[k]+d[k]); };
  double c[6]; mk(del,c); long best=f(c,1L<<62);
  printf("start bad %ld of %zu\n",best,S.size()); fflush(stdout);
  bool improved=true; int sweep=0;
  while(improved && best>0){
    improved=false; sweep++;
    for(int m=0;m<6;m++){
      LD unit=1/sqrtl(ev[m]);  // step giving ~1 ulp RMS change in p
      for(int dir=-1;dir<=1;dir+=2){
        LD h=1.0L/64;
        while(h<=64){
          LD d[6]; for(int k=0;k<6;k++) d[k]=del[k]+dir*h*unit*V[k][m];
          double cc[6]; mk(d,cc); long v=f(cc,best);
          if(v<best){ best=v; memcpy(del,d,sizeof d); memcpy(c,cc,sizeof cc); improved=true; continue; }
          h*=2;
        }
      }
    }
    // residual (Gauss-Newton-like) direction: LSQ fit of the signed violations
    {
      LD b[6]={0}; LD A[6][6]; memcpy(A,G,sizeof A);
      for(auto&s:S){ double p=horner(s.t,c); LD r=0; if(p<s.plo) r=(LD)s.plo-p; else if(p>s.phi) r=(LD)s.phi-p; else continue;
        LD u=ulpstep(fabs(s.phi),1)-fabs(s.phi); LD w=1/(u*u); LD ph=1; for(int k=0;k<6;k++){ b[k]+=w*ph*r; ph*=s.t; } }
      for(int k=0;k<6;k++) b[k]/=S.size();
      // solve A x = b
      for(int k=0;k<6;k++){ int piv=k; for(int r=k+1;r<6;r++) if(fabsl(A[r][k])>fabsl(A[piv][k])) piv=r;
        for(int j=0;j<6;j++) std::swap(A[k][j],A[piv][j]); std::swap(b[k],b[piv]);
        for(int r=k+1;r<6;r++){ LD q=A[r][k]/A[k][k]; for(int j=k;j<6;j++) A[r][j]-=q*A[k][j]; b[r]-=q*b[k]; } }
      LD x[6]; for(int k=5;k>=0;k--){ LD s2=b[k]; for(int j=k+1;j<6;j++) s2-=A[k][j]*x[j]; x[k]=s2/A[k][k]; }
      for(LD a=1.0L/16; a<=64; a*=2){
        LD d[6]; for(int k=0;k<6;k++) d[k]=del[k]+a*x[k]; double cc[6]; mk(d,cc); long v=f(cc,best);
        if(v<best){ best=v; memcpy(del,d,sizeof d); memcpy(c,cc,sizeof cc); improved=true; }
      }
    }
    // random directions in the eigen-scaled space
    {
      static std::mt19937_64 rr(4242); std::normal_distribution<double> N01(0,1);
      for(int it=0; it<1500; it++){
        LD z[6]; for(int m=0;m<6;m++) z[m]=N01(rr)/sqrtl(ev[m]); LD h=ldexpl(1.0L,-(int)(rr()%14));
        LD d[6]; for(int k=0;k<6;k++){ d[k]=del[k]; for(int m=1;m<6;m++) d[k]+=h*z[m]*V[k][m]; }
        double cc[6]; mk(d,cc); long v=f(cc,best);
        if(v<best){ best=v; memcpy(del,d,sizeof d); memcpy(c,cc,sizeof cc); improved=true; }
      }
    }
    // integer-ulp coordinate polish
    for(int k=0;k<6;k++) for(int dir=-1;dir<=1;dir+=2){ for(long st=1;st<=64;){
      double cc[6]; memcpy(cc,c,sizeof cc); cc[k]=ulpstep(c[k],dir*st); long v=f(cc,best);
      if(v<best){best=v; memcpy(c,cc,sizeof cc); for(int j=0;j<6;j++) del[j]=(LD)c[j]-base[j]; improved=true; st=1; continue;} st*=2; } }
    printf("sweep %d bad %ld evals %ld : ",sweep,best,evals); for(int k=0;k<6;k++) printf("%a ",c[k]); printf("\n"); fflush(stdout);
  }
  FILE*fo=fopen(out,"w"); for(int k=0;k<6;k++) fprintf(fo,"%a\n",c[k]); fclose(fo);
}
