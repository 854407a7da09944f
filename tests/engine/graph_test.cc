#include "blockflow/engine/tools/graph.h"

#include <gtest/gtest.h>

#include <regex>
#include <string>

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
  EXPECT_TRUE(Contains(dot, "\"ref\":\"out_y\":e -> \"ctrl\":\"in_r\":w [label=\"3\""));
  EXPECT_TRUE(Contains(dot, "\"ctrl\":\"out_u\":e -> \"mux\":\"in_u1\":w [label=\"3\""));
  EXPECT_TRUE(Contains(dot, "\"thrust\":\"out_y\":e -> \"mux\":\"in_u0\":w [label=\"1\""));
  EXPECT_TRUE(Contains(dot, "\"mux\":\"out_y\":e -> \"mixer\":\"in_U\":w [label=\"4\""));
  EXPECT_TRUE(Contains(dot, "\"mixer\":\"out_omega\":e -> \"rotors\":\"in_omega\":w [label=\"4\""));
  EXPECT_TRUE(Contains(dot, "\"rotors\":\"out_tau\":e -> \"plant\":\"in_tau\":w [label=\"3\""));
  // The observer feeds back: it is flipped (inputs on its right, outputs on
  // its left) and its wires are reversed for the layout.
  EXPECT_TRUE(Contains(dot, "\"ctrl\":\"in_z\":w -> \"observer\":\"out_z\":w [dir=back label=\"9\""));
  EXPECT_TRUE(Contains(dot, "\"observer\":\"in_y\":e -> \"plant\":\"out_angles\":e [dir=back label=\"3\""));
  EXPECT_TRUE(Contains(dot, "\"observer\":\"in_u\":e -> \"rotors\":\"out_tau\":e [dir=back label=\"3\""));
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
