// Fuzz target: experiment configuration (YAML) as `explore eval` / `train` read it. Parses the text,
// reads and validates the experiment and the train section, checks for unknown keys and serialises
// the resolved configuration (what results.json and config.json hold). Builds no world.
#include <cstdint>
#include <string>

#include "explore/error.h"
#include "explore/experiment/config_tree.h"
#include "explore/experiment/experiment.h"
#include "explore/learn/trainer.h"
#include "explore/experiment/standard_policies.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    explore::ConfigTree tree = explore::ConfigTree::from_string(text, "fuzz.yaml");
    const explore::ExperimentConfig config = explore::read_experiment(tree, explore::standard_policies());
    explore::read_train_config(tree);
    tree.check_unknown_keys();
    (void)tree.resolved().dump(2);
    (void)config.instance_count();
  } catch (const explore::InputError& e) {
    fuzz::caught(e);
  }
  return 0;
}
