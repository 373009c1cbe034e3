// libFuzzer entry point for the mesh reader (OBJ, PDS .tab, count-header forms, then the
// polyhedron checks): any input must end in a Mesh or an InputError.
#include <cstdint>
#include <sstream>
#include <string>

#include "srpgnc/io/input_error.hpp"
#include "srpgnc/io/mesh_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    (void)srpgnc::io::parseMesh(in, "fuzz.obj");
  } catch (const srpgnc::io::InputError&) {
  }
  return 0;
}
