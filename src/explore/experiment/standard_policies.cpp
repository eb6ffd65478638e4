#include "explore/experiment/standard_policies.h"

#include "explore/learn/learned_policy.h"

namespace explore {

std::shared_ptr<const PolicyRegistry> standard_policies() {
  auto registry = std::make_shared<PolicyRegistry>();
  add_learned_policies(*registry);
  return registry;
}

}  // namespace explore
