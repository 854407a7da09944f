#include "blockflow/blocks/math/math_function.h"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "blockflow/blocks/kernels/math_function.h"
#include "blockflow/engine/block_code.h"
#include "blockflow/solvers/ode_system.h"

namespace blockflow {

namespace {

using F = MathFunction::Function;

struct Named {
  const char* name;
  F function;
};

// The `function` choices, in the order the descriptor lists them.
constexpr std::array<Named, 20> kFunctions{{
    {"exp", F::kExp},     {"log", F::kLog},       {"log10", F::kLog10},
    {"sqrt", F::kSqrt},   {"pow", F::kPow},       {"square", F::kSquare},
    {"reciprocal", F::kReciprocal},               {"sin", F::kSin},
    {"cos", F::kCos},     {"tan", F::kTan},       {"asin", F::kAsin},
    {"acos", F::kAcos},   {"atan", F::kAtan},     {"atan2", F::kAtan2},
    {"sinh", F::kSinh},   {"cosh", F::kCosh},     {"tanh", F::kTanh},
    {"hypot", F::kHypot}, {"rem", F::kRem},       {"mod", F::kMod},
}};

std::vector<std::string> FunctionNames() {
  std::vector<std::string> names;
  for (const Named& f : kFunctions) names.emplace_back(f.name);
  return names;
}

const ParamSpec kFunction{.name = "function",
                          .type = ParamType::kChoice,
                          .default_value = "exp",
                          .choices = FunctionNames(),
                          .doc = "the function; pow, atan2, hypot, rem and mod read u and v"};

}  // namespace

MathFunction::Function MathFunction::FunctionNamed(const std::string& name) {
  for (const Named& f : kFunctions)
    if (name == f.name) return f.function;
  throw std::invalid_argument("unknown math function '" + name + "'");
}

bool MathFunction::TakesTwoInputs(Function function) {
  return function == F::kPow || function == F::kAtan2 || function == F::kHypot ||
         function == F::kRem || function == F::kMod;
}

MathFunction::MathFunction(std::string name, Function function, int width)
    : Block(std::move(name), "math"), function_(function), width_(width) {
  std::vector<int> inputs{DeclareInputPort("u", width)};
  if (TakesTwoInputs(function)) inputs.push_back(DeclareInputPort("v", width));
  DeclareOutputPort("y", width, inputs);
}

BlockDescriptor MathFunction::Describe() {
  BlockDescriptor d;
  d.type = "math";
  d.summary = "An elementary function per channel (exp, log, sqrt, pow, trigonometric, rem, ...)";
  d.equations =
      "y = f(u): exp, log (u > 0), log10 (u > 0), sqrt (u >= 0), square u^2, reciprocal 1/u "
      "(u != 0), sin, cos, tan, asin, acos (|u| <= 1), atan, sinh, cosh, tanh; "
      "y = f(u, v): pow u^v, atan2(u, v) in [-pi, pi], hypot sqrt(u^2 + v^2), "
      "rem u - fix(u/v) v (v != 0), mod u - floor(u/v) v (mod(u, 0) = u); "
      "angles in rad; outside the domain the run stops naming the block";
  d.width_rule = WidthRule::kFromInput;
  d.params = {kFunction};
  d.inputs = {{.name = "u", .width = "width", .doc = "the argument (rad for sin, cos, tan)"},
              {.name = "v",
               .width = "width",
               .doc = "the second argument of pow (exponent), atan2 (abscissa), hypot, rem and "
                      "mod (divisor); only for those"}};
  d.outputs = {{.name = "y", .width = "width", .doc = "f(u) or f(u, v) (rad for asin, acos, "
                                                      "atan, atan2)"}};
  return d;
}

std::unique_ptr<Block> MathFunction::Make(const BlockArgs& args) {
  return std::make_unique<MathFunction>(args.id(), FunctionNamed(args.Choice(kFunction.name)),
                                        args.width());
}

void MathFunction::FailDomain(const char* problem, int channel, double u) const {
  throw RecoverableRhsError(std::string(problem) + ": u[" + std::to_string(channel) +
                            "] = " + std::to_string(u));
}

// The kernel numbers the functions as the enum does.
constexpr bool KernelNumbersFunctionsAsTheEnum() {
  using namespace kernels::math_function;
  return static_cast<int>(F::kExp) == kExp &&
         static_cast<int>(F::kLog) == kLog &&
         static_cast<int>(F::kLog10) == kLog10 &&
         static_cast<int>(F::kSqrt) == kSqrt &&
         static_cast<int>(F::kPow) == kPow &&
         static_cast<int>(F::kSquare) == kSquare &&
         static_cast<int>(F::kReciprocal) == kReciprocal &&
         static_cast<int>(F::kSin) == kSin &&
         static_cast<int>(F::kCos) == kCos &&
         static_cast<int>(F::kTan) == kTan &&
         static_cast<int>(F::kAsin) == kAsin &&
         static_cast<int>(F::kAcos) == kAcos &&
         static_cast<int>(F::kAtan) == kAtan &&
         static_cast<int>(F::kAtan2) == kAtan2 &&
         static_cast<int>(F::kSinh) == kSinh &&
         static_cast<int>(F::kCosh) == kCosh &&
         static_cast<int>(F::kTanh) == kTanh &&
         static_cast<int>(F::kHypot) == kHypot &&
         static_cast<int>(F::kRem) == kRem &&
         static_cast<int>(F::kMod) == kMod;
}
static_assert(KernelNumbersFunctionsAsTheEnum());

bool MathFunction::ChecksDomain() const {
  switch (function_) {
    case F::kLog: case F::kLog10: case F::kSqrt: case F::kPow: case F::kReciprocal:
    case F::kAsin: case F::kAcos: case F::kRem:
      return true;
    default:
      return false;
  }
}

void MathFunction::CheckDomain(double u, double v, int i) const {
  if (const char* problem = kernels::MathFunctionDomainError(static_cast<int>(function_), u, v))
    FailDomain(problem, i, u);
}

void MathFunction::CalcOutput(const BlockContext& c, int, double* y) const {
  const double* u = c.input(0);
  const double* v = TakesTwoInputs(function_) ? c.input(1) : nullptr;
  const int function = static_cast<int>(function_);
  if (!ChecksDomain()) {
    kernels::MathFunctionOutput(function, width_, u, v, y);
    return;
  }
  for (int i = 0; i < width_; ++i) {
    const double vi = v ? v[i] : 0.0;
    CheckDomain(u[i], vi, i);
    y[i] = kernels::MathFunctionValue(function, u[i], vi);
  }
}

bool MathFunction::EmitOutput(BlockCode& code, int) const {
  code.UseKernel("blocks/kernels/math_function.h");
  const std::string fn = BlockCode::Int(static_cast<int>(function_));
  const std::string v = TakesTwoInputs(function_) ? code.input(1) : std::string("nullptr");
  const std::string output = "blockflow::kernels::MathFunctionOutput(" + fn + ", " + BlockCode::Int(width_) + ", " +
                             code.input(0) + ", " + v + ", " + code.output(0) + ")";
  if (!ChecksDomain()) {
    code.Statement(output);
    return true;
  }
  // Outside the domain, the interpreter's call throws with the channel.
  code.Statement("if (blockflow::kernels::MathFunctionInDomain(" + fn + ", " + BlockCode::Int(width_) + ", " +
                 code.input(0) + ", " + v + ")) " + output + "; else " + code.Interpret());
  return true;
}

}  // namespace blockflow
