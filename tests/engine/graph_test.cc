#include "blockflow/engine/tools/graph.h"

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "blockflow/blocks/register.h"

namespace blockflow {
namespace {

std::string Dot(const std::string& diagram) {
  return DiagramDot(
      LoadDiagram(std::string(BLOCKFLOW_SOURCE_DIR) + "/diagrams/" + diagram, BuiltinBlockRegistry()));
}

// The DOT statement that declares node `id`.
std::string NodeLine(const std::string& dot, const std::string& id) {
  const size_t at = dot.find("\n  \"" + id + "\" [");
  if (at == std::string::npos) return "";
  return dot.substr(at + 1, dot.find('\n', at + 1) - at - 1);
}

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// Whether node `id` is drawn flipped: its outputs on its left, before its
// title, and its inputs on its right.
bool Flipped(const std::string& dot, const std::string& id) {
  const std::string line = NodeLine(dot, id);
  const size_t output = line.find("PORT=\"out_");
  return output != std::string::npos && output < line.find("<B>");
}

// The DOT statements of the wires (every line with " -> ").
std::vector<std::string> WireLines(const std::string& dot) {
  std::vector<std::string> lines;
  std::istringstream in(dot);
  for (std::string line; std::getline(in, line);)
    if (Contains(line, " -> ")) lines.push_back(line);
  return lines;
}

// fig3_smc_leso.yaml with its observer declared before its plant.
std::string Fig3WithTheObserverFirst() {
  std::ifstream in(std::string(BLOCKFLOW_SOURCE_DIR) + "/diagrams/fig3_smc_leso.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  const size_t plant = yaml.find("\n  plant:");
  const size_t observer = yaml.find("\n  observer:");
  const size_t observer_end = yaml.find('\n', observer + 1);
  const std::string line = yaml.substr(observer, observer_end - observer);
  yaml.erase(observer, observer_end - observer);
  yaml.insert(plant, line);
  return yaml;
}

TEST(GraphTest, Fig3HasEveryBlockWithItsTypeAndPorts) {
  const std::string dot = Dot("fig3_smc_leso.yaml");
  EXPECT_TRUE(Contains(dot, "rankdir=LR"));
  for (const char* block : {"ref", "ctrl", "thrust", "mux", "mixer", "rotors", "plant", "observer",
                            "noise", "wind"}) {
    const std::string line = NodeLine(dot, block);
    ASSERT_FALSE(line.empty()) << block << " is not a node:\n" << dot;
    EXPECT_TRUE(Contains(line, std::string("<B>") + block + "</B>")) << line;
  }
  EXPECT_TRUE(Contains(NodeLine(dot, "ctrl"), "<BR/>smc<BR/>"));
  EXPECT_TRUE(Contains(NodeLine(dot, "plant"), "<BR/>quadrotor_attitude<BR/>"));
  // Ports are named slots.
  for (const char* port : {"in_z", "in_r", "in_rdot", "in_rddot", "out_u", "out_s"})
    EXPECT_TRUE(Contains(NodeLine(dot, "ctrl"), std::string("PORT=\"") + port + "\"")) << port;
}

TEST(GraphTest, Fig3WiresCarryTheirWidths) {
  const std::string dot = Dot("fig3_smc_leso.yaml");
  // Forward wires, left to right.
  EXPECT_TRUE(Contains(dot, "\"ref\":\"out_y\":e -> \"ctrl\":\"in_r\":w [headlabel=\"3\""));
  EXPECT_TRUE(Contains(dot, "\"ctrl\":\"out_u\":e -> \"mux\":\"in_u1\":w [headlabel=\"3\""));
  EXPECT_TRUE(Contains(dot, "\"thrust\":\"out_y\":e -> \"mux\":\"in_u0\":w [headlabel=\"1\""));
  EXPECT_TRUE(Contains(dot, "\"mux\":\"out_y\":e -> \"mixer\":\"in_U\":w [headlabel=\"4\""));
  EXPECT_TRUE(Contains(dot, "\"mixer\":\"out_omega\":e -> \"rotors\":\"in_omega\":w [headlabel=\"4\""));
  EXPECT_TRUE(Contains(dot, "\"rotors\":\"out_tau\":e -> \"plant\":\"in_tau\":w [headlabel=\"3\""));
  // The observer feeds back: it is flipped (inputs on its right, outputs on
  // its left) and its wires are reversed for the layout. Each width is
  // written at the wire's input (the DOT tail of a reversed wire), but the
  // observer's estimate's at the observer, as it turns round into ctrl.z.
  EXPECT_TRUE(Contains(dot, "\"ctrl\":\"in_z\":w -> \"observer\":\"out_z\":w [dir=back headlabel=\"9\""));
  EXPECT_TRUE(Contains(dot, "\"observer\":\"in_y\":e -> \"plant\":\"out_angles\":e [dir=back taillabel=\"3\""));
  EXPECT_TRUE(Contains(dot, "\"observer\":\"in_u\":e -> \"rotors\":\"out_tau\":e [dir=back taillabel=\"3\""));
  // Thirteen connections, thirteen wires.
  const std::regex wire(":[ew] -> ");
  EXPECT_EQ(std::distance(std::sregex_iterator(dot.begin(), dot.end(), wire), std::sregex_iterator()), 13);
}

TEST(GraphTest, DiscreteAndContinuousBlocksAreToldApart) {
  const std::string dot = Dot("fig3_smc_leso.yaml");
  for (const char* block : {"ctrl", "noise"}) {
    const std::string line = NodeLine(dot, block);
    EXPECT_TRUE(Contains(line, "class=\"discrete\"")) << line;
    EXPECT_TRUE(Contains(line, "style=\"filled,rounded,bold\"")) << line;
    EXPECT_TRUE(Contains(line, "Ts = 0.02 s")) << line;
  }
  for (const char* block : {"plant", "observer", "wind"}) {
    const std::string line = NodeLine(dot, block);
    EXPECT_TRUE(Contains(line, "class=\"continuous\"")) << line;
    EXPECT_TRUE(Contains(line, "style=\"filled\"")) << line;
    EXPECT_TRUE(Contains(line, ">continuous<")) << line;
  }
  EXPECT_TRUE(Contains(NodeLine(dot, "thrust"), "class=\"constant\""));
  // The forward path keeps to one line.
  for (const char* block : {"ref", "ctrl", "mux", "mixer", "rotors", "plant"})
    EXPECT_TRUE(Contains(NodeLine(dot, block), "group=\"forward\"")) << block;
  EXPECT_FALSE(Contains(NodeLine(dot, "observer"), "group="));
}

// The forward path (reference, law, mixer, rotors, plant) reads left to
// right with every block upright; only the observer, which only feeds back,
// is flipped onto the return path, whichever order the file declares them in.
TEST(GraphTest, Fig3OnlyTheObserverIsFlipped) {
  const std::string path = std::string(BLOCKFLOW_SOURCE_DIR) + "/diagrams/fig3_smc_leso.yaml";
  const std::string observer_first = Fig3WithTheObserverFirst();
  ASSERT_LT(observer_first.find("observer:"), observer_first.find("plant:"));
  for (const std::string& dot :
       {Dot("fig3_smc_leso.yaml"),
        DiagramDot(LoadDiagramFromString(observer_first, path, BuiltinBlockRegistry()))}) {
    for (const char* block : {"ref", "ctrl", "thrust", "mux", "mixer", "rotors", "plant", "noise", "wind"})
      EXPECT_FALSE(Flipped(dot, block)) << block << ": " << NodeLine(dot, block);
    EXPECT_TRUE(Flipped(dot, "observer")) << NodeLine(dot, "observer");
    // The plant's wires leave from its right and come in on its left.
    EXPECT_TRUE(Contains(dot, "\"rotors\":\"out_tau\":e -> \"plant\":\"in_tau\":w ")) << dot;
    EXPECT_TRUE(Contains(dot, "\"observer\":\"in_y\":e -> \"plant\":\"out_angles\":e [dir=back ")) << dot;
    for (const char* block : {"ref", "ctrl", "mux", "mixer", "rotors", "plant"})
      EXPECT_TRUE(Contains(NodeLine(dot, block), "group=\"forward\"")) << block;
    EXPECT_FALSE(Contains(NodeLine(dot, "observer"), "group="));
  }
}

// A wire's width is written beside an end where the wire runs straight out
// of its port, turned off its line: at its input (one wire each), or, for
// a feedback wire that turns round into an upright block's input, at its
// output. Never as a label in its middle, where other wires cross it.
TEST(GraphTest, WidthLabelsSitBesideAStraightEnd) {
  const std::string dot = Dot("fig3_smc_leso.yaml");
  const std::vector<std::string> wires = WireLines(dot);
  ASSERT_EQ(wires.size(), 13u);
  for (const std::string& wire : wires) {
    EXPECT_NE(Contains(wire, "headlabel=\""), Contains(wire, "taillabel=\"")) << wire;
    EXPECT_FALSE(Contains(wire, " label=") || Contains(wire, "[label=")) << wire;
    EXPECT_FALSE(Contains(wire, "xlabel=")) << wire;
    EXPECT_TRUE(Contains(wire, " labelangle=")) << wire;
    EXPECT_TRUE(Contains(wire, " labeldistance=")) << wire;
  }
  // Which end each has is asserted in Fig3WiresCarryTheirWidths: the
  // input's, except the observer's estimate, which turns round into ctrl.z.
}

TEST(GraphTest, SubsystemInstancesAreClusters) {
  const std::string dot = Dot("fig3_smc_leso_channels.yaml");
  for (const char* axis : {"roll", "pitch", "yaw"}) {
    const std::string cluster = std::string("subgraph \"cluster_") + axis + "\" {";
    const size_t begin = dot.find(cluster);
    ASSERT_NE(begin, std::string::npos) << axis << "\n" << dot;
    const size_t end = dot.find("\n  }\n", begin);
    const std::string body = dot.substr(begin, end - begin);
    EXPECT_TRUE(Contains(body, std::string("label=\"") + axis + " (channel.yaml)\"")) << body;
    // Its blocks, by their flat ids, shown by their names in the instance.
    EXPECT_TRUE(Contains(body, std::string("\"") + axis + "/ctrl\" [")) << body;
    EXPECT_TRUE(Contains(body, std::string("\"") + axis + "/observer\" [")) << body;
    EXPECT_TRUE(Contains(body, "<B>ctrl</B>")) << body;
  }
  EXPECT_TRUE(NodeLine(dot, "plant").size() > 0);
  EXPECT_FALSE(Contains(NodeLine(dot, "plant"), "cluster"));
}

}  // namespace
}  // namespace blockflow
