// structure_test.cpp — deep and shared hierarchies, and files that are not
// regular files: no stack overflow, no exponential walk, no blocking open.
// Each case is written here, small, and vkray must exit 2 (or render) in
// seconds, with no signal.
#include <sys/stat.h>

#include "hostile/hostile_fixture.h"

namespace vkray::hostile {
namespace {

using Structure = Hostile;

void expect_refused(const Outcome& run, const std::string& first_line, double seconds = 20) {
  EXPECT_EQ(run.signal, 0) << run.describe();
  EXPECT_FALSE(run.timed_out) << run.describe();
  EXPECT_EQ(run.status, 2) << run.describe();
  EXPECT_EQ(run.first_line(), first_line) << run.describe();
  EXPECT_LT(run.seconds, seconds) << run.describe();
}

/// A glTF file with `nodes` (a JSON array's text) and one scene of node 0.
std::string gltf_with_nodes(const std::string& nodes) {
  return R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": )" + nodes +
         "}";
}

TEST_F(Structure, GltfNodeChainOf20000IsRefusedAtTheDepthLimit) {
  std::string nodes = "[";
  for (int i = 0; i < 20000; ++i) nodes += "{\"children\": [" + std::to_string(i + 1) + "]},";
  nodes += "{}]";
  write_file(dir / "chain.gltf", gltf_with_nodes(nodes));
  expect_refused(vkray(render_args("chain.gltf")),
                 "vkray: error: chain.gltf: nodes[1000]: the node hierarchy is more than 1000 nodes "
                 "deep (vkray's limit)");
  EXPECT_FALSE(fs::exists(dir / "out.png"));
}

TEST_F(Structure, GltfSharedNodesAreRefusedBeforeTheyDouble) {
  std::string nodes = "[";
  for (int i = 0; i < 60; ++i)
    nodes += "{\"children\": [" + std::to_string(i + 1) + ", " + std::to_string(i + 1) + "]},";
  nodes += "{}]";
  write_file(dir / "dag.gltf", gltf_with_nodes(nodes));
  expect_refused(vkray(render_args("dag.gltf")),
                 "vkray: error: dag.gltf: nodes[1]: the node is a child of nodes[0] and of nodes[0] "
                 "(glTF 2.0 section 3.5.3: a node has at most one parent)");
}

TEST_F(Structure, JsonNested30000DeepIsRefusedAtTheNestingLimit) {
  std::string text = R"({"format": "vkray-scene", "version": 1, "shapes": [)";
  for (int i = 0; i < 30000; ++i) text += R"({"type": "node", "children": [)";
  text += std::string(30000, ']') + "]}"; // never read: the scan stops first
  write_file(dir / "nest.json", text);
  // the column of the 2065th open bracket
  std::size_t column = 0;
  for (int open = 0; open < 2065; ++column)
    if (text[column] == '[' || text[column] == '{') ++open;
  expect_refused(vkray(render_args("nest.json")),
                 "vkray: error: nest.json:1:" + std::to_string(column) +
                     ": the JSON nests arrays and objects more than 2064 deep");
}

TEST_F(Structure, GltfExtrasNested30000DeepIsRefused) {
  const std::string extras = std::string(30000, '[') + std::string(30000, ']');
  write_file(dir / "extras.gltf", R"({"asset": {"version": "2.0", "extras": )" + extras + "}}");
  const Outcome run = vkray(render_args("extras.gltf"));
  EXPECT_EQ(run.status, 2) << run.describe();
  EXPECT_EQ(run.signal, 0) << run.describe();
  EXPECT_TRUE(run.first_line().ends_with(": the JSON nests arrays and objects more than 2064 deep"))
      << run.describe();
}

TEST_F(Structure, LuaChainOf100000NodesRendersInLinearTime) {
  // bottom-up, as a script builds a long chain: each new node takes the chain so far
  write_file(dir / "chain.lua",
             lua_scene("local n = gr.sphere('s')\n"
                       "for i = 1, 100000 do local p = gr.node('n' .. i); p:add_child(n); n = p end\n"
                       "root = gr.node('root'); root:add_child(n)"));
  const Outcome run = vkray(render_args("chain.lua"), Limits{.timeout_s = 120});
  EXPECT_EQ(run.signal, 0) << run.describe();
  EXPECT_EQ(run.status, 0) << run.describe();
  EXPECT_LT(run.seconds, 60) << "quadratic? " << run.describe();
  EXPECT_TRUE(fs::is_regular_file(dir / "out.png"));
}

TEST_F(Structure, LuaDagThatDoublesIsRefusedBeforeFlattening) {
  write_file(dir / "dag.lua",
             lua_scene("local n = gr.sphere('s')\n"
                       "for i = 1, 60 do local p = gr.node('n' .. i); p:add_child(n); p:add_child(n); n = p end\n"
                       "root = gr.node('root'); root:add_child(n)"));
  Limits limits;
  limits.address_space = 2ull << 30;
  expect_refused(vkray(render_args("dag.lua"), limits),
                 "vkray: error: dag.lua:4: gr.render: argument 1 (root): the node tree expands to "
                 "more than 4194304 shapes (each path from the root is one instance)");
}

/// A FIFO (nobody writes it: an open that waits would wait forever).
void make_fifo(const fs::path& path) { ASSERT_EQ(::mkfifo(path.c_str(), 0644), 0) << path; }

const std::string fifo_problem = "cannot open file: it is a FIFO (named pipe), not a regular file";

TEST_F(Structure, FifoAsSceneIsRefused) {
  for (const std::string name : {"fifo.json", "fifo.gltf", "fifo.glb", "fifo.lua", "fifo.xml"}) {
    make_fifo(dir / name);
    expect_refused(vkray(render_args(name)), "vkray: error: " + name + ": " + fifo_problem, 10);
  }
}

TEST_F(Structure, FifoAsMeshIsRefused) {
  for (const std::string name : {"fifo.obj", "fifo.ply"}) {
    make_fifo(dir / name);
    write_file(dir / "scene.json",
               small_json_scene("", R"({"type": "mesh", "file": ")" + name + R"("})"));
    const Outcome run = vkray(render_args("scene.json"));
    EXPECT_EQ(run.status, 2) << run.describe();
    EXPECT_FALSE(run.timed_out) << run.describe();
    EXPECT_NE(run.first_line().find(fifo_problem), std::string::npos) << run.describe();
  }
}

TEST_F(Structure, FifoAsMtllibIsRefused) {
  make_fifo(dir / "fifo.mtl");
  write_file(dir / "tri.obj", "mtllib fifo.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl red\nf 1 2 3\n");
  write_file(dir / "scene.json", small_json_scene("", R"({"type": "mesh", "file": "tri.obj"})"));
  const Outcome run = vkray(render_args("scene.json"));
  EXPECT_EQ(run.status, 2) << run.describe();
  EXPECT_FALSE(run.timed_out) << run.describe();
  EXPECT_NE(run.first_line().find("material library (mtllib) fifo.mtl: " + fifo_problem),
            std::string::npos)
      << run.describe();
}

TEST_F(Structure, FifoAsGltfBufferIsRefused) {
  make_fifo(dir / "fifo.bin");
  write_file(dir / "buffer.gltf",
             R"({"asset": {"version": "2.0"}, "buffers": [{"uri": "fifo.bin", "byteLength": 12}]})");
  const Outcome run = vkray(render_args("buffer.gltf"));
  EXPECT_EQ(run.status, 2) << run.describe();
  EXPECT_FALSE(run.timed_out) << run.describe();
  EXPECT_NE(run.first_line().find(fifo_problem), std::string::npos) << run.describe();
}

TEST_F(Structure, FifoAsLuaMeshIsRefused) {
  make_fifo(dir / "fifo.obj");
  write_file(dir / "mesh.lua", lua_scene("root = gr.node('root')\nroot:add_child(gr.mesh('m', 'fifo.obj'))"));
  const Outcome run = vkray(render_args("mesh.lua"));
  EXPECT_EQ(run.status, 2) << run.describe();
  EXPECT_FALSE(run.timed_out) << run.describe();
  EXPECT_NE(run.first_line().find(fifo_problem), std::string::npos) << run.describe();
}

TEST_F(Structure, DevZeroAndDevUrandomAreNotRegularFiles) {
  fs::create_symlink("/dev/zero", dir / "zero.json");
  fs::create_symlink("/dev/urandom", dir / "random.ply");
  expect_refused(vkray(render_args("zero.json")),
                 "vkray: error: zero.json: cannot open file: it is a character device, not a regular file");
  write_file(dir / "scene.json", small_json_scene("", R"({"type": "mesh", "file": "random.ply"})"));
  const Outcome run = vkray(render_args("scene.json"));
  EXPECT_EQ(run.status, 2) << run.describe();
  EXPECT_NE(run.first_line().find("it is a character device, not a regular file"), std::string::npos)
      << run.describe();
}

TEST_F(Structure, SymlinkLoopIsBadInput) {
  fs::create_symlink("b.json", dir / "a.json");
  fs::create_symlink("a.json", dir / "b.json");
  expect_refused(vkray(render_args("a.json")),
                 "vkray: error: a.json: cannot open file: too many levels of symbolic links (a "
                 "symbolic link loop?)");
}

TEST_F(Structure, PlyHeaderOf100000PropertiesParsesInLinearTime) {
  std::string header = "ply\nformat ascii 1.0\nelement vertex 3\n";
  for (int i = 0; i < 100000; ++i) header += "property float p" + std::to_string(i) + "\n";
  header += "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  write_file(dir / "wide.ply", header);
  write_file(dir / "scene.json", small_json_scene("", R"({"type": "mesh", "file": "wide.ply"})"));
  const Outcome run = vkray(render_args("scene.json"), Limits{.timeout_s = 60});
  EXPECT_EQ(run.signal, 0) << run.describe();
  EXPECT_EQ(run.status, 2) << run.describe(); // no x, y, z; and no vertex data
  EXPECT_LT(run.seconds, 20) << run.describe();
}

} // namespace
} // namespace vkray::hostile
