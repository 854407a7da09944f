// Our kernels for SUNDIALS' serial vector, written from the operations'
// definitions in the SUNDIALS user guide (the N_Vector chapter); see
// fast_serial_vector.h.
//
// Every kernel is a plain loop over the entries. Where an operation writes
// a vector that may also be one of its inputs (z == x in a linear sum, Z_j
// == Y_j in a scale-add, z == X_k in a linear combination), the loop reads
// all the inputs of entry i before it writes entry i, so any such aliasing
// gives the documented result. Reductions accumulate in index order, so a
// run is deterministic.
#include "blockflow/solvers/fast_serial_vector.h"

#include <nvector/nvector_serial.h>
#include <sundials/sundials_nvector.h>
#include <sundials/sundials_types.h>

#include <cmath>

namespace blockflow::sundials {
namespace {

using Real = realtype;
using Index = sunindextype;

Index Length(N_Vector v) { return NV_LENGTH_S(v); }
Real* Data(N_Vector v) { return NV_DATA_S(v); }

// --- Element-wise operations -------------------------------------------

// z_i = a x_i + b y_i
void LinearSum(Real a, N_Vector x, Real b, N_Vector y, N_Vector z) {
  const Index n = Length(x);
  const Real* xd = Data(x);
  const Real* yd = Data(y);
  Real* zd = Data(z);
  for (Index i = 0; i < n; i++) zd[i] = a * xd[i] + b * yd[i];
}

// z_i = c
void Const(Real c, N_Vector z) {
  const Index n = Length(z);
  Real* zd = Data(z);
  for (Index i = 0; i < n; i++) zd[i] = c;
}

// z_i = x_i y_i
void Prod(N_Vector x, N_Vector y, N_Vector z) {
  const Index n = Length(x);
  const Real* xd = Data(x);
  const Real* yd = Data(y);
  Real* zd = Data(z);
  for (Index i = 0; i < n; i++) zd[i] = xd[i] * yd[i];
}

// z_i = x_i / y_i
void Div(N_Vector x, N_Vector y, N_Vector z) {
  const Index n = Length(x);
  const Real* xd = Data(x);
  const Real* yd = Data(y);
  Real* zd = Data(z);
  for (Index i = 0; i < n; i++) zd[i] = xd[i] / yd[i];
}

// z_i = c x_i
void Scale(Real c, N_Vector x, N_Vector z) {
  const Index n = Length(x);
  const Real* xd = Data(x);
  Real* zd = Data(z);
  for (Index i = 0; i < n; i++) zd[i] = c * xd[i];
}

// z_i = |x_i|
void Abs(N_Vector x, N_Vector z) {
  const Index n = Length(x);
  const Real* xd = Data(x);
  Real* zd = Data(z);
  for (Index i = 0; i < n; i++) zd[i] = std::abs(xd[i]);
}

// z_i = 1 / x_i
void Inv(N_Vector x, N_Vector z) {
  const Index n = Length(x);
  const Real* xd = Data(x);
  Real* zd = Data(z);
  for (Index i = 0; i < n; i++) zd[i] = 1.0 / xd[i];
}

// z_i = x_i + b
void AddConst(N_Vector x, Real b, N_Vector z) {
  const Index n = Length(x);
  const Real* xd = Data(x);
  Real* zd = Data(z);
  for (Index i = 0; i < n; i++) zd[i] = xd[i] + b;
}

// z_i = 1 if |x_i| >= c, else 0
void Compare(Real c, N_Vector x, N_Vector z) {
  const Index n = Length(x);
  const Real* xd = Data(x);
  Real* zd = Data(z);
  for (Index i = 0; i < n; i++) zd[i] = std::abs(xd[i]) >= c ? 1.0 : 0.0;
}

// z_i = 1 / x_i where x_i != 0; true if every x_i is nonzero. An entry
// whose x_i is zero has no inverse and is left as it was.
booleantype InvTest(N_Vector x, N_Vector z) {
  const Index n = Length(x);
  const Real* xd = Data(x);
  Real* zd = Data(z);
  bool all_nonzero = true;
  for (Index i = 0; i < n; i++) {
    if (xd[i] == 0.0)
      all_nonzero = false;
    else
      zd[i] = 1.0 / xd[i];
  }
  return all_nonzero ? SUNTRUE : SUNFALSE;
}

// Constraint c_i on x_i: 2 means x_i > 0, 1 means x_i >= 0, -1 means
// x_i <= 0, -2 means x_i < 0, 0 means none. m_i = 1 where x_i violates its
// constraint, else 0; true if no entry violates it.
booleantype ConstrMask(N_Vector c, N_Vector x, N_Vector m) {
  const Index n = Length(x);
  const Real* cd = Data(c);
  const Real* xd = Data(x);
  Real* md = Data(m);
  bool none_violated = true;
  for (Index i = 0; i < n; i++) {
    bool ok = true;
    if (cd[i] == 2.0)
      ok = xd[i] > 0.0;
    else if (cd[i] == 1.0)
      ok = xd[i] >= 0.0;
    else if (cd[i] == -1.0)
      ok = xd[i] <= 0.0;
    else if (cd[i] == -2.0)
      ok = xd[i] < 0.0;
    md[i] = ok ? 0.0 : 1.0;
    if (!ok) none_violated = false;
  }
  return none_violated ? SUNTRUE : SUNFALSE;
}

// --- Reductions ------------------------------------------------------------

// sum x_i y_i
Real DotProd(N_Vector x, N_Vector y) {
  const Index n = Length(x);
  const Real* xd = Data(x);
  const Real* yd = Data(y);
  Real sum = 0.0;
  for (Index i = 0; i < n; i++) sum += xd[i] * yd[i];
  return sum;
}

// max |x_i| (0 for an empty vector)
Real MaxNorm(N_Vector x) {
  const Index n = Length(x);
  const Real* xd = Data(x);
  Real max = 0.0;
  for (Index i = 0; i < n; i++) max = std::fmax(max, std::abs(xd[i]));
  return max;
}

// min x_i (BIG_REAL for an empty vector)
Real Min(N_Vector x) {
  const Index n = Length(x);
  const Real* xd = Data(x);
  Real min = BIG_REAL;
  for (Index i = 0; i < n; i++)
    if (xd[i] < min) min = xd[i];
  return min;
}

// sum |x_i|
Real L1Norm(N_Vector x) {
  const Index n = Length(x);
  const Real* xd = Data(x);
  Real sum = 0.0;
  for (Index i = 0; i < n; i++) sum += std::abs(xd[i]);
  return sum;
}

// sum (x_i w_i)^2
Real WSqrSum(N_Vector x, N_Vector w) {
  const Index n = Length(x);
  const Real* xd = Data(x);
  const Real* wd = Data(w);
  Real sum = 0.0;
  for (Index i = 0; i < n; i++) {
    const Real p = xd[i] * wd[i];
    sum += p * p;
  }
  return sum;
}

// sum over id_i > 0 of (x_i w_i)^2
Real WSqrSumMask(N_Vector x, N_Vector w, N_Vector id) {
  const Index n = Length(x);
  const Real* xd = Data(x);
  const Real* wd = Data(w);
  const Real* idd = Data(id);
  Real sum = 0.0;
  for (Index i = 0; i < n; i++) {
    if (idd[i] > 0.0) {
      const Real p = xd[i] * wd[i];
      sum += p * p;
    }
  }
  return sum;
}

// sqrt(sum (x_i w_i)^2 / n)
Real WrmsNorm(N_Vector x, N_Vector w) {
  return std::sqrt(WSqrSum(x, w) / static_cast<Real>(Length(x)));
}

// sqrt(sum over id_i > 0 of (x_i w_i)^2 / n)
Real WrmsNormMask(N_Vector x, N_Vector w, N_Vector id) {
  return std::sqrt(WSqrSumMask(x, w, id) / static_cast<Real>(Length(x)));
}

// sqrt(sum (x_i w_i)^2)
Real WL2Norm(N_Vector x, N_Vector w) { return std::sqrt(WSqrSum(x, w)); }

// min over denom_i != 0 of num_i / denom_i; BIG_REAL if every denominator
// is zero.
Real MinQuotient(N_Vector num, N_Vector denom) {
  const Index n = Length(num);
  const Real* nd = Data(num);
  const Real* dd = Data(denom);
  Real min = BIG_REAL;
  for (Index i = 0; i < n; i++) {
    if (dd[i] == 0.0) continue;
    const Real q = nd[i] / dd[i];
    if (q < min) min = q;
  }
  return min;
}

// --- Fused operations ------------------------------------------------------

// z = sum_j c_j X_j
int LinearCombination(int nvec, Real* c, N_Vector* X, N_Vector z) {
  if (nvec < 1) return -1;
  const Index n = Length(z);
  Real* zd = Data(z);
  for (Index i = 0; i < n; i++) {
    Real sum = c[0] * Data(X[0])[i];
    for (int j = 1; j < nvec; j++) sum += c[j] * Data(X[j])[i];
    zd[i] = sum;
  }
  return 0;
}

// Z_j = a_j x + Y_j
int ScaleAddMulti(int nvec, Real* a, N_Vector x, N_Vector* Y, N_Vector* Z) {
  if (nvec < 1) return -1;
  const Index n = Length(x);
  const Real* xd = Data(x);
  for (Index i = 0; i < n; i++) {
    const Real xi = xd[i];
    for (int j = 0; j < nvec; j++) Data(Z[j])[i] = a[j] * xi + Data(Y[j])[i];
  }
  return 0;
}

// d_j = x . Y_j
int DotProdMulti(int nvec, N_Vector x, N_Vector* Y, Real* d) {
  if (nvec < 1) return -1;
  for (int j = 0; j < nvec; j++) d[j] = DotProd(x, Y[j]);
  return 0;
}

// --- Vector-array operations -----------------------------------------------

// Z_j = a X_j + b Y_j
int LinearSumVectorArray(int nvec, Real a, N_Vector* X, Real b, N_Vector* Y, N_Vector* Z) {
  if (nvec < 1) return -1;
  for (int j = 0; j < nvec; j++) LinearSum(a, X[j], b, Y[j], Z[j]);
  return 0;
}

// Z_j = c_j X_j
int ScaleVectorArray(int nvec, Real* c, N_Vector* X, N_Vector* Z) {
  if (nvec < 1) return -1;
  for (int j = 0; j < nvec; j++) Scale(c[j], X[j], Z[j]);
  return 0;
}

// Z_j,i = c
int ConstVectorArray(int nvec, Real c, N_Vector* Z) {
  if (nvec < 1) return -1;
  for (int j = 0; j < nvec; j++) Const(c, Z[j]);
  return 0;
}

// m_j = wrms(X_j, W_j)
int WrmsNormVectorArray(int nvec, N_Vector* X, N_Vector* W, Real* m) {
  if (nvec < 1) return -1;
  for (int j = 0; j < nvec; j++) m[j] = WrmsNorm(X[j], W[j]);
  return 0;
}

// m_j = wrms(X_j, W_j) over id > 0
int WrmsNormMaskVectorArray(int nvec, N_Vector* X, N_Vector* W, N_Vector id, Real* m) {
  if (nvec < 1) return -1;
  for (int j = 0; j < nvec; j++) m[j] = WrmsNormMask(X[j], W[j], id);
  return 0;
}

// Z[j][k] = a_j X[k] + Y[j][k], k < nvec, j < nsum
int ScaleAddMultiVectorArray(int nvec, int nsum, Real* a, N_Vector* X, N_Vector** Y, N_Vector** Z) {
  if (nvec < 1 || nsum < 1) return -1;
  for (int k = 0; k < nvec; k++) {
    const Index n = Length(X[k]);
    const Real* xd = Data(X[k]);
    for (Index i = 0; i < n; i++) {
      const Real xi = xd[i];
      for (int j = 0; j < nsum; j++) Data(Z[j][k])[i] = a[j] * xi + Data(Y[j][k])[i];
    }
  }
  return 0;
}

// Z[k] = sum_j c_j X[j][k], k < nvec, j < nsum
int LinearCombinationVectorArray(int nvec, int nsum, Real* c, N_Vector** X, N_Vector* Z) {
  if (nvec < 1 || nsum < 1) return -1;
  for (int k = 0; k < nvec; k++) {
    const Index n = Length(Z[k]);
    Real* zd = Data(Z[k]);
    for (Index i = 0; i < n; i++) {
      Real sum = c[0] * Data(X[0][k])[i];
      for (int j = 1; j < nsum; j++) sum += c[j] * Data(X[j][k])[i];
      zd[i] = sum;
    }
  }
  return 0;
}

}  // namespace

void UseFastSerialOps(_generic_N_Vector* v) {
  N_Vector_Ops ops = v->ops;
  ops->nvlinearsum = LinearSum;
  ops->nvconst = Const;
  ops->nvprod = Prod;
  ops->nvdiv = Div;
  ops->nvscale = Scale;
  ops->nvabs = Abs;
  ops->nvinv = Inv;
  ops->nvaddconst = AddConst;
  ops->nvdotprod = DotProd;
  ops->nvmaxnorm = MaxNorm;
  ops->nvwrmsnorm = WrmsNorm;
  ops->nvwrmsnormmask = WrmsNormMask;
  ops->nvmin = Min;
  ops->nvwl2norm = WL2Norm;
  ops->nvl1norm = L1Norm;
  ops->nvcompare = Compare;
  ops->nvinvtest = InvTest;
  ops->nvconstrmask = ConstrMask;
  ops->nvminquotient = MinQuotient;

  ops->nvlinearcombination = LinearCombination;
  ops->nvscaleaddmulti = ScaleAddMulti;
  ops->nvdotprodmulti = DotProdMulti;

  ops->nvlinearsumvectorarray = LinearSumVectorArray;
  ops->nvscalevectorarray = ScaleVectorArray;
  ops->nvconstvectorarray = ConstVectorArray;
  ops->nvwrmsnormvectorarray = WrmsNormVectorArray;
  ops->nvwrmsnormmaskvectorarray = WrmsNormMaskVectorArray;
  ops->nvscaleaddmultivectorarray = ScaleAddMultiVectorArray;
  ops->nvlinearcombinationvectorarray = LinearCombinationVectorArray;

  // In a serial vector the local reductions are the whole ones.
  ops->nvdotprodlocal = DotProd;
  ops->nvmaxnormlocal = MaxNorm;
  ops->nvminlocal = Min;
  ops->nvl1normlocal = L1Norm;
  ops->nvinvtestlocal = InvTest;
  ops->nvconstrmasklocal = ConstrMask;
  ops->nvminquotientlocal = MinQuotient;
  ops->nvwsqrsumlocal = WSqrSum;
  ops->nvwsqrsummasklocal = WSqrSumMask;
  ops->nvdotprodmultilocal = DotProdMulti;
}

}  // namespace blockflow::sundials
