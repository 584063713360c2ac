// Stage 1: sample the library and do a weighted least-squares fit in __float128.
#include "common.h"
#include <quadmath.h>
int main(int argc, char**argv){
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> U(0,1);
  std::vector<double> T, Y;
  int N = 400000;
  for (int i=0;i<N;i++){
    double x;
    if (i%2==0){ double lt = -53*std::log(2.0)*U(rng); x = 1.0 - std::exp(lt); }
    else x = U(rng);
    double t = 1.0 - x; if (t < DBL_MIN) continue;
    double y = ACosApprox(x);
    T.push_back(t); Y.push_back(y);
  }
  // normal equations, weight sigma ~ 2^-53*(7.2e-6 + 2t)
  __float128 A[6][6]={{0}}, b[6]={0};
  for (size_t i=0;i<T.size();i++){
    __float128 t=T[i];
    __float128 p = (__float128)Y[i]*sqrtq(2*t);
    __float128 s = 7.2e-6Q + 2*t; __float128 w = 1/(s*s);
    __float128 pw[6]; pw[0]=1; for(int k=1;k<6;k++) pw[k]=pw[k-1]*t;
    for(int a=0;a<6;a++){ b[a]+=w*pw[a]*p; for(int c=0;c<6;c++) A[a][c]+=w*pw[a]*pw[c]; }
  }
  // Gaussian elimination with partial pivoting
  int n=6; for(int k=0;k<n;k++){ int piv=k; for(int r=k+1;r<n;r++) if(fabsq(A[r][k])>fabsq(A[piv][k])) piv=r;
    for(int c=0;c<n;c++) std::swap(A[k][c],A[piv][c]); std::swap(b[k],b[piv]);
    for(int r=k+1;r<n;r++){ __float128 f=A[r][k]/A[k][k]; for(int c=k;c<n;c++) A[r][c]-=f*A[k][c]; b[r]-=f*b[k]; } }
  __float128 c[6]; for(int k=n-1;k>=0;k--){ __float128 s=b[k]; for(int j=k+1;j<n;j++) s-=A[k][j]*c[j]; c[k]=s/A[k][k]; }
  double cd[6]; for(int k=0;k<6;k++){ cd[k]=(double)c[k]; printf("c%d = %a  (%.17g)\n",k,cd[k],cd[k]); }
  long mism=0; for(size_t i=0;i<T.size();i++) if(!same(model(1.0-T[i],cd),Y[i])) mism++;
  printf("mismatches %ld / %zu\n",mism,T.size());
  FILE*f=fopen("lsq.txt","w"); for(int k=0;k<6;k++) fprintf(f,"%a\n",cd[k]); fclose(f);
}
