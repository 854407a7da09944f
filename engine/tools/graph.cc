#include "blockflow/engine/tools/graph.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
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

// The strongly connected component of each block, given the blocks each
// block drives (Tarjan's algorithm, iterative: a chain of 10^5 blocks is a
// diagram too).
std::vector<int> Components(const std::vector<std::vector<int>>& next) {
  const int n = static_cast<int>(next.size());
  std::vector<int> component(n, -1);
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
          component[member] = components;
        } while (member != b);
        ++components;
      }
    }
  }
  return component;
}

// Breadth-first distances, from the blocks nothing drives in the diagram's
// order (so that a block is placed by its shortest way in, not by a loop
// back to it); blocks no source reaches are measured from the first of
// them, and so on.
std::vector<int> Distances(const std::vector<std::vector<int>>& next, const std::vector<bool>& driven) {
  const int n = static_cast<int>(next.size());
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
    if (!driven[b]) measure_from(b);
  for (int b = 0; b < n; ++b) measure_from(b);
  return distance;
}

// A wire of a loop (its blocks in one component) feeds back when it runs
// to a block nearer the sources, or to its own block. Around any other
// loop the distance never falls, so it stays level: among the wires
// between blocks at one distance, only those that close such a loop (the
// back wires of a depth-first walk) feed back. A plant that an observer
// reads at the plant's own distance is thus drawn forward, whichever of
// the two a file declares first.
void MarkFeedback(WireGraph& g, const std::vector<int>& distance) {
  const int n = static_cast<int>(distance.size());
  std::vector<std::vector<int>> level(n);  // the level wires out of each block
  for (int i = 0; i < static_cast<int>(g.wires.size()); ++i) {
    Wire& w = g.wires[i];
    const int from = w.from.block, to = w.to.block;
    if (g.component[from] != g.component[to]) continue;
    if (from == to || distance[to] < distance[from]) w.reversed = true;
    else if (distance[to] == distance[from]) level[from].push_back(i);
  }
  enum { kUnseen, kOpen, kDone };
  std::vector<int> state(n, kUnseen);
  std::vector<std::pair<int, size_t>> calls;  // block, next level wire
  for (int root = 0; root < n; ++root) {
    if (state[root] != kUnseen) continue;
    calls.push_back({root, 0});
    state[root] = kOpen;
    while (!calls.empty()) {
      auto& [b, i] = calls.back();
      if (i == level[b].size()) {
        state[b] = kDone;
        calls.pop_back();
        continue;
      }
      Wire& w = g.wires[level[b][i++]];
      const int to = w.to.block;
      if (state[to] == kOpen) {
        w.reversed = true;
      } else if (state[to] == kUnseen) {
        state[to] = kOpen;
        calls.push_back({to, 0});
      }
    }
  }
}

// Kahn's order of the forward wires.
std::vector<int> ForwardOrder(const std::vector<Wire>& wires, int n) {
  std::vector<int> order;
  std::vector<int> pending(n, 0);
  std::vector<std::vector<int>> forward(n);
  for (const Wire& w : wires)
    if (!w.reversed) {
      forward[w.from.block].push_back(w.to.block);
      ++pending[w.to.block];
    }
  for (int b = 0; b < n; ++b)
    if (pending[b] == 0) order.push_back(b);
  for (size_t i = 0; i < order.size(); ++i)
    for (int to : forward[order[i]])
      if (--pending[to] == 0) order.push_back(to);
  return order;
}

WireGraph Wires(const Diagram& d) {
  const int n = d.num_blocks();
  WireGraph g;
  g.driven.assign(n, false);
  for (int b = 0; b < n; ++b) {
    for (int p = 0; p < d.block(b).num_inputs(); ++p) {
      const PortRef from = d.Driver(b, p);
      if (from.block < 0) continue;
      g.driven[b] = true;
      g.wires.push_back({from, {b, p}, d.block(from.block).output(from.port).width, false});
    }
  }
  std::vector<std::vector<int>> next(n);  // the blocks each block drives
  for (const Wire& w : g.wires) next[w.from.block].push_back(w.to.block);
  g.component = Components(next);
  MarkFeedback(g, Distances(next, g.driven));
  g.order = ForwardOrder(g.wires, n);
  return g;
}

// Blocks whose outputs all feed back (an observer) are flipped; the wires
// into them from their own loop are reversed too, so that they sit between
// the blocks they read and the block they feed.
std::vector<bool> FlipFeedbackReaders(WireGraph& g, int n) {
  std::vector<bool> flipped(n, false);
  std::vector<int> outs(n, 0), back(n, 0);
  for (const Wire& w : g.wires) {
    ++outs[w.from.block];
    back[w.from.block] += w.reversed;
  }
  for (int b = 0; b < n; ++b) flipped[b] = outs[b] > 0 && back[b] == outs[b];
  for (Wire& w : g.wires)
    if (flipped[w.to.block] && g.component[w.from.block] == g.component[w.to.block])
      w.reversed = true;
  return flipped;
}

// The forward path: the longest chain of forward wires from the first
// block nothing drives. Its blocks share a group, which keeps it straight.
std::vector<bool> ForwardPath(const WireGraph& g, int n) {
  std::vector<bool> on_path(n, false);
  const int start = static_cast<int>(std::find(g.driven.begin(), g.driven.end(), false) - g.driven.begin());
  if (start == n) return on_path;
  std::vector<std::vector<const Wire*>> from(n);
  for (const Wire& w : g.wires)
    if (!w.reversed) from[w.from.block].push_back(&w);
  std::vector<int> length(n, -1), previous(n, -1);
  length[start] = 0;
  int end = start;
  for (int b : g.order) {
    if (length[b] < 0) continue;
    if (length[b] > length[end]) end = b;
    for (const Wire* w : from[b])
      if (length[b] + 1 > length[w->to.block]) {
        length[w->to.block] = length[b] + 1;
        previous[w->to.block] = b;
      }
  }
  for (int b = end; b >= 0; b = previous[b]) on_path[b] = true;
  return on_path;
}

// The subsystem instance each block belongs to, and each instance's own
// enclosing instance (-1: none), the innermost by its id's prefix.
struct Owners {
  std::vector<int> block, subsystem;
};

Owners SubsystemOwners(const LoadedDiagram& loaded) {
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
  const Diagram& d = *loaded.diagram;
  Owners owners;
  for (int b = 0; b < d.num_blocks(); ++b) owners.block.push_back(owner_of(d.block(b).name()));
  for (const SubsystemInstance& s : subsystems) owners.subsystem.push_back(owner_of(s.id));
  return owners;
}

// Everything the picture is drawn from.
struct Picture {
  const LoadedDiagram& loaded;
  const Diagram& d;
  WireGraph graph;
  std::vector<bool> flipped, on_path;
  std::vector<double> periods;  // the discrete rates, fastest first, for their colours
  Owners owners;
};

Picture PlanPicture(const LoadedDiagram& loaded) {
  const Diagram& d = *loaded.diagram;
  Picture p{loaded, d, Wires(d), {}, {}, {}, SubsystemOwners(loaded)};
  p.flipped = FlipFeedbackReaders(p.graph, d.num_blocks());
  p.on_path = ForwardPath(p.graph, d.num_blocks());
  for (const SampleTime& r : d.rates()) p.periods.push_back(r.period);
  std::sort(p.periods.begin(), p.periods.end());
  p.periods.erase(std::unique(p.periods.begin(), p.periods.end()), p.periods.end());
  return p;
}

// What a block's label says of when it runs, its SVG class and its style.
struct Look {
  std::string when, cls, style, fill = "#ffffff", border = "#000000";
};

Look LookOf(const Picture& p, int b) {
  const BlockLayout& layout = p.d.layout(b);
  switch (layout.eval_class) {
    case EvalClass::kContinuous:
      return {"continuous", "continuous", "filled"};
    case EvalClass::kDiscrete: {
      const SampleTime& st = layout.resolved_sample_time;
      const int rate = static_cast<int>(
          std::lower_bound(p.periods.begin(), p.periods.end(), st.period) - p.periods.begin());
      return {"Ts = " + Number(st.period) + " s" +
                  (st.offset != 0.0 ? ", offset " + Number(st.offset) + " s" : ""),
              "discrete", "filled,rounded,bold", kRateFill[rate % kNumRateColours],
              kRateBorder[rate % kNumRateColours]};
    }
    case EvalClass::kHeld:
      return {"held (several rates)", "held", "filled,dotted", "#f4f4f4"};
    case EvalClass::kConstant:
      return {"constant", "constant", "filled,dashed", "#eeeeee", "#777777"};
  }
  return {};
}

// The cell of a block's inputs or outputs, one row a port.
std::string PortCell(const Block& block, bool inputs) {
  const int count = inputs ? block.num_inputs() : block.num_outputs();
  if (count == 0) return std::string();
  std::string cell = "<TD BORDER=\"0\"><TABLE BORDER=\"0\" CELLBORDER=\"1\" CELLSPACING=\"0\" "
                     "CELLPADDING=\"2\" BGCOLOR=\"#ffffff\">";
  for (int i = 0; i < count; ++i) {
    const std::string& port = inputs ? block.input(i).name : block.output(i).name;
    cell += std::string("<TR><TD PORT=\"") + (inputs ? "in_" : "out_") + Html(port) + "\">" +
            Html(port) + "</TD></TR>";
  }
  return cell + "</TABLE></TD>";
}

// The DOT statement of block `b`: its name (in its instance), type and
// rate between its inputs and its outputs, a flipped block's reading right
// to left.
std::string NodeStatement(const Picture& p, int b) {
  const Block& block = p.d.block(b);
  const Look look = LookOf(p, b);
  std::string name = block.name();
  if (p.owners.block[b] >= 0) name = name.substr(p.loaded.subsystems[p.owners.block[b]].id.size() + 1);
  const std::string title = "<TD BORDER=\"0\" CELLPADDING=\"4\"><B>" + Html(name) + "</B><BR/>" +
                            Html(block.type_name()) + "<BR/><FONT POINT-SIZE=\"9\">" +
                            Html(look.when) + "</FONT></TD>";
  const std::string row = p.flipped[b] ? PortCell(block, false) + title + PortCell(block, true)
                                       : PortCell(block, true) + title + PortCell(block, false);
  std::string line = Quoted(block.name()) + " [class=" + Quoted(look.cls) +
                     " style=" + Quoted(look.style) + " fillcolor=" + Quoted(look.fill) +
                     " color=" + Quoted(look.border) +
                     " tooltip=" + Quoted(block.name() + " (" + block.type_name() + ", " + look.when + ")");
  if (p.on_path[b]) line += " group=\"forward\"";
  return line + " label=<<TABLE BORDER=\"0\" CELLBORDER=\"0\" CELLSPACING=\"0\"><TR>" + row +
         "</TR></TABLE>>];\n";
}

// The graph's title (the diagram's name and description) and defaults.
void WriteHeader(const LoadedDiagram& loaded, std::ostream& dot) {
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
}

// Subsystem instance `s` as a cluster of its blocks, with the instances in
// it nested inside.
void WriteCluster(const Picture& p, int s, int depth, std::ostream& dot) {
  const std::vector<SubsystemInstance>& subsystems = p.loaded.subsystems;
  const std::string indent(2 * depth, ' ');
  dot << indent << "subgraph " << Quoted("cluster_" + subsystems[s].id) << " {\n"
      << indent << "  graph [label=" << Quoted(subsystems[s].id + " (" +
                                               fs::path(subsystems[s].file).filename().string() + ")")
      << " style=\"rounded,dashed\" color=\"#555555\" fontsize=12 labeljust=l];\n";
  for (int b = 0; b < p.d.num_blocks(); ++b)
    if (p.owners.block[b] == s) dot << indent << "  " << NodeStatement(p, b);
  for (int c = 0; c < static_cast<int>(subsystems.size()); ++c)
    if (p.owners.subsystem[c] == s) WriteCluster(p, c, depth + 1, dot);
  dot << indent << "}\n";
}

// The DOT statement of one wire, from its output's side of the block to
// its input's (the sides a flipped block has swapped), a feedback wire
// reversed for the layout. Its width is written beside an end where it
// runs straight out of its port, turned off its line (labelangle,
// labeldistance), not in its middle, where other wires cross it: at its
// input, which one wire drives; but a feedback wire into an upright
// block's input turns round there, so its width is written at its output.
std::string WireStatement(const Picture& p, const Wire& w) {
  const Block& from = p.d.block(w.from.block);
  const Block& to = p.d.block(w.to.block);
  const std::string tail = Quoted(from.name()) + ":" + Quoted("out_" + from.output(w.from.port).name) +
                           (p.flipped[w.from.block] ? ":w" : ":e");
  const std::string head = Quoted(to.name()) + ":" + Quoted("in_" + to.input(w.to.port).name) +
                           (p.flipped[w.to.block] ? ":e" : ":w");
  const bool at_output = w.reversed && !p.flipped[w.to.block];
  // DOT's head is the input of a forward wire and the output of a reversed one.
  const bool at_dot_head = at_output == w.reversed;
  std::string attributes = std::string(at_dot_head ? "headlabel=" : "taillabel=") +
                           Quoted(std::to_string(w.width)) + " labelangle=-35 labeldistance=1.6" +
                           " tooltip=" + Quoted(from.name() + "." + from.output(w.from.port).name +
                                                " -> " + to.name() + "." + to.input(w.to.port).name);
  if (w.width > 1) attributes += " penwidth=2";
  if (w.reversed) return "  " + head + " -> " + tail + " [dir=back " + attributes + "];\n";
  return "  " + tail + " -> " + head + " [" + attributes + "];\n";
}

}  // namespace

// The phases, in order: the wires and which feed back, the blocks flipped
// and the forward path (PlanPicture); the header; the clusters of the
// subsystem instances, then the blocks outside them; the wires.
std::string DiagramDot(const LoadedDiagram& loaded) {
  const Picture p = PlanPicture(loaded);
  std::ostringstream dot;
  WriteHeader(loaded, dot);
  for (int s = 0; s < static_cast<int>(loaded.subsystems.size()); ++s)
    if (p.owners.subsystem[s] < 0) WriteCluster(p, s, 1, dot);
  for (int b = 0; b < p.d.num_blocks(); ++b)
    if (p.owners.block[b] < 0) dot << "  " << NodeStatement(p, b);
  for (const Wire& w : p.graph.wires) dot << WireStatement(p, w);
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
