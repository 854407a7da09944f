// Compiled kernels for SUNDIALS' serial vector.
//
// Debian's libsundials_nvecserial 6.4.1 is built without optimisation, and
// ARKODE's explicit methods spend much of their time in its loops.
// UseFastSerialOps points the operations table of a serial vector at this
// project's own kernels (fast_serial_vector.cc), compiled with the project.
//
// The kernels are ours, written from the operations' documented
// definitions (the SUNDIALS user guide's N_Vector chapter: N_VLinearSum is
// z_i = a x_i + b y_i, N_VWrmsNorm is sqrt(sum (x_i w_i)^2 / n), ...), as
// plain element-wise loops. Their results equal the library's up to
// rounding, not bit for bit (tests/solvers/fast_serial_vector_test.cc
// compares every kernel with the library's within a few ulp, and exactly
// where the result is exact). A run stays deterministic: the same inputs
// give the same bits.
//
// The fused and vector-array operations are installed as well, as
// N_VEnableFusedOps_Serial(v, SUNTRUE) would do with the library's.
// N_VClone copies the table, so every vector that ARKODE clones from the
// one it is given has these kernels too.
//
// Like the integrators' headers, this one names SUNDIALS' types by their
// forward declarations only.
#pragma once

struct _generic_N_Vector;

namespace blockflow::sundials {

// Points the operations of `v`, a serial vector (N_VNew_Serial), at this
// file's kernels, fused and vector-array operations included. The vector's
// data, length and the remaining operations (clone, destroy, array pointer,
// buffers, printing) are the library's.
void UseFastSerialOps(_generic_N_Vector* v);

}  // namespace blockflow::sundials
