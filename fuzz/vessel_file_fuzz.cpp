// libFuzzer: a vessel file (the target of a scenario's `vessel: {from: ...}`) on any bytes, read through
// a fixed scenario that uses it (seeded with assets/vessels/*.yaml).
#include "fuzz_workspace.hpp"
#include "vesselsim/scenario/scenario.hpp"

namespace {

const std::string& ScenarioUsingTheVessel() {
  static const std::string path = [] {
    const std::string text = "name: fuzz_vessel\nvessel:\n  from: ../vessels/fuzz.yaml\n"
                             "simulation: {dt_s: 0.002, duration_s: 1, seed: 1}\n";
    return vesselsim::fuzz::WriteInput("scenarios/uses_vessel.yaml", reinterpret_cast<const uint8_t*>(text.data()),
                                       text.size());
  }();
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  vesselsim::fuzz::WriteInput("vessels/fuzz.yaml", data, size);
  vesselsim::fuzz::ExpectOnlyInputErrors([&] { (void)vesselsim::scenario::LoadScenario(ScenarioUsingTheVessel()); });
  return 0;
}
