#include "blockflow/engine/plugin.h"

#include <gtest/gtest.h>

#include <filesystem>

#include <string>

#include "blockflow/blocks/register.h"
#include "blockflow/engine/load/loader.h"

namespace blockflow {
namespace {

// The test plugins of tests/plugins, built as MODULE libraries.
std::string Plugin(const std::string& name) {
  return std::string(BLOCKFLOW_TEST_PLUGIN_DIR) + "/libblockflow_" + name + ".so";
}

// The InputError that loading `name` into `registry` throws.
InputError LoadError(const std::string& path, BlockRegistry& registry) {
  try {
    LoadPlugin(path, registry, SourceLoc{"test", 3, 7});
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "loading " << path << " did not fail";
  return InputError({});
}

TEST(PluginTest, APluginAddsItsTypesAndIsLoadedOnce) {
  BlockRegistry registry = BuiltinBlockRegistry();
  LoadPlugin(Plugin("test_blocks"), registry, SourceLoc{});
  const BlockType* offset = registry.Find("test_offset");
  ASSERT_NE(offset, nullptr);
  EXPECT_NE(offset->plugin.find("libblockflow_test_blocks.so"), std::string::npos);
  EXPECT_EQ(registry.Find("gain")->plugin, "");
  // The same library again, by another spelling of its path: nothing to do
  // (registering its types again would fail).
  EXPECT_NO_THROW(LoadPlugin(std::string(BLOCKFLOW_TEST_PLUGIN_DIR) + "/./libblockflow_test_blocks.so",
                             registry, SourceLoc{}));
}

TEST(PluginTest, EachBadPluginIsAnInputErrorAtTheCitedPlace) {
  struct Case {
    std::string path, message;
  };
  for (const Case& c : {Case{"/nonexistent/libnope.so", "no such file"},
                        Case{Plugin("no_entry_point"), "no entry point blockflow_plugin_abi_version()"},
                        Case{Plugin("wrong_abi"), "built for plugin ABI " +
                                                      std::to_string(BLOCKFLOW_PLUGIN_ABI_VERSION + 1)},
                        Case{Plugin("registration_throws"), "its registration failed"},
                        Case{Plugin("duplicate_type"), "already exist: 'gain' (built in)"}}) {
    BlockRegistry registry = BuiltinBlockRegistry();
    const size_t types = registry.TypeNames().size();
    InputError e = LoadError(c.path, registry);
    ASSERT_EQ(e.diagnostics().size(), 1u) << c.path;
    EXPECT_EQ(e.diagnostics()[0].kind, ErrorKind::kPlugin);
    EXPECT_EQ(e.diagnostics()[0].loc.line, 3);
    EXPECT_NE(e.diagnostics()[0].message.find(c.message), std::string::npos)
        << e.diagnostics()[0].message;
    // A plugin that fails adds none of its types.
    EXPECT_EQ(registry.TypeNames().size(), types) << c.path;
  }
}

TEST(PluginTest, APluginsTypeClashingWithAnotherPluginNamesThatPlugin) {
  BlockRegistry registry;
  LoadPlugin(Plugin("test_blocks"), registry, SourceLoc{});
  BlockRegistry again;
  LoadPlugin(Plugin("test_blocks"), again, SourceLoc{});
  // Two registries that hold the same library's types: one cannot adopt the
  // other's.
  EXPECT_THROW(registry.AddPlugin("/elsewhere/libcopy.so", again), std::invalid_argument);
  try {
    registry.AddPlugin("/elsewhere/libcopy.so", again);
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'test_offset' (from /"), std::string::npos) << e.what();
  }
}

TEST(PluginTest, ADiagramsPluginsLeaveTheCallersRegistryAlone) {
  const BlockRegistry registry = BuiltinBlockRegistry();
  const std::string yaml = "file_format: 1\n"
                           "plugins: [" + Plugin("test_blocks") + "]\n"
                           "blocks:\n"
                           "  src: {type: constant, value: 1}\n"
                           "  add: {type: test_offset, c: 2}\n"
                           "connections: [src.y -> add.u]\n";
  LoadOptions consent;
  consent.allow_plugins = true;
  LoadedDiagram loaded = LoadDiagramFromString(yaml, "inline.yaml", registry, consent);
  EXPECT_EQ(loaded.diagram->block(loaded.diagram->FindBlock("add")).type_name(), "test_offset");
  EXPECT_EQ(registry.Find("test_offset"), nullptr);
}

TEST(PluginTest, AFactoryThatThrowsIsAnErrorAtItsBlock) {
  const std::string yaml = "file_format: 1\n"
                           "plugins: [" + Plugin("test_blocks") + "]\n"
                           "blocks:\n"
                           "  src: {type: constant, value: 1}\n"
                           "  boom: {type: test_throwing}\n"
                           "connections: [src.y -> boom.u]\n";
  LoadOptions consent;
  consent.allow_plugins = true;
  try {
    LoadDiagramFromString(yaml, "inline.yaml", BuiltinBlockRegistry(), consent);
    FAIL() << "the diagram loaded";
  } catch (const InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u) << e.what();
    const Diagnostic& d = e.diagnostics()[0];
    EXPECT_EQ(d.kind, ErrorKind::kBadValue);
    EXPECT_EQ(d.loc.line, 5);
    EXPECT_EQ(d.loc.column, 3);
    EXPECT_NE(d.message.find("block 'boom' (test_throwing): its factory failed"), std::string::npos)
        << d.message;
  }
}

TEST(PluginTest, PluginsAreRefusedWithoutConsent) {
  const std::string yaml = "file_format: 1\nplugins: [" + Plugin("test_blocks") + "]\n";
  BlockRegistry registry = BuiltinBlockRegistry();
  try {
    LoadDiagramFromString(yaml, "inline.yaml", registry);  // allow_plugins is false by default
    FAIL() << "the diagram loaded";
  } catch (const InputError& e) {
    EXPECT_TRUE(e.Has(ErrorKind::kPlugin));
    EXPECT_EQ(e.diagnostics()[0].loc.line, 2);
    EXPECT_NE(std::string(e.what()).find("pass --allow-plugins"), std::string::npos) << e.what();
  }
  EXPECT_EQ(registry.Find("test_offset"), nullptr);
}

TEST(PluginTest, ConsentLoadsThemEachAnnouncedFirst) {
  const std::string yaml = "file_format: 1\nplugins: [" + Plugin("test_blocks") + "]\n";
  LoadOptions consent;
  consent.allow_plugins = true;
  std::vector<std::string> announced;
  consent.before_plugin = [&](const std::string& path, const SourceLoc& at) {
    announced.push_back(path + " " + at.ToString());
  };
  EXPECT_NO_THROW(LoadDiagramFromString(yaml, "inline.yaml", BuiltinBlockRegistry(), consent));
  ASSERT_EQ(announced.size(), 1u);
  EXPECT_EQ(announced[0], std::filesystem::canonical(Plugin("test_blocks")).string() + " inline.yaml:2:11");
}

TEST(PluginTest, APluginAlreadyLoadedByNameNeedsNoFurtherConsent) {
  BlockRegistry registry = BuiltinBlockRegistry();
  LoadPlugin(Plugin("test_blocks"), registry, SourceLoc{"--plugin"});
  const std::string yaml = "file_format: 1\nplugins: [" + Plugin("test_blocks") + "]\n"
                           "blocks:\n  src: {type: constant, value: 1}\n  add: {type: test_offset, c: 2}\n"
                           "connections: [src.y -> add.u]\n";
  EXPECT_NO_THROW(LoadDiagramFromString(yaml, "inline.yaml", registry));
}

}  // namespace
}  // namespace blockflow
