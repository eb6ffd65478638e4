#pragma once
// explore::PolicyPlugin: policies a Planner can name beyond its built-in ones (the heuristics, random and
// the frontier baselines), handed to it in PlannerConfig::policy_plugins by the component that makes
// them: explore::learned_policies() (explore/model.h, explore::learn) for explore:MODEL_FILE,
// explore::callback_policies() (explore/environment.h, the full library) for callback:NAME.
// Opaque: only the library makes and reads one, so a component adds policies without the Planner's
// component depending on it.

namespace explore {

struct PolicyPlugin;

}  // namespace explore
