// One major step allocates no memory in steady state: the global operator
// new is replaced here by one that counts calls.
#include <gtest/gtest.h>

#include <atomic>
#include <initializer_list>
#include <cstdlib>
#include <new>

#include "blockflow/blocks/register.h"
#include "blockflow/engine/load/loader.h"
#include "blockflow/engine/simulator.h"
#ifdef BLOCKFLOW_HAVE_HDF5
#include <filesystem>

#include "blockflow/engine/logs/hdf5_sink.h"
#endif

namespace {
std::atomic<long> g_allocations{0};
}

// Every replacement below pairs malloc with free; GCC cannot see that the
// replaced operator new is malloc-backed and warns about the pairing.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace blockflow {
namespace {

// `allocation_test --compiled` runs every case with compiled schedules
// (docs/compiled.md), which must allocate nothing either.
bool g_compiled = false;

// Counts allocations over `steps` major steps after a warm-up.
long AllocationsPerSteps(const std::string& yaml, SolverConfig::Type type, int steps,
                         long* crossings = nullptr) {
  BlockRegistry registry = BuiltinBlockRegistry();
  LoadedDiagram d = LoadDiagramFromString(yaml, "alloc.yaml", registry);
  d.options.solver.type = type;
  d.options.t_end = 1000.0;
  d.options.compiled = g_compiled;
  MemorySink sink(200000);
  Simulator sim(*d.diagram, d.options);
  sim.SetLog(d.log_signals, &sink);
  sim.Initialize();  // compiles the diagram when compiled
  if (g_compiled && d.diagram->num_continuous_states() > 0) EXPECT_NE(sim.compiled(), nullptr) << "not compiled";
  for (int i = 0; i < 20; ++i) sim.StepOnce();  // warm-up
  const long before = g_allocations.load();
  const long crossings_before = sim.solver_stats().zero_crossings;
  for (int i = 0; i < steps; ++i) sim.StepOnce();
  const long allocations = g_allocations.load() - before;
  if (crossings) *crossings = sim.solver_stats().zero_crossings - crossings_before;
  return allocations;
}

using Type = SolverConfig::Type;

// 500 major steps of `yaml` with each solver allocate nothing, and go
// through more than `min_crossings` zero crossings (so that the steps
// measured are the ones that handle events).
void ExpectNoAllocationsThroughCrossings(const std::string& yaml,
                                         std::initializer_list<Type> types,
                                         long min_crossings) {
  for (Type type : types) {
    long crossings = 0;
    EXPECT_EQ(AllocationsPerSteps(yaml, type, 500, &crossings), 0) << static_cast<int>(type);
    EXPECT_GT(crossings, min_crossings) << static_cast<int>(type);
  }
}

// A mixed continuous/discrete loop: a 50 Hz discrete gain controls a
// double integrator through a sum.
const char* kLoop = R"(
file_format: 1
blocks:
  ref:  {type: step, time: 0.1, final: 1}
  err:  {type: sum, signs: "+-"}
  law:  {type: gain, k: 2}
  hold: {type: zoh, sample_time: 0.02}
  int1: {type: integrator}
  int2: {type: integrator}
connections:
  - ref.y -> err.u0
  - int2.y -> err.u1
  - err.y -> hold.u
  - hold.y -> law.u
  - law.y -> int1.u
  - int1.y -> int2.u
log: [int2.y, law.y]
)";

TEST(AllocationTest, MajorStepWithCvodeAllocatesNothing) {
  EXPECT_EQ(AllocationsPerSteps(kLoop, SolverConfig::Type::kCvode, 500), 0);
}

// Zero crossings in steady state: a relay oscillator switching every
// 0.6 s, a saturation, a limited integrator and a continuous pid with
// output limits and clamping (and a discrete one), with their crossings
// located, settled and restarted from (no event log: its text grows).
const char* kCrossings = R"(
file_format: 1
log_dt: 0.05
blocks:
  r:   {type: relay, on_point: 0.3, off_point: -0.3, on_value: -1, off_value: 1}
  x:   {type: integrator}
  sat: {type: saturation, lower: -0.2, upper: 0.2}
  lim: {type: integrator, lower: -0.05, upper: 0.05}
  pid: {type: pid, P: 2, I: 5, D: 0.1, upper: 0.5, lower: -0.5, anti_windup: clamping}
  dpid: {type: pid, sample_time: 0.02, I: 1, D: 0.1, upper: 0.3, anti_windup: back_calculation,
         integrator_method: trapezoidal, filter_method: backward_euler}
connections:
  - x.y -> r.u
  - r.y -> x.u
  - x.y -> sat.u
  - sat.y -> lim.u
  - x.y -> pid.r
  - x.y -> dpid.r
log: [x.y, sat.y, lim.y, pid.u, dpid.u]
)";

TEST(AllocationTest, MajorStepsThroughZeroCrossingsAllocateNothing) {
  // 25 s: a relay switch every 0.6 s, and more
  ExpectNoAllocationsThroughCrossings(kCrossings, {Type::kOde45, Type::kOde15s, Type::kOde23tb, Type::kOde4},
                                      40);
}

// The nonlinear blocks of the general library, fed by a sine, with
// their outputs summed into an integrator.
const char* kNonlinear = R"(
file_format: 1
log_dt: 0.05
blocks:
  u:    {type: sine, amplitude: 2, frequency: 0.3}
  rate: {type: rate_limiter, rising: 1, falling: -1.5, sample_time: 0.02}
  q:    {type: quantizer, interval: 0.5}
  lash: {type: backlash, deadband: 0.3, sample_time: 0.02}
  f:    {type: coulomb_viscous_friction, offset: 0.2, gain: 0.5}
  ctl:  {type: sine, amplitude: 1.6, frequency: 0.2, bias: 2}
  s:    {type: multiport_switch, inputs: 3, out_of_range: clip, width: 1}
  sum:  {type: sum, signs: "+++++"}
  x:    {type: integrator}
connections:
  - u.y -> rate.u
  - rate.y -> sum.u0
  - u.y -> q.u
  - q.y -> sum.u1
  - u.y -> lash.u
  - lash.y -> sum.u2
  - u.y -> f.u
  - f.y -> sum.u3
  - ctl.y -> s.control
  - u.y -> s.u0
  - rate.y -> s.u1
  - q.y -> s.u2
  - s.y -> sum.u4
  - sum.y -> x.u
log: [x.y, rate.y, q.y, lash.y, f.y, s.y]
)";

TEST(AllocationTest, MajorStepsThroughTheNonlinearBlocksAllocateNothing) {
  // 25 s: quantizer levels, friction, switch
  ExpectNoAllocationsThroughCrossings(kNonlinear, {Type::kCvode, Type::kOde4}, 10);
}

// The sources of the general library, their time events included: a
// pulse train, a square wave and a sawtooth, a repeated held profile read
// from a file, a chirp, the clocks.
std::string SourcesDiagram() {
  return R"(
file_format: 1
log_dt: 0.05
blocks:
  pulse:  {type: pulse_generator, amplitude: 2, period: 0.3, width_percent: 25, delay: 0.01}
  square: {type: signal_generator, wave: square, frequency: 2.1}
  saw:    {type: signal_generator, wave: sawtooth, frequency: 1.3}
  data:   {type: from_csv, file: )" + std::string(BLOCKFLOW_SOURCE_DIR) +
         R"(/diagrams/examples/sources_profile.csv, interpolation: zoh, after: repeat}
  chirp:  {type: chirp, initial_frequency: 0.1, target_time: 10, target_frequency: 2}
  clock:  {type: clock}
  ticks:  {type: digital_clock, sample_time: 0.1}
  sum:    {type: sum, signs: "+++++++"}
  x:      {type: integrator}
connections:
  - pulse.y -> sum.u0
  - square.y -> sum.u1
  - saw.y -> sum.u2
  - data.y -> sum.u3
  - chirp.y -> sum.u4
  - clock.y -> sum.u5
  - ticks.y -> sum.u6
  - sum.y -> x.u
log: [x.y, pulse.y, data.y]
)";
}

TEST(AllocationTest, MajorStepsThroughTheSourcesTimeEventsAllocateNothing) {
  // 25 s of edges, flips and drops
  ExpectNoAllocationsThroughCrossings(SourcesDiagram(), {Type::kCvode, Type::kOde4}, 100);
}

TEST(AllocationTest, MajorStepWithRk4AllocatesNothing) {
  EXPECT_EQ(AllocationsPerSteps(kLoop, SolverConfig::Type::kOde4, 500), 0);
}

TEST(AllocationTest, MajorStepWithTheOtherFixedStepSolversAllocatesNothing) {
  using T = SolverConfig::Type;
  for (T type : {T::kOde1, T::kOde2, T::kOde3, T::kOde5, T::kOde8})
    EXPECT_EQ(AllocationsPerSteps(kLoop, type, 500), 0) << static_cast<int>(type);
}

// The plant chain of Figure 3, open loop: thrust and a 50 Hz torque command
// through the mixer, lagging rotors and the attitude plant.
const char* kPlantChain = R"(
file_format: 1
blocks:
  thrust: {type: constant, value: 18.8454}
  torque: {type: sine, width: 3, amplitude: [0.02, 0.01, 0.005], frequency: 0.5,
           sample_time: 0.02}
  mux:    {type: mux, widths: [1, 3]}
  mixer:  {type: mixer, omega_max: "1000 rad/s"}
  rotors: {type: rotors, tau_motor: 0.02, initial_omega: 434}
  plant:  {type: quadrotor_attitude, inertia_scale: [1.1, 0.9, 1.0]}
connections:
  - thrust.y -> mux.u0
  - torque.y -> mux.u1
  - mux.y -> mixer.U
  - mixer.omega -> rotors.omega
  - rotors.tau -> plant.tau
log: [plant.angles, plant.accel, rotors.U]
)";

TEST(AllocationTest, PlantChainMajorStepWithCvodeAllocatesNothing) {
  EXPECT_EQ(AllocationsPerSteps(kPlantChain, SolverConfig::Type::kCvode, 500), 0);
}

// The observers in the canonical loop: each estimate drives a 50 Hz law
// whose output is the observers' u (the discrete LESO reads its gains and
// computes exp(-omega_o Ts) at every hit).
const char* kObservers = R"(
file_format: 1
blocks:
  leso:  {type: leso, omega_o: 40, b: 10}
  dleso: {type: leso, mode: discrete, sample_time: 0.02, omega_o: 40, b: 10}
  neso:  {type: neso, beta1: 120, beta2: 480, beta3: 2025, b0: 10}
  pick:  {type: selector, indices: [0, 3, 6]}
  law:   {type: gain, k: [[-1, -1, -1]]}
  hold:  {type: zoh, sample_time: 0.02}
  mux:   {type: mux, widths: [3, 3, 3]}
  int1:  {type: integrator}
  int2:  {type: integrator, initial: 1}
connections:
  - int2.y -> leso.y
  - int2.y -> dleso.y
  - int2.y -> neso.y
  - leso.z -> mux.u0
  - dleso.z -> mux.u1
  - neso.z -> mux.u2
  - mux.y -> pick.u
  - pick.y -> law.u
  - law.y -> hold.u
  - hold.y -> leso.u
  - hold.y -> dleso.u
  - hold.y -> neso.u
  - hold.y -> int1.u
  - int1.y -> int2.u
log: [leso.z, dleso.z, neso.z]
)";

TEST(AllocationTest, MajorStepWithObserversAllocatesNothing) {
  EXPECT_EQ(AllocationsPerSteps(kObservers, SolverConfig::Type::kCvode, 500), 0);
  EXPECT_EQ(AllocationsPerSteps(kObservers, SolverConfig::Type::kOde4, 500), 0);
}

// The three control laws at 50 Hz on a double integrator x'' = b u with a
// perfect observer z = [x, x', 0]; smc drives the plant, smc_neso and
// ladrc see the same signals.
const char* kLaws = R"(
file_format: 1
blocks:
  ref:  {type: sine, amplitude: 0.5, frequency: 0.2}
  zero: {type: constant, value: 0}
  smc:  {type: smc, sample_time: 0.02, k: 3, eta: 0.5, b: 10, switching: sat}
  neso: {type: smc_neso, sample_time: 0.02, c: 3, kk: 3, b: 10}
  adrc: {type: ladrc, sample_time: 0.02, omega_c: 6, b: 10}
  bu:   {type: gain, k: 10}
  v:    {type: integrator, initial: 1}
  x:    {type: integrator}
  z:    {type: mux, widths: [1, 1, 1]}
connections:
  - ref.y -> smc.r
  - ref.ydot -> smc.rdot
  - ref.yddot -> smc.rddot
  - ref.y -> neso.r
  - ref.ydot -> neso.rdot
  - ref.yddot -> neso.rddot
  - ref.y -> adrc.r
  - z.y -> smc.z
  - z.y -> neso.z
  - z.y -> adrc.z
  - smc.u -> bu.u
  - bu.y -> v.u
  - v.y -> x.u
  - x.y -> z.u0
  - v.y -> z.u1
  - zero.y -> z.u2
log: [x.y, smc.u, smc.s, neso.u, neso.s, adrc.u]
)";

TEST(AllocationTest, MajorStepWithTheControlLawsAllocatesNothing) {
  EXPECT_EQ(AllocationsPerSteps(kLaws, SolverConfig::Type::kCvode, 500), 0);
}

// The math and logic blocks, fed by a sine, some inside the solver's
// evaluations (an integrator reads them), some at major steps only.
const char* kMathLogic = R"(
file_format: 1
log_dt: 0.05
blocks:
  ref:   {type: sine, amplitude: 1, frequency: 0.5}
  two:   {type: constant, value: 2}
  exp:   {type: math, function: exp}
  log:   {type: math, function: log}
  atan2: {type: math, function: atan2}
  pow:   {type: math, function: pow}
  acc:   {type: integrator}
  mm_zero: {type: constant, value: 0}
  mm:      {type: min_max, function: max, inputs: 2}
  mm_pair: {type: mux, widths: [1, 1]}
  mm_peak: {type: min_max, inputs: 1}
  mm_acc:  {type: integrator, width: 2}
  rel_half: {type: constant, value: 0.5}
  rel:     {type: relational_operator, operator: ">"}
  rel_acc: {type: integrator}
  cmp:     {type: compare_to_constant, operator: "<", constant: -0.5}
  cmp_acc: {type: integrator}
  any:     {type: logical_operator, operator: OR}
  any_acc: {type: integrator}
  dot:     {type: dot_product}
  dot_acc: {type: integrator}
connections:
  - ref.y -> mm.u0
  - mm_zero.y -> mm.u1
  - mm.y -> mm_pair.u0
  - ref.y -> mm_pair.u1
  - mm_pair.y -> mm_acc.u
  - mm_pair.y -> mm_peak.u0
  - ref.y -> rel.u1
  - rel_half.y -> rel.u2
  - rel.y -> rel_acc.u
  - ref.y -> cmp.u
  - cmp.y -> cmp_acc.u
  - rel.y -> any.u0
  - cmp.y -> any.u1
  - any.y -> any_acc.u
  - ref.y -> dot.u1
  - exp.y -> dot.u2
  - dot.y -> dot_acc.u
  - ref.y -> exp.u
  - exp.y -> log.u
  - ref.y -> atan2.u
  - two.y -> atan2.v
  - exp.y -> pow.u
  - two.y -> pow.v
  - pow.y -> acc.u
log: [log.y, atan2.y, acc.y]
)";

TEST(AllocationTest, MajorStepWithTheMathAndLogicBlocksAllocatesNothing) {
  // 25 s of a 2 s sine: min_max (and relational_operator and
  // compare_to_constant) switch twice a period each.
  ExpectNoAllocationsThroughCrossings(kMathLogic, {Type::kOde45, Type::kOde4}, 20);
}

// The tables (a linear 1-D map, a flat 2-D one that crosses its cells) and
// fcn (muparser's bytecode, with several outputs), fed by sines.
const char* kTables = R"(
file_format: 1
log_dt: 0.05
parameters: {k: 0.5}
blocks:
  u:     {type: sine, amplitude: 2, frequency: 0.3}
  v:     {type: sine, amplitude: 1.5, frequency: 0.17, bias: 1}
  map1:  {type: lookup_1d, breakpoints: [-2, -1, 0, 1, 2], table: [4, 1, 0, 1, 4],
          extrapolation: linear}
  map2:  {type: lookup_2d, row_breakpoints: [-2, 0, 2], column_breakpoints: [-1, 1, 3],
          table: [[1, 2, 3], [4, 5, 6], [7, 8, 9]], interpolation: nearest}
  uv:    {type: mux, widths: [1, 1]}
  f:     {type: fcn, expression: "k * u0 * u1 + sin(t), u0 > 0 ? sqrt(u0) : -u0"}
  fd:    {type: demux, widths: [1, 1]}
  sum:   {type: sum, signs: "++++"}
  x:     {type: integrator}
connections:
  - u.y -> map1.u
  - u.y -> map2.u0
  - v.y -> map2.u1
  - u.y -> uv.u0
  - v.y -> uv.u1
  - uv.y -> f.u
  - map1.y -> sum.u0
  - map2.y -> sum.u1
  - f.y -> fd.u
  - fd.y0 -> sum.u2
  - fd.y1 -> sum.u3
  - sum.y -> x.u
log: [x.y, map1.y, map2.y, f.y]
)";

TEST(AllocationTest, MajorStepsThroughTheTablesAndFcnAllocateNothing) {
  // 25 s: map2's cells
  ExpectNoAllocationsThroughCrossings(kTables, {Type::kCvode, Type::kOde4}, 5);
}

// The discrete family at two rates, with the rate transitions between them.
const char* kDiscrete = R"(
file_format: 1
blocks:
  ref:    {type: sine, amplitude: 1, frequency: 0.5}
  fast:   {type: zoh, sample_time: 0.01}
  tf:     {type: discrete_transfer_function, num: [0.1, 0.05], den: [1, -1.2, 0.4], sample_time: 0.01}
  mem:    {type: memory}
  pulse:  {type: step, time: 1, sample_time: 0.01}
  int:    {type: discrete_integrator, method: trapezoidal, upper: 0.5, reset: either,
           saturation_port: true, sample_time: 0.01}
  deriv:  {type: discrete_derivative, sample_time: 0.01}
  down:   {type: rate_transition, sample_time: 0.05}
  up:     {type: rate_transition, mode: delay, sample_time: 0.01, input_sample_time: 0.05}
  plant:  {type: integrator}
connections:
  - ref.y -> fast.u
  - fast.y -> tf.u
  - tf.y -> mem.u
  - mem.y -> int.u
  - pulse.y -> int.reset
  - int.y -> deriv.u
  - deriv.y -> down.u
  - down.y -> up.u
  - up.y -> plant.u
log: [tf.y, int.sat, plant.y]
)";

TEST(AllocationTest, MajorStepWithTheDiscreteBlocksAllocatesNothing) {
  EXPECT_EQ(AllocationsPerSteps(kDiscrete, SolverConfig::Type::kOde45, 500), 0);
}

// The recording blocks: a loop through a transport_delay whose ring buffer
// (128 points, 102 in use) wraps after 0.64 s, a variable delay driven by
// a sine, and a derivative, each recording at its own major steps.
const char* kDelays = R"(
file_format: 1
log_dt: 0.05
blocks:
  ref:    {type: sine, amplitude: 1, frequency: 0.4}
  err:    {type: sum, signs: "+-"}
  x:      {type: integrator}
  delay:  {type: transport_delay, delay: 0.5, record_step: 0.005, buffer_size: 128}
  d:      {type: sine, amplitude: 0.1, frequency: 0.3, bias: 0.2}
  vdelay: {type: variable_transport_delay, max_delay: 0.4, record_step: 0.01, buffer_size: 64}
  slope:  {type: derivative}
  sum:    {type: sum, signs: "++"}
  z:      {type: integrator}
connections:
  - ref.y -> err.u0
  - delay.y -> err.u1
  - err.y -> x.u
  - x.y -> delay.u
  - x.y -> vdelay.u
  - d.y -> vdelay.delay
  - ref.y -> slope.u
  - vdelay.y -> sum.u0
  - slope.y -> sum.u1
  - sum.y -> z.u
log: [x.y, vdelay.y, slope.y, z.y]
)";

TEST(AllocationTest, MajorStepsThroughTheDelaysAllocateNothing) {
  for (SolverConfig::Type type : {SolverConfig::Type::kCvode, SolverConfig::Type::kOde45,
                                  SolverConfig::Type::kOde4})
    EXPECT_EQ(AllocationsPerSteps(kDelays, type, 500), 0) << static_cast<int>(type);
}

#ifdef BLOCKFLOW_HAVE_HDF5
// The HDF5 log's Record copies the row into its block; every kBlockRows
// rows the block goes to the file through libhdf5 (C, malloc), and nothing
// on blockflow's side allocates: memory stays flat however long the run.
TEST(AllocationTest, Hdf5SinkRecordAllocatesNothing) {
  const auto dir = std::filesystem::temp_directory_path() / "blockflow_allocation_hdf5";
  std::filesystem::create_directories(dir);
  {
    Hdf5Sink sink((dir / "run.h5").string(), {});
    sink.Begin({"plant.angles[0]", "plant.angles[1]", "plant.angles[2]", "ctrl.u[0]"});
    double row[4] = {1, 2, 3, 4};
    for (int r = 0; r < 10; ++r) sink.Record(r, row, 4);  // warm-up
    const long before = g_allocations.load();
    for (size_t r = 0; r < 20 * Hdf5Sink::kBlockRows; ++r) {
      row[0] = static_cast<double>(r);
      sink.Record(static_cast<double>(r), row, 4);
    }
    EXPECT_EQ(g_allocations.load() - before, 0);
    sink.Finish("");
  }
  std::filesystem::remove_all(dir);
}
#endif

TEST(AllocationTest, CounterSeesAllocations) {
  // The counter works: a vector of doubles allocates.
  const long before = g_allocations.load();
  std::vector<double>* v = new std::vector<double>(100);
  delete v;
  EXPECT_GE(g_allocations.load() - before, 2);
}

}  // namespace
}  // namespace blockflow

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]) == "--compiled") blockflow::g_compiled = true;
  return RUN_ALL_TESTS();
}
