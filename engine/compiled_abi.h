// What the engine and a compiled diagram's library share (docs/compiled.md):
// the frame a compiled schedule reads and writes, and the names and version
// of the library's entry points. The code generator copies this header's
// text into every generated file, so that both sides are compiled from one
// declaration; it includes nothing, and holds only plain C types.
#pragma once

// Changes whenever the frame or an entry point's signature changes; a
// library built for another version is refused.
#define BLOCKFLOW_COMPILED_ABI 3

// One simulator's buffers, at the offsets the diagram fixed.
struct BlockflowFrame {
  double* outputs;                 // every output port (Diagram::OutputOffset), and the zero region
  const double* parameters;        // every parameter value (Diagram::ParameterOffset)
  const double* constants;         // every run constant (BlockLayout::k_offset)
  const double* discrete_states;   // (BlockLayout::xd_offset)
  const double* modes;             // (BlockLayout::mode_offset)
  const char* group_active;        // per conditional subsystem: 1 while it runs
  void* simulator;                 // handed back to `interpret`
  // Runs call `call` of the schedule through the interpreter (a block with
  // no compiled form); may throw.
  void (*interpret)(void* simulator, int call, double t, const double* x, double* xdot);
};

// The entry points (extern "C"):
//   int         blockflow_compiled_abi(void);         BLOCKFLOW_COMPILED_ABI
//   const char* blockflow_compiled_key(void);         the key of the source it was made from
//   void        blockflow_compiled_rhs(const BlockflowFrame*, double t,
//                                      const double* x, double* xdot);
//               one right-hand-side evaluation: the schedule's outputs in
//               order, and each block's derivatives.
//   long        blockflow_compiled_ode4(const BlockflowFrame*, double t0, double h,
//                                       long steps, double* x, double* work,
//                                       bool (*after_step)(void*, double t, const double* x),
//                                       void* context, int* stopped);
//               `steps` classical Runge-Kutta steps of h from t0 (the
//               expressions of ode4's integrator, in its order), x advanced
//               in place, `work` 6 n doubles; after each step but the last,
//               when after_step is not null and says so, it stops there and
//               sets *stopped. Returns the steps taken: fewer when it
//               stopped, or when the next step's new state is not all finite
//               (that step is not taken, for the integrator to take and
//               report).
