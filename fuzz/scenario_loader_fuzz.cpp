// libFuzzer: the scenario loader on any bytes, as a scenario file in scenarios/ (seeded with the shipped
// scenarios, whose `from:` vessels and meshes resolve through the workspace's assets link).
#include "fuzz_workspace.hpp"
#include "vesselsim/scenario/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = vesselsim::fuzz::WriteInput("scenarios/fuzz.yaml", data, size);
  vesselsim::fuzz::ExpectOnlyInputErrors([&] { (void)vesselsim::scenario::LoadScenario(path); });
  return 0;
}
