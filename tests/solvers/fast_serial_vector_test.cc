// UseFastSerialOps (solvers/fast_serial_vector.h): every kernel against
// SUNDIALS' own N_VXxx_Serial on the same seeded random vectors, with
// special coefficients (1, -1, 0, a == b, a == -b) and aliasing of outputs
// and inputs (z == x, z == y, X[k] == z, Y == Z). Our kernels are written
// from the operations' definitions, so a result that takes several
// roundings must agree with the library's within a few ulp,
// |a - b| <= 1e-14 max(1, |b|); a result that is exact (constants,
// comparisons, masks, absolute values, single products, quotients and
// scalings, the operations' return codes) must be the same bits. And the
// vectors that SUNDIALS clones from a vector with these kernels have them
// too, ARKODE's internal ones included.
#include "blockflow/solvers/fast_serial_vector.h"

#include <arkode/arkode_erkstep.h>
#include <gtest/gtest.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <vector>

namespace blockflow {
namespace {

constexpr int kLength = 23;  // odd, so that a vectorised loop has a tail
constexpr int kVectors = 8;

// One operation on vectors v[0..kVectors) through an operations table; the
// scalars it returns go to `out`.
using Ops = _generic_N_Vector_Ops;
using Case = std::function<void(const Ops& ops, N_Vector* v, std::vector<double>& out)>;

class FastSerialVectorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(SUNContext_Create(nullptr, &ctx_), 0);
    for (int k = 0; k < kVectors; k++) {
      library_[k] = N_VNew_Serial(kLength, ctx_);
      fast_[k] = N_VNew_Serial(kLength, ctx_);
      ASSERT_EQ(N_VEnableFusedOps_Serial(library_[k], SUNTRUE), 0);
      sundials::UseFastSerialOps(fast_[k]);
    }
    // The library's table, as N_VNew_Serial and N_VEnableFusedOps_Serial
    // set it, and ours.
    library_ops_ = *library_[0]->ops;
    fast_ops_ = *fast_[0]->ops;
  }
  void TearDown() override {
    for (int k = 0; k < kVectors; k++) {
      N_VDestroy(library_[k]);
      N_VDestroy(fast_[k]);
    }
    SUNContext_Free(&ctx_);
  }

  // Fills both sets with the same values: uniform in [-2, 2], and with
  // `zeros` every fifth entry of each vector 0.
  void Fill(unsigned seed, bool zeros) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> value(-2.0, 2.0);
    for (int k = 0; k < kVectors; k++) {
      for (int i = 0; i < kLength; i++) {
        double x = value(rng);
        if (zeros && (i + k) % 5 == 0) x = 0.0;
        NV_Ith_S(library_[k], i) = x;
        NV_Ith_S(fast_[k], i) = x;
      }
    }
  }

  // Runs `op` on both sets from the same values and expects the same
  // scalars and vectors: within the tolerance, or with `exact` the same bits.
  void ExpectSame(const std::string& what, const Case& op, bool zeros = false, bool exact = false) {
    for (unsigned seed : {1u, 2u, 3u}) {
      SCOPED_TRACE(what + ", seed " + std::to_string(seed));
      Fill(seed, zeros);
      std::vector<double> expected, actual;
      op(library_ops_, library_.data(), expected);
      op(fast_ops_, fast_.data(), actual);
      ASSERT_EQ(expected.size(), actual.size());
      for (size_t i = 0; i < expected.size(); i++)
        EXPECT_TRUE(Agree(actual[i], expected[i], exact))
            << "scalar " << i << ": " << actual[i] << " vs the library's " << expected[i];
      for (int k = 0; k < kVectors; k++)
        for (int i = 0; i < kLength; i++)
          EXPECT_TRUE(Agree(NV_Ith_S(fast_[k], i), NV_Ith_S(library_[k], i), exact))
              << "v[" << k << "][" << i << "]: " << NV_Ith_S(fast_[k], i) << " vs the library's "
              << NV_Ith_S(library_[k], i);
    }
  }

  // Ours `a` against the library's `b`. NaN agrees with NaN (0/0 in div).
  static bool Agree(double a, double b, bool exact) {
    if (a == b) return !exact || std::signbit(a) == std::signbit(b);
    if (std::isnan(a) && std::isnan(b)) return true;
    return !exact && std::isfinite(b) && std::abs(a - b) <= 1e-14 * std::max(1.0, std::abs(b));
  }
  // The same bits.
  void ExpectExact(const std::string& what, const Case& op, bool zeros = false) {
    ExpectSame(what, op, zeros, /* exact = */ true);
  }

  SUNContext ctx_ = nullptr;
  std::array<N_Vector, kVectors> library_{};
  std::array<N_Vector, kVectors> fast_{};
  Ops library_ops_, fast_ops_;
};

// Special and ordinary coefficients.
const std::vector<double> kCoefficients = {1.0, -1.0, 0.0, 2.5, -2.5, 0.3, -0.7};

TEST_F(FastSerialVectorTest, InstallsEveryOperationItReplaces) {
  EXPECT_NE(fast_ops_.nvlinearsum, library_ops_.nvlinearsum);
  EXPECT_NE(fast_ops_.nvlinearcombination, library_ops_.nvlinearcombination);
  EXPECT_NE(fast_ops_.nvwsqrsumlocal, library_ops_.nvwsqrsumlocal);
  EXPECT_NE(fast_ops_.nvlinearcombinationvectorarray, nullptr);
  EXPECT_NE(fast_ops_.nvscaleaddmultivectorarray, nullptr);
  // What it leaves to the library.
  EXPECT_EQ(fast_ops_.nvclone, library_ops_.nvclone);
  EXPECT_EQ(fast_ops_.nvdestroy, library_ops_.nvdestroy);
  EXPECT_EQ(fast_ops_.nvgetarraypointer, library_ops_.nvgetarraypointer);
}

TEST_F(FastSerialVectorTest, LinearSumMatchesTheLibraryInEveryBranchAndAliasing) {
  for (double a : kCoefficients) {
    for (double b : kCoefficients) {
      const std::string ab = "a " + std::to_string(a) + " b " + std::to_string(b);
      ExpectSame("z apart, " + ab, [=](const Ops& o, N_Vector* v, auto&) { o.nvlinearsum(a, v[0], b, v[1], v[2]); });
      ExpectSame("z == x, " + ab, [=](const Ops& o, N_Vector* v, auto&) { o.nvlinearsum(a, v[0], b, v[1], v[0]); });
      ExpectSame("z == y, " + ab, [=](const Ops& o, N_Vector* v, auto&) { o.nvlinearsum(a, v[0], b, v[1], v[1]); });
      ExpectSame("x == y == z, " + ab,
                 [=](const Ops& o, N_Vector* v, auto&) { o.nvlinearsum(a, v[0], b, v[0], v[0]); });
    }
  }
}

TEST_F(FastSerialVectorTest, ElementwiseOperationsMatchTheLibrary) {
  for (double c : kCoefficients) {
    ExpectExact("const", [=](const Ops& o, N_Vector* v, auto&) { o.nvconst(c, v[0]); });
    ExpectExact("scale", [=](const Ops& o, N_Vector* v, auto&) { o.nvscale(c, v[0], v[1]); });
    ExpectExact("scale in place", [=](const Ops& o, N_Vector* v, auto&) { o.nvscale(c, v[0], v[0]); });
    ExpectSame("addconst", [=](const Ops& o, N_Vector* v, auto&) { o.nvaddconst(v[0], c, v[1]); });
    ExpectSame("addconst in place", [=](const Ops& o, N_Vector* v, auto&) { o.nvaddconst(v[0], c, v[0]); });
    ExpectExact("compare", [=](const Ops& o, N_Vector* v, auto&) { o.nvcompare(std::abs(c), v[0], v[1]); });
  }
  ExpectExact("prod", [](const Ops& o, N_Vector* v, auto&) { o.nvprod(v[0], v[1], v[2]); });
  ExpectExact("prod in place", [](const Ops& o, N_Vector* v, auto&) { o.nvprod(v[0], v[1], v[0]); });
  ExpectExact("div", [](const Ops& o, N_Vector* v, auto&) { o.nvdiv(v[0], v[1], v[2]); });
  ExpectExact("div in place", [](const Ops& o, N_Vector* v, auto&) { o.nvdiv(v[0], v[1], v[1]); });
  ExpectExact("abs", [](const Ops& o, N_Vector* v, auto&) { o.nvabs(v[0], v[1]); });
  ExpectExact("inv", [](const Ops& o, N_Vector* v, auto&) { o.nvinv(v[0], v[1]); });
  ExpectExact("invtest", [](const Ops& o, N_Vector* v, auto& out) {
    out.push_back(o.nvinvtest(v[0], v[1]));
    out.push_back(o.nvinvtestlocal(v[2], v[3]));
  }, /* zeros = */ true);
  ExpectExact("invtest without zeros", [](const Ops& o, N_Vector* v, auto& out) {
    out.push_back(o.nvinvtest(v[0], v[1]));
  });
  // Constraints c in {0, +-1, +-2}.
  ExpectExact("constrmask", [](const Ops& o, N_Vector* v, auto& out) {
    for (int i = 0; i < kLength; i++) NV_Ith_S(v[0], i) = static_cast<double>(i % 5 - 2);
    out.push_back(o.nvconstrmask(v[0], v[1], v[2]));
    out.push_back(o.nvconstrmasklocal(v[0], v[1], v[3]));
    N_VAbs_Serial(v[1], v[4]);
    out.push_back(o.nvconstrmask(v[0], v[4], v[5]));  // no violation
  }, /* zeros = */ true);
}

TEST_F(FastSerialVectorTest, ReductionsMatchTheLibrary) {
  for (bool zeros : {false, true}) {
    ExpectSame("reductions", [](const Ops& o, N_Vector* v, auto& out) {
      out.push_back(o.nvdotprod(v[0], v[1]));
      out.push_back(o.nvdotprod(v[0], v[0]));
      out.push_back(o.nvmaxnorm(v[0]));
      out.push_back(o.nvwrmsnorm(v[0], v[1]));
      out.push_back(o.nvwrmsnormmask(v[0], v[1], v[2]));
      out.push_back(o.nvmin(v[0]));
      out.push_back(o.nvwl2norm(v[0], v[1]));
      out.push_back(o.nvl1norm(v[0]));
      out.push_back(o.nvminquotient(v[0], v[1]));
      out.push_back(o.nvdotprodlocal(v[2], v[3]));
      out.push_back(o.nvmaxnormlocal(v[2]));
      out.push_back(o.nvminlocal(v[2]));
      out.push_back(o.nvl1normlocal(v[2]));
      out.push_back(o.nvminquotientlocal(v[2], v[3]));
      out.push_back(o.nvwsqrsumlocal(v[2], v[3]));
      out.push_back(o.nvwsqrsummasklocal(v[2], v[3], v[4]));
      N_VConst_Serial(0.0, v[5]);
      out.push_back(o.nvminquotient(v[0], v[5]));  // no nonzero denominator
      out.push_back(o.nvwrmsnorm(v[5], v[1]));     // zero norm
    }, zeros);
  }
}

TEST_F(FastSerialVectorTest, FusedOperationsMatchTheLibrary) {
  for (double c0 : {1.0, 0.7, -1.0}) {
    for (int nvec = 1; nvec <= 5; nvec++) {
      const std::string n = "nvec " + std::to_string(nvec) + " c0 " + std::to_string(c0);
      auto combine = [=](int first, int z, int alias) {
        return [=](const Ops& o, N_Vector* v, auto& out) {
          std::vector<double> c = {c0, -0.3, 1.5, 1.0, -2.25};
          std::vector<N_Vector> x(v + first, v + first + nvec);
          if (alias >= 0 && alias < nvec) x[alias] = v[z];
          out.push_back(o.nvlinearcombination(nvec, c.data(), x.data(), v[z]));
        };
      };
      ExpectSame("linearcombination z apart, " + n, combine(0, 7, -1));
      ExpectSame("linearcombination z == X[0], " + n, combine(0, 0, -1));
      // z == X[k] for k > 0 is checked against the definition below: the
      // library's result there is not z = sum c_j X_j.
      ExpectSame("scaleaddmulti, " + n, [=](const Ops& o, N_Vector* v, auto& out) {
        std::vector<double> a = {c0, -0.3, 1.5, 1.0, -2.25};
        std::vector<N_Vector> y(v + 1, v + 1 + nvec);
        std::vector<N_Vector> z(v + 2, v + 2 + nvec);
        out.push_back(o.nvscaleaddmulti(nvec, a.data(), v[0], y.data(), z.data()));
        out.push_back(o.nvscaleaddmulti(nvec, a.data(), v[0], y.data(), y.data()));
      });
      ExpectSame("dotprodmulti, " + n, [=](const Ops& o, N_Vector* v, auto& out) {
        std::vector<N_Vector> y(v, v + nvec);
        std::vector<double> dots(nvec);
        out.push_back(o.nvdotprodmulti(nvec, v[7], y.data(), dots.data()));
        out.insert(out.end(), dots.begin(), dots.end());
        out.push_back(o.nvdotprodmultilocal(nvec, v[6], y.data(), dots.data()));
        out.insert(out.end(), dots.begin(), dots.end());
      });
    }
  }
}

TEST_F(FastSerialVectorTest, VectorArrayOperationsMatchTheLibrary) {
  for (int nvec : {1, 2}) {
    const std::string n = "nvec " + std::to_string(nvec);
    // Arrays X = v[0..), Y = v[2..), Z = v[4..).
    auto arrays = [nvec](N_Vector* v) {
      return std::array<std::vector<N_Vector>, 3>{std::vector<N_Vector>(v, v + nvec),
                                                  std::vector<N_Vector>(v + 2, v + 2 + nvec),
                                                  std::vector<N_Vector>(v + 4, v + 4 + nvec)};
    };
    for (double a : kCoefficients) {
      for (double b : kCoefficients) {
        ExpectSame("linearsumvectorarray, " + n, [=](const Ops& o, N_Vector* v, auto& out) {
          auto [x, y, z] = arrays(v);
          out.push_back(o.nvlinearsumvectorarray(nvec, a, x.data(), b, y.data(), z.data()));
          out.push_back(o.nvlinearsumvectorarray(nvec, a, x.data(), b, y.data(), x.data()));
          out.push_back(o.nvlinearsumvectorarray(nvec, a, x.data(), b, y.data(), y.data()));
        });
      }
    }
    ExpectSame("scale, const and norms of arrays, " + n, [=](const Ops& o, N_Vector* v, auto& out) {
      auto [x, y, z] = arrays(v);
      std::vector<double> c = {1.0, -0.3};
      out.push_back(o.nvscalevectorarray(nvec, c.data(), x.data(), z.data()));
      c = {-1.0, 2.5};
      out.push_back(o.nvscalevectorarray(nvec, c.data(), y.data(), y.data()));
      std::vector<double> norms(nvec);
      out.push_back(o.nvwrmsnormvectorarray(nvec, x.data(), y.data(), norms.data()));
      out.insert(out.end(), norms.begin(), norms.end());
      out.push_back(o.nvwrmsnormmaskvectorarray(nvec, x.data(), y.data(), v[6], norms.data()));
      out.insert(out.end(), norms.begin(), norms.end());
      out.push_back(o.nvconstvectorarray(nvec, 0.25, z.data()));
    });
    for (int nsum : {1, 2, 3}) {
      const std::string ns = n + " nsum " + std::to_string(nsum);
      for (double c0 : {1.0, 0.7}) {
        // nsum arrays of nvec vectors, all distinct: v[0..nvec*nsum) with
        // nvec * nsum <= 6, and Z apart at v[6..).
        auto build = [=](N_Vector* v) {
          std::vector<std::vector<N_Vector>> arrays_of(nsum);
          for (int i = 0; i < nsum; i++) arrays_of[i].assign(v + i * nvec, v + (i + 1) * nvec);
          return arrays_of;
        };
        ExpectSame("linearcombinationvectorarray, " + ns, [=](const Ops& o, N_Vector* v, auto& out) {
          std::vector<double> c = {c0, -0.3, 1.5};
          auto xs = build(v);
          std::vector<N_Vector*> x;
          for (auto& a : xs) x.push_back(a.data());
          std::vector<N_Vector> z(v + 6, v + 6 + nvec);
          out.push_back(o.nvlinearcombinationvectorarray(nvec, nsum, c.data(), x.data(), z.data()));
          // Z is X[0], the same array.
          out.push_back(o.nvlinearcombinationvectorarray(nvec, nsum, c.data(), x.data(), x[0]));
          // Z holds X[0]'s vectors in an array of its own.
          std::vector<N_Vector> z0 = xs[0];
          out.push_back(o.nvlinearcombinationvectorarray(nvec, nsum, c.data(), x.data(), z0.data()));
        });
        ExpectSame("scaleaddmultivectorarray, " + ns, [=](const Ops& o, N_Vector* v, auto& out) {
          std::vector<double> a = {c0, -0.3, 1.5};
          std::vector<N_Vector> x(v + 6, v + 6 + nvec);
          auto ys = build(v);
          std::vector<N_Vector*> y;
          for (auto& arr : ys) y.push_back(arr.data());
          // Z == Y (the same arrays), then Z as copies of Y's arrays.
          out.push_back(o.nvscaleaddmultivectorarray(nvec, nsum, a.data(), x.data(), y.data(), y.data()));
          auto zs = ys;
          std::vector<N_Vector*> z;
          for (auto& arr : zs) z.push_back(arr.data());
          out.push_back(o.nvscaleaddmultivectorarray(nvec, nsum, a.data(), x.data(), y.data(), z.data()));
        });
      }
    }
  }
}

// z == X[2]: ours reads every X_j[i] before it writes z[i], so the result
// is the definition, z = sum_j c_j X_j with X_2 as it was on entry.
TEST_F(FastSerialVectorTest, LinearCombinationIntoALaterInputIsTheDefinition) {
  const std::vector<double> c = {0.7, -0.3, 1.5, 1.0, -2.25};
  for (int nvec = 3; nvec <= 5; nvec++) {
    SCOPED_TRACE("nvec " + std::to_string(nvec));
    Fill(4, false);
    std::vector<N_Vector> x(fast_.begin(), fast_.begin() + nvec);
    std::vector<std::vector<double>> before(nvec, std::vector<double>(kLength));
    for (int j = 0; j < nvec; j++)
      for (int i = 0; i < kLength; i++) before[j][i] = NV_Ith_S(x[j], i);
    ASSERT_EQ(fast_ops_.nvlinearcombination(nvec, const_cast<double*>(c.data()), x.data(), x[2]), 0);
    for (int i = 0; i < kLength; i++) {
      double expected = 0.0;
      for (int j = 0; j < nvec; j++) expected += c[j] * before[j][i];
      EXPECT_TRUE(Agree(NV_Ith_S(x[2], i), expected, false)) << i;
    }
  }
}

// The right-hand side of y' = -y that records whether ERKStep's vectors
// have the fast kernels.
struct Probe {
  const Ops* fast = nullptr;
  int calls = 0;
  int calls_with_fast_vectors = 0;
};

int DecayWithProbe(double, N_Vector y, N_Vector ydot, void* data) {
  auto* probe = static_cast<Probe*>(data);
  probe->calls++;
  if (y->ops->nvlinearcombination == probe->fast->nvlinearcombination &&
      ydot->ops->nvlinearcombination == probe->fast->nvlinearcombination &&
      y->ops->nvwsqrsumlocal == probe->fast->nvwsqrsumlocal &&
      ydot->ops->nvlinearsum == probe->fast->nvlinearsum)
    probe->calls_with_fast_vectors++;
  N_VScale(-1.0, y, ydot);
  return 0;
}

TEST_F(FastSerialVectorTest, ClonesAndErkStepsInternalVectorsHaveTheKernels) {
  N_Vector clone = N_VClone(fast_[0]);
  EXPECT_EQ(clone->ops->nvlinearsum, fast_ops_.nvlinearsum);
  EXPECT_EQ(clone->ops->nvlinearcombinationvectorarray, fast_ops_.nvlinearcombinationvectorarray);
  N_VDestroy(clone);

  N_VConst(1.0, fast_[0]);
  void* mem = ERKStepCreate(&DecayWithProbe, 0.0, fast_[0], ctx_);
  ASSERT_NE(mem, nullptr);
  Probe probe;
  probe.fast = &fast_ops_;
  ASSERT_EQ(ERKStepSetUserData(mem, &probe), 0);
  ASSERT_EQ(ERKStepSetTableNum(mem, ARKODE_DORMAND_PRINCE_7_4_5), 0);
  double t = 0.0;
  ASSERT_GE(ERKStepEvolve(mem, 1.0, fast_[0], &t, ARK_NORMAL), 0);
  ERKStepFree(&mem);
  EXPECT_GT(probe.calls, 0);
  EXPECT_EQ(probe.calls_with_fast_vectors, probe.calls);
  EXPECT_NEAR(NV_Ith_S(fast_[0], 0), std::exp(-1.0), 1e-5);
}

}  // namespace
}  // namespace blockflow
