#include "blockflow/engine/tools/graph.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "blockflow/engine/diagnostics.h"
#include "blockflow/engine/external.h"
#include "blockflow/engine/files.h"

namespace blockflow {

namespace fs = std::filesystem;

namespace {

struct Wire {
  PortRef from;  // an output
  PortRef to;    // an input
  int width = 1;
  bool reversed = false;  // drawn against the layout (feedback)
};

// "a&b" -> "a&amp;b", for HTML-like labels; a control character, which
// Graphviz refuses there, becomes a space.
std::string Html(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) out += ' ';
    else if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

// A DOT quoted string: quotes and backslashes escaped, a line break as
// DOT's \n, any other control character a space.
std::string Quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      out += ' ';
      continue;
    }
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string Number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// Light fills and dark borders of the discrete rates, fastest first (the
// order of Simulink's sample-time colours: red, green, blue, ...).
constexpr const char* kRateFill[] = {"#f9d6d0", "#d5eed5", "#d6e2f6", "#fbefc4", "#e8d9f0", "#d2efef"};
constexpr const char* kRateBorder[] = {"#b03a2e", "#2e7d4f", "#2c5aa0", "#a67c00", "#7d3c98", "#148f8f"};
constexpr int kNumRateColours = sizeof(kRateFill) / sizeof(kRateFill[0]);

// The wires of a diagram, and which of them feed back.
struct WireGraph {
  std::vector<Wire> wires;
  std::vector<int> component;  // strongly connected component of each block
  std::vector<int> order;      // a topological order of the forward wires
  std::vector<bool> driven;    // blocks with a connected input
};

// A wire feeds back when it closes a loop (its blocks are in one strongly
// connected component) and goes against the reading order: the distance
// from the diagram's first source (breadth first, so that a block is
// placed by its shortest way in, not by a loop back to it), then the
// diagram's order. Blocks the first source does not reach are measured from
// the next source, and so on. Iterative throughout: a chain of 10^5 blocks
// is a diagram too.
WireGraph Wires(const Diagram& d) {
  const int n = d.num_blocks();
  WireGraph g;
  std::vector<Wire>& wires = g.wires;
  g.driven.assign(n, false);
  for (int b = 0; b < n; ++b) {
    for (int p = 0; p < d.block(b).num_inputs(); ++p) {
      const PortRef from = d.Driver(b, p);
      if (from.block < 0) continue;
      g.driven[b] = true;
      wires.push_back({from, {b, p}, d.block(from.block).output(from.port).width, false});
    }
  }
  std::vector<std::vector<int>> next(n);  // the blocks each block drives
  for (const Wire& w : wires) next[w.from.block].push_back(w.to.block);

  // Tarjan's strongly connected components.
  g.component.assign(n, -1);
  {
    std::vector<int> index(n, -1), low(n, 0), stack;
    std::vector<bool> on_stack(n, false);
    std::vector<std::pair<int, size_t>> calls;  // block, next successor
    int counter = 0, components = 0;
    for (int root = 0; root < n; ++root) {
      if (index[root] >= 0) continue;
      calls.push_back({root, 0});
      while (!calls.empty()) {
        auto [b, i] = calls.back();
        if (i == 0) {
          index[b] = low[b] = counter++;
          stack.push_back(b);
          on_stack[b] = true;
        }
        if (i < next[b].size()) {
          calls.back().second = i + 1;
          const int to = next[b][i];
          if (index[to] < 0) calls.push_back({to, 0});
          else if (on_stack[to]) low[b] = std::min(low[b], index[to]);
          continue;
        }
        calls.pop_back();
        if (!calls.empty()) low[calls.back().first] = std::min(low[calls.back().first], low[b]);
        if (low[b] == index[b]) {
          int member;
          do {
            member = stack.back();
            stack.pop_back();
            on_stack[member] = false;
            g.component[member] = components;
          } while (member != b);
          ++components;
        }
      }
    }
  }

  // Breadth-first distances, from the sources in the diagram's order.
  std::vector<int> distance(n, -1);
  auto measure_from = [&](int source) {
    if (distance[source] >= 0) return;
    std::vector<int> queue = {source};
    distance[source] = 0;
    for (size_t q = 0; q < queue.size(); ++q)
      for (int to : next[queue[q]])
        if (distance[to] < 0) {
          distance[to] = distance[queue[q]] + 1;
          queue.push_back(to);
        }
  };
  for (int b = 0; b < n; ++b)
    if (!g.driven[b]) measure_from(b);
  for (int b = 0; b < n; ++b) measure_from(b);
  for (Wire& w : wires) {
    const int from = w.from.block, to = w.to.block;
    w.reversed = g.component[from] == g.component[to] &&
                 std::make_pair(distance[to], to) <= std::make_pair(distance[from], from);
  }

  // Kahn's order of the forward wires.
  std::vector<int> pending(n, 0);
  std::vector<std::vector<int>> forward(n);
  for (const Wire& w : wires)
    if (!w.reversed) {
      forward[w.from.block].push_back(w.to.block);
      ++pending[w.to.block];
    }
  for (int b = 0; b < n; ++b)
    if (pending[b] == 0) g.order.push_back(b);
  for (size_t i = 0; i < g.order.size(); ++i)
    for (int to : forward[g.order[i]])
      if (--pending[to] == 0) g.order.push_back(to);
  return g;
}

}  // namespace

std::string DiagramDot(const LoadedDiagram& loaded) {
  const Diagram& d = *loaded.diagram;
  const int n = d.num_blocks();
  WireGraph graph = Wires(d);
  std::vector<Wire>& wires = graph.wires;

  // Blocks whose outputs all feed back (an observer) are flipped; the wires
  // into them from their own loop are reversed too, so that they sit
  // between the blocks they read and the block they feed.
  std::vector<bool> flipped(n, false);
  {
    std::vector<int> outs(n, 0), back(n, 0);
    for (const Wire& w : wires) {
      ++outs[w.from.block];
      back[w.from.block] += w.reversed;
    }
    for (int b = 0; b < n; ++b) flipped[b] = outs[b] > 0 && back[b] == outs[b];
    for (Wire& w : wires)
      if (flipped[w.to.block] && graph.component[w.from.block] == graph.component[w.to.block])
        w.reversed = true;
  }

  // The forward path: the longest chain of forward wires from the first
  // block nothing drives. Its blocks share a group, which keeps it straight.
  std::vector<bool> on_path(n, false);
  {
    const int start =
        static_cast<int>(std::find(graph.driven.begin(), graph.driven.end(), false) - graph.driven.begin());
    std::vector<std::vector<const Wire*>> from(n);
    for (const Wire& w : wires)
      if (!w.reversed) from[w.from.block].push_back(&w);
    std::vector<int> length(n, -1), previous(n, -1);
    if (start < n) {
      length[start] = 0;
      int end = start;
      for (int b : graph.order) {
        if (length[b] < 0) continue;
        if (length[b] > length[end]) end = b;
        for (const Wire* w : from[b])
          if (length[b] + 1 > length[w->to.block]) {
            length[w->to.block] = length[b] + 1;
            previous[w->to.block] = b;
          }
      }
      for (int b = end; b >= 0; b = previous[b]) on_path[b] = true;
    }
  }

  // Discrete rates, fastest first, for their colours.
  std::vector<double> periods;
  for (const SampleTime& r : d.rates()) periods.push_back(r.period);
  std::sort(periods.begin(), periods.end());
  periods.erase(std::unique(periods.begin(), periods.end()), periods.end());

  // Subsystem instances, and the instance each block belongs to.
  const std::vector<SubsystemInstance>& subsystems = loaded.subsystems;
  auto owner_of = [&](const std::string& id) {
    int owner = -1;
    for (int s = 0; s < static_cast<int>(subsystems.size()); ++s) {
      const std::string& prefix = subsystems[s].id;
      if (id.size() > prefix.size() && id.compare(0, prefix.size(), prefix) == 0 &&
          id[prefix.size()] == '/' &&
          (owner < 0 || prefix.size() > subsystems[owner].id.size()))
        owner = s;
    }
    return owner;
  };
  std::vector<int> block_owner(n), subsystem_owner(subsystems.size());
  for (int b = 0; b < n; ++b) block_owner[b] = owner_of(d.block(b).name());
  for (size_t s = 0; s < subsystems.size(); ++s) subsystem_owner[s] = owner_of(subsystems[s].id);

  auto node = [&](int b) {
    const Block& block = d.block(b);
    const BlockLayout& layout = d.layout(b);
    // What the label says of when it runs, the SVG class, the style.
    struct Look {
      std::string when, cls, style, fill = "#ffffff", border = "#000000";
    } look;
    switch (layout.eval_class) {
      case EvalClass::kContinuous:
        look = {"continuous", "continuous", "filled"};
        break;
      case EvalClass::kDiscrete: {
        const SampleTime& st = layout.resolved_sample_time;
        const int rate = static_cast<int>(
            std::lower_bound(periods.begin(), periods.end(), st.period) - periods.begin());
        look = {"Ts = " + Number(st.period) + " s" +
                    (st.offset != 0.0 ? ", offset " + Number(st.offset) + " s" : ""),
                "discrete", "filled,rounded,bold", kRateFill[rate % kNumRateColours],
                kRateBorder[rate % kNumRateColours]};
        break;
      }
      case EvalClass::kHeld:
        look = {"held (several rates)", "held", "filled,dotted", "#f4f4f4"};
        break;
      case EvalClass::kConstant:
        look = {"constant", "constant", "filled,dashed", "#eeeeee", "#777777"};
        break;
    }
    const std::string& when = look.when;
    std::string name = block.name();
    if (block_owner[b] >= 0) name = name.substr(subsystems[block_owner[b]].id.size() + 1);
    auto ports = [&](bool inputs) {
      const int count = inputs ? block.num_inputs() : block.num_outputs();
      if (count == 0) return std::string();
      std::string cell = "<TD BORDER=\"0\"><TABLE BORDER=\"0\" CELLBORDER=\"1\" CELLSPACING=\"0\" "
                         "CELLPADDING=\"2\" BGCOLOR=\"#ffffff\">";
      for (int p = 0; p < count; ++p) {
        const std::string& port = inputs ? block.input(p).name : block.output(p).name;
        cell += std::string("<TR><TD PORT=\"") + (inputs ? "in_" : "out_") + Html(port) + "\">" +
                Html(port) + "</TD></TR>";
      }
      return cell + "</TABLE></TD>";
    };
    const std::string title = "<TD BORDER=\"0\" CELLPADDING=\"4\"><B>" + Html(name) + "</B><BR/>" +
                              Html(block.type_name()) + "<BR/><FONT POINT-SIZE=\"9\">" +
                              Html(when) + "</FONT></TD>";
    // A flipped block reads right to left: outputs first.
    const std::string row = flipped[b] ? ports(false) + title + ports(true)
                                       : ports(true) + title + ports(false);
    std::string line = Quoted(block.name()) + " [class=" + Quoted(look.cls) +
                       " style=" + Quoted(look.style) + " fillcolor=" + Quoted(look.fill) +
                       " color=" + Quoted(look.border) +
                       " tooltip=" + Quoted(block.name() + " (" + block.type_name() + ", " + when + ")");
    if (on_path[b]) line += " group=\"forward\"";
    line += " label=<<TABLE BORDER=\"0\" CELLBORDER=\"0\" CELLSPACING=\"0\"><TR>" + row +
            "</TR></TABLE>>];\n";
    return line;
  };

  std::ostringstream dot;
  std::string title = loaded.name.empty() ? fs::path(loaded.file).stem().string() : loaded.name;
  if (!loaded.description.empty()) {
    std::string description = loaded.description;
    while (!description.empty() && (description.back() == '\n' || description.back() == ' '))
      description.pop_back();
    title += ": " + description;
  }
  dot << "// " << (loaded.file.empty() ? title : loaded.file) << ", drawn by blockflow graph\n"
      << "digraph " << Quoted(title) << " {\n"
      << "  graph [rankdir=LR label=" << Quoted(title) << " labelloc=t fontname=\"Helvetica\" "
         "fontsize=16 nodesep=0.35 ranksep=0.45 newrank=true];\n"
      << "  node [shape=box margin=0.05 fontname=\"Helvetica\" fontsize=11 penwidth=1.2];\n"
      << "  edge [fontname=\"Helvetica\" fontsize=10 arrowsize=0.7];\n";

  // Clusters, nested as the instances are, then the blocks outside them.
  std::function<void(int, int)> cluster = [&](int s, int depth) {
    const std::string indent(2 * depth, ' ');
    dot << indent << "subgraph " << Quoted("cluster_" + subsystems[s].id) << " {\n"
        << indent << "  graph [label=" << Quoted(subsystems[s].id + " (" +
                                                 fs::path(subsystems[s].file).filename().string() + ")")
        << " style=\"rounded,dashed\" color=\"#555555\" fontsize=12 labeljust=l];\n";
    for (int b = 0; b < n; ++b)
      if (block_owner[b] == s) dot << indent << "  " << node(b);
    for (int c = 0; c < static_cast<int>(subsystems.size()); ++c)
      if (subsystem_owner[c] == s) cluster(c, depth + 1);
    dot << indent << "}\n";
  };
  for (int s = 0; s < static_cast<int>(subsystems.size()); ++s)
    if (subsystem_owner[s] < 0) cluster(s, 1);
  for (int b = 0; b < n; ++b)
    if (block_owner[b] < 0) dot << "  " << node(b);

  for (const Wire& w : wires) {
    const Block& from = d.block(w.from.block);
    const Block& to = d.block(w.to.block);
    const std::string tail = Quoted(from.name()) + ":" + Quoted("out_" + from.output(w.from.port).name) +
                             (flipped[w.from.block] ? ":w" : ":e");
    const std::string head = Quoted(to.name()) + ":" + Quoted("in_" + to.input(w.to.port).name) +
                             (flipped[w.to.block] ? ":e" : ":w");
    std::string attributes = "label=" + Quoted(std::to_string(w.width)) +
                             " tooltip=" + Quoted(from.name() + "." + from.output(w.from.port).name +
                                                  " -> " + to.name() + "." + to.input(w.to.port).name);
    if (w.width > 1) attributes += " penwidth=2";
    if (w.reversed) dot << "  " << head << " -> " << tail << " [dir=back " << attributes << "];\n";
    else dot << "  " << tail << " -> " << head << " [" << attributes << "];\n";
  }
  dot << "}\n";
  return dot.str();
}

bool HaveDot() { return HaveProgram("dot"); }

void WriteGraph(const std::string& dot, const std::string& out) {
  const std::string ext = fs::path(out).extension().string();
  if (ext != ".dot" && ext != ".svg" && ext != ".png")
    throw InputError(ErrorKind::kBadValue, SourceLoc{"--out"},
                     "the picture must be .svg, .png or .dot, got '" + out + "'");
  if (ext == ".dot") {
    WriteFileAtomically(out, dot);
    return;
  }
  if (!HaveDot())
    throw MissingProgram("Graphviz's dot is not installed (Debian: apt-get install graphviz); "
                         "--out FIG.dot writes the DOT text without it");
  // dot reads a file of ours and draws into our directory (argv only, no
  // shell); the picture is then written to its place whole.
  TemporaryDirectory work("blockflow_graph");
  const std::string source = work.File("diagram.dot");
  const std::string picture = work.File("picture" + ext);
  WriteFileAtomically(source, dot);
  const ProgramResult result = RunProgram({"dot", "-T" + ext.substr(1), "-o", picture, source});
  std::error_code ec;
  if (!result.ok() || !fs::exists(picture, ec) || fs::file_size(picture, ec) == 0)
    throw std::runtime_error("dot failed: " + result.error);
  std::ifstream in(picture, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  WriteFileAtomically(out, bytes.str());
}

}  // namespace blockflow
