// A closed loop for the control-law tests, built from generic blocks: per
// channel a double integrator x'' = b u + f with a perfect observer, i.e.
// z = [x, x', f] channel-major, made of the plant's own states and the
// known disturbance f (a sine):
//
//   ref (r, rdot, rddot) --> ctrl --u--> gain b --+--> v (x') --> x
//                             ^                   |
//   dist f ------------------ | ------------------+
//   z = select(mux(x, v, f))  |  reordered channel-major
//
// Logged: x.y, v.y, ref.y, ref.ydot, dist.y, ctrl.u (and ctrl.s when the
// law has it).
#pragma once

#include <sstream>
#include <string>
#include <vector>

namespace blockflow::testing {

struct PerfectObserverLoop {
  std::string law;          // the law's YAML map, e.g. "{type: smc, k: 3, ...}"
  std::string reference;    // e.g. "{type: step, time: 0, final: 1}"
  std::string disturbance;  // e.g. "{type: sine, amplitude: 2, frequency: 0.5}"
  std::vector<double> b;    // the plant's input gain, per channel
  std::vector<double> x0, v0;
  bool connect_reference_derivatives = true;
  bool log_s = false;
  double t_end = 3.0;
  double log_dt = 0.001;
};

inline std::string List(const std::vector<double>& v) {
  std::ostringstream os;
  os.precision(17);
  os << "[";
  for (size_t i = 0; i < v.size(); ++i) os << (i ? ", " : "") << v[i];
  os << "]";
  return os.str();
}

inline std::string Yaml(const PerfectObserverLoop& loop) {
  const int n = static_cast<int>(loop.b.size());
  std::vector<double> channel_major;  // mux(x, v, f) -> [x_i, v_i, f_i] per channel
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < 3; ++j) channel_major.push_back(j * n + i);
  const std::string w = std::to_string(n);
  std::ostringstream y;
  y << "file_format: 1\n"
    << "t_end: " << loop.t_end << "\n"
    << "log_dt: " << loop.log_dt << "\n"
    << "solver: {type: cvode, rtol: 1e-9, atol: 1e-11}\n"
    << "blocks:\n"
    << "  ref:  " << loop.reference << "\n"
    << "  dist: " << loop.disturbance << "\n"
    << "  ctrl: " << loop.law << "\n"
    << "  bu:   {type: gain, width: " << w << ", k: " << List(loop.b) << "}\n"
    << "  acc:  {type: sum, width: " << w << ", signs: \"++\"}\n"
    << "  v:    {type: integrator, width: " << w << ", initial: " << List(loop.v0) << "}\n"
    << "  x:    {type: integrator, width: " << w << ", initial: " << List(loop.x0) << "}\n"
    << "  zmux: {type: mux, widths: [" << w << ", " << w << ", " << w << "]}\n"
    << "  zsel: {type: selector, indices: " << List(channel_major) << "}\n"
    << "connections:\n"
    << "  - ref.y -> ctrl.r\n";
  if (loop.connect_reference_derivatives)
    y << "  - ref.ydot -> ctrl.rdot\n"
      << "  - ref.yddot -> ctrl.rddot\n";
  y << "  - zsel.y -> ctrl.z\n"
    << "  - ctrl.u -> bu.u\n"
    << "  - bu.y -> acc.u0\n"
    << "  - dist.y -> acc.u1\n"
    << "  - acc.y -> v.u\n"
    << "  - v.y -> x.u\n"
    << "  - x.y -> zmux.u0\n"
    << "  - v.y -> zmux.u1\n"
    << "  - dist.y -> zmux.u2\n"
    << "  - zmux.y -> zsel.u\n"
    << "log: [x.y, v.y, ref.y, ref.ydot, dist.y, ctrl.u" << (loop.log_s ? ", ctrl.s" : "")
    << "]\n";
  return y.str();
}

}  // namespace blockflow::testing
