// The policy registry is the one list of policy names and kinds (policy/policy.h PolicyRegistry):
// each entry's kind is what the policy it builds says it is in its about(), the default `policies` list
// is its entries marked so, and `explore policies` prints it for the scripts.
#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "explore/error.h"
#include "explore/experiment/standard_policies.h"
#include "explore/policy/hallucinating_oracle.h"
#include "explore/policy/policy.h"
#include "explore/world/generator.h"

namespace explore {
namespace {

TEST(PolicyRegistry, EachEntrysKindIsTheKindItsPolicySaysItIs) {
  PolicySettings settings;
  auto pool = std::make_shared<HallucinationPool>();  // the hallucinating oracle needs one to be built
  GeneratorConfig g("periphery_blocks");
  g.width = g.height = 40;
  auto world = std::make_shared<const World>(generate_world(g, 1));
  pool->groups.push_back({world->geometry, {world}});
  settings.pool = pool;
  std::size_t checked = 0;
  for (const PolicyInfo& info : standard_policies()->policies()) {
    if (info.name.find(':') != std::string::npos) continue;  // a family: built with an argument
    const auto about = nlohmann::json::parse(standard_policies()->make(info.name, settings)->about());
    EXPECT_EQ(about["kind"], info.kind) << info.name;
    EXPECT_FALSE(info.description.empty()) << info.name;
    ++checked;
  }
  EXPECT_GE(checked, 15u);
}

TEST(PolicyRegistry, TheDefaultListIsTheEntriesMarkedSoAndTheStandardOneHasTheLearnedFamilyOnce) {
  const auto standard = standard_policies();
  std::vector<std::string> marked;
  for (const PolicyInfo& info : standard->policies())
    if (info.in_default_list) marked.push_back(info.name);
  EXPECT_EQ(marked, PolicyRegistry::default_names());
  std::size_t learned = 0;
  for (const PolicyInfo& info : standard->policies()) {
    if (info.kind != "learned") continue;
    EXPECT_EQ(info.name, "explore:MODEL_FILE");
    ++learned;
  }
  EXPECT_EQ(learned, 1u);
  EXPECT_NO_THROW(standard->check("average_entropy"));
  EXPECT_THROW(standard->check("explore:"), InputError);  // a family's own check: no model file named
}

// Registries are values: a family added to one is in no other, so nothing a caller did before (a
// Python user registering a callback, a test) changes what another registry knows.
TEST(PolicyRegistry, AFamilyBelongsToTheRegistryItWasAddedTo) {
  PolicyRegistry bare, with_family;
  with_family.add_family({"test:", "ARG", "baseline", "a test family",
                          [](const std::string&, const std::string&, const PolicySettings&) {
                            return PolicyRegistry().make("random", {});
                          },
                          [](const std::string& arg) {
                            if (arg != "ok") throw InputError("policies: test:" + arg + " is not ok");
                          }});
  EXPECT_NO_THROW(with_family.check("test:ok"));
  EXPECT_THROW(with_family.check("test:bad"), InputError);
  EXPECT_EQ(with_family.make("test:ok", {})->name(), "random");
  try {
    bare.check("test:ok");
    ADD_FAILURE() << "a bare registry knows the family";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown policy 'test:ok'"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find("test:ARG"), std::string::npos) << e.what();
  }
  EXPECT_EQ(bare.policies().size() + 1, with_family.policies().size());
  EXPECT_THROW(with_family.add_family({"test:", "X", "baseline", "again", nullptr, nullptr}), std::logic_error);
  // The standard registry is built anew on each call: the test family is not in it.
  for (const PolicyInfo& info : standard_policies()->policies()) EXPECT_NE(info.name, "test:ARG");
}

}  // namespace
}  // namespace explore
