// Tests of io/precheck: missing, unreadable, empty and non-regular files, binary bytes in text
// formats, headers that declare more than the file holds (Assimp's OutOfMemory.off), and
// truncation of OFF, PLY, STL, GLB and OBJ files. Each message is checked for its wording.
#include "io/precheck.hpp"

#include "io_test_support.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <cstring>
#include <filesystem>

namespace shade::io {
namespace {

namespace fs = std::filesystem;
using test::scratch_dir;
using test::write_file;

::testing::AssertionResult fails_with(const fs::path& path, const std::string& words) {
  const Status s = precheck_model_file(path.string());
  if (s.ok()) return ::testing::AssertionFailure() << path << " passed";
  if (s.message().find(words) == std::string::npos)
    return ::testing::AssertionFailure() << "'" << s.message() << "' does not contain '" << words << "'";
  return ::testing::AssertionSuccess();
}

TEST(Precheck, MissingEmptyDirectoryAndSpecialFiles) {
  const fs::path dir = scratch_dir();
  EXPECT_TRUE(fails_with(dir / "nothing.obj", "no such file"));
  EXPECT_TRUE(fails_with(dir, "is a directory"));
  write_file(dir / "empty.obj", "");
  EXPECT_TRUE(fails_with(dir / "empty.obj", "is empty"));
  EXPECT_TRUE(fails_with("/dev/null", "not a regular file"));
}

TEST(Precheck, UnreadableFile) {
  const fs::path file = scratch_dir() / "locked.obj";
  write_file(file, "v 0 0 0\n");
  ASSERT_EQ(::chmod(file.c_str(), 0), 0);
  EXPECT_TRUE(test::as_unprivileged_user([&] {
    const Status s = precheck_model_file(file.string());
    return !s.ok() && s.message().find("cannot be read: Permission denied") != std::string::npos;
  }));
  ::chmod(file.c_str(), 0644);
}

TEST(Precheck, BinaryBytesInATextFormat) {
  const fs::path file = scratch_dir() / "garbage.obj";
  write_file(file, test::random_bytes(1000, 7));
  EXPECT_TRUE(fails_with(file, "holds binary data, not the text of a .obj file"));
}

TEST(Precheck, OffMemoryBomb) {
  // Assimp's own hostile file: 353,535,235,358 vertices declared in 309 bytes.
  EXPECT_TRUE(fails_with("/usr/share/assimp/models/invalid/OutOfMemory.off",
                         "declares 353535235358 vertices and 6 faces, more than a 309-byte file can hold"));
  const fs::path file = scratch_dir() / "bomb.off";
  write_file(file, "OFF\n999999999 1 0\n0 0 0\n");
  EXPECT_TRUE(fails_with(file, "declares 999999999 vertices"));
}

TEST(Precheck, TruncatedOff) {
  // A cube's header (8 vertices, 6 faces) with 5 data lines left.
  const fs::path file = scratch_dir() / "cut.off";
  write_file(file, "OFF\n8 6 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n");
  EXPECT_TRUE(fails_with(file, "is truncated: its header declares 8 vertices and 6 faces but it has 5 data lines"));
  EXPECT_TRUE(precheck_model_file("/usr/share/assimp/models/OFF/Cube.off").ok());
}

TEST(Precheck, TruncatedPly) {
  const fs::path dir = scratch_dir();
  const std::string header =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  write_file(dir / "whole.ply", header + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_TRUE(precheck_model_file((dir / "whole.ply").string()).ok()) << precheck_model_file((dir / "whole.ply").string()).message();
  write_file(dir / "cut.ply", header + "0 0 0\n1 0 0\n");
  EXPECT_TRUE(fails_with(dir / "cut.ply", "is truncated: its header declares 4 elements but it has 2 data lines"));
  // Binary: 100 vertices of three floats need 1200 bytes; 24 are there.
  write_file(dir / "cut_binary.ply",
             "ply\nformat binary_little_endian 1.0\nelement vertex 100\nproperty float x\nproperty float y\n"
             "property float z\nend_header\n" + std::string(24, '\0'));
  EXPECT_TRUE(fails_with(dir / "cut_binary.ply", "declares at least 1200 bytes of data but the file has 24"));
}

TEST(Precheck, TruncatedStl) {
  const fs::path dir = scratch_dir();
  // Binary: an 80-byte header, a count of 10 triangles (50 bytes each), 2 of them present.
  std::string stl(80, ' ');
  const std::uint32_t count = 10;
  stl.append(reinterpret_cast<const char*>(&count), 4);
  stl.append(100, '\0');
  write_file(dir / "cut.stl", stl);
  EXPECT_TRUE(fails_with(dir / "cut.stl", "a binary STL with 10 triangles needs 584 bytes, the file has 184"));
  write_file(dir / "cut_ascii.stl", "solid cut\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n");
  EXPECT_TRUE(fails_with(dir / "cut_ascii.stl", "must end with 'endsolid'"));
  EXPECT_TRUE(precheck_model_file("/usr/share/assimp/models/STL/Spider_binary.stl").ok());
}

TEST(Precheck, TruncatedGlb) {
  const std::string glb = test::read_file("/usr/share/assimp/models/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb");
  ASSERT_GT(glb.size(), 1000u);
  const fs::path file = scratch_dir() / "cut.glb";
  write_file(file, glb.substr(0, glb.size() / 2));
  EXPECT_TRUE(fails_with(file, "is truncated: its GLB header declares " + std::to_string(glb.size()) + " bytes"));
}

TEST(Precheck, TruncatedObj) {
  const fs::path dir = scratch_dir();
  write_file(dir / "cut_face.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf ");
  EXPECT_TRUE(fails_with(dir / "cut_face.obj", "is truncated: its last line 'f' is an incomplete 'f' statement"));
  write_file(dir / "cut_vertex.obj", "v 0 0 0\nv 1 0");
  EXPECT_TRUE(fails_with(dir / "cut_vertex.obj", "incomplete 'v' statement"));
  write_file(dir / "whole.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3");
  EXPECT_TRUE(precheck_model_file((dir / "whole.obj").string()).ok());
}

}  // namespace
}  // namespace shade::io
