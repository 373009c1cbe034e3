// libFuzzer entry point for the scenario reader (YAML -> SimConfig): any input must end in a
// SimConfig or an InputError, never a crash, a hang or a sanitizer report. Built with clang
// when SRPGNC_FUZZERS=ON; docs/reliability.md says how to run it for longer.
#include <cstdint>
#include <string>

#include "srpgnc/io/input_error.hpp"
#include "srpgnc/io/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)srpgnc::io::parseScenario(text, "fuzz.yaml", SRPGNC_PAPER_DIR);
  } catch (const srpgnc::io::InputError&) {
  }
  return 0;
}
