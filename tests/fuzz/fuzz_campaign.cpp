// libFuzzer entry point for the campaign reader: any input, written to a temporary file (seed the
// corpus with campaigns whose `base:` is an absolute path), must end in a CampaignSpec (then case
// 0 is drawn) or an InputError, never a crash, a hang or a sanitizer report. Built with clang when
// SRPGNC_FUZZERS=ON; docs/reliability.md says how to run it.
#include <unistd.h>

#include <cstdint>
#include <fstream>
#include <string>

#include "srpgnc/io/campaign.hpp"
#include "srpgnc/io/input_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/srpgnc_fuzz_campaign_" + std::to_string(getpid()) + ".yaml";
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  try {
    const srpgnc::io::CampaignSpec spec = srpgnc::io::loadCampaign(path);
    (void)srpgnc::io::drawCase(spec, 0);
  } catch (const srpgnc::io::InputError&) {
  }
  return 0;
}
