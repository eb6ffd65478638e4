// The policy registry is the one list of policy names and kinds (policy/policy.h registered_policies):
// each entry's kind is what the policy it builds says it is in its about(), the default `policies` list
// is its entries marked so, and `explore policies` prints it for the scripts.
#include <gtest/gtest.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "explore/learn/learned_policy.h"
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
  for (const PolicyInfo& info : registered_policies()) {
    if (info.name.find(':') != std::string::npos) continue;  // a family: built with an argument
    const auto about = nlohmann::json::parse(make_policy(info.name, settings)->about());
    EXPECT_EQ(about["kind"], info.kind) << info.name;
    EXPECT_FALSE(info.description.empty()) << info.name;
    ++checked;
  }
  EXPECT_GE(checked, 15u);
}

TEST(PolicyRegistry, TheDefaultListIsTheEntriesMarkedSoAndFamiliesAreListedOnceRegistered) {
  std::vector<std::string> marked;
  for (const PolicyInfo& info : registered_policies())
    if (info.in_default_list) marked.push_back(info.name);
  EXPECT_EQ(marked, builtin_policy_names());
  register_learned_policies();
  register_learned_policies();  // registering twice lists it once
  std::size_t learned = 0;
  for (const PolicyInfo& info : registered_policies()) {
    if (info.kind != "learned") continue;
    EXPECT_EQ(info.name, "explore:MODEL_FILE");
    ++learned;
  }
  EXPECT_EQ(learned, 1u);
}

}  // namespace
}  // namespace explore
