// libshadegl exports the OpenGL and OSMesa C names and nothing else (nm -D of the built
// library), and OSMesaGetProcAddress knows every exported name.
#include <GL/osmesa.h>

#include <dlfcn.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <set>
#include <sstream>
#include <string>

namespace {

std::set<std::string> exported_names() {
  std::set<std::string> names;
  const std::string command = std::string("nm -D --defined-only ") + SHADEGL_LIBRARY;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return names;
  char line[512];
  while (std::fgets(line, sizeof line, pipe) != nullptr) {
    std::istringstream fields(line);
    std::string address, type, name;
    if (fields >> address >> type >> name) names.insert(name);
  }
  pclose(pipe);
  return names;
}

TEST(GlExports, OnlyGlAndOsmesaNames) {
  const std::set<std::string> names = exported_names();
  ASSERT_GT(names.size(), 190u) << "nm found too few symbols in " << SHADEGL_LIBRARY;
  for (const std::string& n : names)
    EXPECT_TRUE(n.rfind("gl", 0) == 0 || n.rfind("OSMesa", 0) == 0) << "exported: " << n;
  EXPECT_TRUE(names.count("glBegin"));
  EXPECT_TRUE(names.count("glInterleavedArrays"));
  EXPECT_TRUE(names.count("OSMesaCreateContextAttribs"));
}

TEST(GlExports, ProcAddressKnowsEveryExport) {
  for (const std::string& n : exported_names()) {
    void* direct = dlsym(RTLD_DEFAULT, n.c_str());
    EXPECT_NE(direct, nullptr) << n;
    EXPECT_EQ(reinterpret_cast<void*>(OSMesaGetProcAddress(n.c_str())), direct) << n;
  }
}

}  // namespace
