// The step-by-step simulator (include/explore/environment.h): explore eval's instances and seeds, one
// episode at a time, and the callback policies that let code outside the library be evaluated.
#include "explore/environment.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>

#include "explore/error.h"
#include "explore/episode/episode.h"
#include "explore/episode/policy.h"
#include "explore/eval/evaluate.h"
#include "explore/eval/prior_pool.h"
#include "explore/experiment/config_tree.h"
#include "explore/experiment/experiment.h"
#include "explore/experiment/instances.h"
#include "explore/learn/features.h"
#include "explore/api/api_policies.h"
#include "explore/experiment/standard_policies.h"
#include "explore/learn/trainer.h"
#include "explore/policy/policy.h"

namespace explore {
namespace {

/// Every feature but the neighbourhood ones (17-19 of learn/features.h) and those of the way and the
/// frontier (20-23), each group unless asked for.
FeatureMask observed_features(bool neighbourhood, bool routes) {
  FeatureMask m = FeatureMask::all();
  if (!neighbourhood)
    for (const char* name : {"nearby_gain_share", "nearby_count_share", "gain_rate_rel"})
      m.on[static_cast<std::size_t>(feature_index(name))] = false;
  if (!routes)
    for (const char* name : {"route_detour", "route_unknown_share", "frontier_distance", "frontier_faced"})
      m.on[static_cast<std::size_t>(feature_index(name))] = false;
  return m;
}

Observation observe_episode(const Episode& ep, const std::vector<int>& feasible, bool with_features,
                            bool neighbourhood = false, bool routes = false) {
  Observation o;
  o.step = ep.step;
  o.horizon = ep.config.horizon;
  o.current = ep.current();
  o.pose = ep.instance.nodes[static_cast<std::size_t>(o.current)];
  o.budget = ep.config.budget;
  o.travelled = ep.cost;
  o.budget_left = ep.remaining_budget();
  o.belief = &ep.belief;
  o.nodes = &ep.instance.nodes;
  const std::size_t n = ep.instance.nodes.size();
  o.action_mask.assign(n, 0);
  for (int a : feasible) o.action_mask[static_cast<std::size_t>(a)] = 1;
  if (with_features) {
    o.features.assign(n * kFeatureCount, 0.0f);
    const FeatureMask mask = observed_features(neighbourhood, routes);
    std::vector<FeatureVector> rows = compute_features(ep, feasible, mask);
    for (FeatureVector& f : rows) mask.apply(f);
    for (std::size_t k = 0; k < feasible.size(); ++k)
      std::copy(rows[k].begin(), rows[k].end(),
                o.features.begin() + static_cast<std::ptrdiff_t>(feasible[k]) * kFeatureCount);
  }
  return o;
}

StepTruth truth_of(const Episode& ep, const std::vector<int>& feasible, bool with_oracle_q,
                   const OracleConfig& oracle) {
  StepTruth t;
  const std::size_t n = ep.instance.nodes.size();
  const double coverable = static_cast<double>(ep.instance.coverable);
  t.marginal_coverage.assign(n, 0.0);
  for (std::size_t a = 0; a < n; ++a)
    if (!ep.visited[a])
      t.marginal_coverage[a] = static_cast<double>(ep.coverage.marginal(static_cast<int>(a))) / coverable;
  if (with_oracle_q) {
    t.oracle_q.assign(n, std::numeric_limits<double>::quiet_NaN());
    for (int a : feasible)
      t.oracle_q[static_cast<std::size_t>(a)] = oracle_q_label(ep, a, oracle);  // the training labels
  }
  return t;
}

// The callback registry. Each entry is shared, so an evaluation running a callback keeps it alive even
// if it is replaced meanwhile.
std::mutex callbacks_mutex;
std::map<std::string, std::shared_ptr<const CallbackPolicy>>& callbacks() {
  static std::map<std::string, std::shared_ptr<const CallbackPolicy>> registry;
  return registry;
}

std::shared_ptr<const CallbackPolicy> find_callback(const std::string& name) {
  std::lock_guard<std::mutex> lock(callbacks_mutex);
  const auto it = callbacks().find(name);
  if (it == callbacks().end()) throw InputError("policies: no callback policy '" + name + "' is registered");
  return it->second;
}

class CallbackPolicyAdapter : public Policy {
 public:
  CallbackPolicyAdapter(std::shared_ptr<const CallbackPolicy> fn, std::string name)
      : fn_(std::move(fn)), name_(std::move(name)) {}
  std::string name() const override { return name_; }
  std::string about() const override {
    return R"({"kind": "callback", "what": "a policy registered with register_callback_policy"})";
  }
  int select(const Episode& episode, const std::vector<int>& feasible, Rng&) override {
    const int a = (*fn_)(observe_episode(episode, feasible, true), truth_of(episode, feasible, false, OracleConfig{}));
    if (!std::binary_search(feasible.begin(), feasible.end(), a))
      throw InputError("policy " + name_ + ": chose node " + std::to_string(a) + ", which is not feasible at step " +
                       std::to_string(episode.step));
    return a;
  }

 private:
  std::shared_ptr<const CallbackPolicy> fn_;
  std::string name_;
};

PolicyFamily callback_policy_family() {
  return {"callback:",
          "NAME",
          "callback",
          "a policy registered with register_callback_policy",
          [](const std::string& name, const std::string& full, const PolicySettings&) -> std::unique_ptr<Policy> {
            return std::make_unique<CallbackPolicyAdapter>(find_callback(name), full);
          },
          [](const std::string& name) { find_callback(name); }};
}

}  // namespace

std::shared_ptr<const PolicyRegistry> api_policies() {
  auto registry = std::make_shared<PolicyRegistry>(*standard_policies());
  registry->add_family(callback_policy_family());
  return registry;
}

std::shared_ptr<const PolicyPlugin> callback_policies() {
  return std::make_shared<const PolicyPlugin>(PolicyPlugin{callback_policy_family()});
}

void register_callback_policy(const std::string& name, CallbackPolicy fn) {
  if (name.empty()) throw InputError("callback policy: the name must not be empty");
  if (!fn) throw InputError("callback policy " + name + ": no function given");
  std::lock_guard<std::mutex> lock(callbacks_mutex);
  callbacks()[name] = std::make_shared<const CallbackPolicy>(std::move(fn));
}

void unregister_callback_policy(const std::string& name) {
  std::lock_guard<std::mutex> lock(callbacks_mutex);
  callbacks().erase(name);
}

/// One episode, owned together with the instance it runs on, so that a handle keeps both alive.
struct EpisodeHolder {
  EpisodeHolder(std::shared_ptr<const ProblemInstance> inst, const EpisodeConfig& config)
      : instance(std::move(inst)), episode(*instance, config) {}
  std::shared_ptr<const ProblemInstance> instance;
  Episode episode;
};

struct Environment::State {
  ExperimentConfig config;
  std::vector<std::shared_ptr<const World>> worlds;  ///< built on first use
  std::size_t instance = 0;
  std::shared_ptr<EpisodeHolder> holder;
  double total = 0.0;
  struct RunningPolicy {
    std::unique_ptr<Policy> policy;
    Rng rng;
  };
  std::map<std::string, RunningPolicy> policies;  ///< those asked this episode
  std::unique_ptr<PolicySettings> pool_settings;  ///< with the prior pool, built when first needed
  bool neighbourhood_features = false;
  bool route_features = false;

  const Episode& episode() const {
    if (!holder) throw InputError("environment: call reset(instance) first");
    return holder->episode;
  }
  Episode& episode() {
    if (!holder) throw InputError("environment: call reset(instance) first");
    return holder->episode;
  }
  std::shared_ptr<const World> world(std::size_t w) {
    if (!worlds[w]) worlds[w] = std::make_shared<const World>(build_world(config, w));
    return worlds[w];
  }
  const PolicySettings& settings_for(const std::string& name) {
    if (name != "hallucinating_oracle") return config.policy;
    if (!pool_settings) {
      for (std::size_t w = 0; w < worlds.size(); ++w) world(w);
      ExperimentConfig c = config;
      c.policies = {name};
      pool_settings = std::make_unique<PolicySettings>(policy_settings_for(c, worlds));
    }
    return *pool_settings;
  }
};

Environment::Environment(const EnvironmentOptions& o) : state_(std::make_unique<State>()) {
  ConfigTree tree = ConfigTree::load(o.config_path, o.overrides);
  if (o.threads >= 0) tree.apply_override("threads=" + std::to_string(o.threads));
  refuse_split_key(tree, "explore eval");
  parse_eval_split(o.split, "split");
  tree.apply_override("split=" + o.split);
  state_->config = read_experiment(tree, api_policies());
  read_train_config(tree);  // a config may carry the train section it was trained with
  tree.check_unknown_keys();
  state_->worlds.resize(static_cast<std::size_t>(state_->config.world_count()));
  state_->neighbourhood_features = o.neighbourhood_features;
  state_->route_features = o.route_features;
}

Environment::~Environment() = default;
Environment::Environment(Environment&&) noexcept = default;
Environment& Environment::operator=(Environment&&) noexcept = default;

std::size_t Environment::instance_count() const { return static_cast<std::size_t>(state_->config.instance_count()); }
int Environment::horizon() const { return state_->config.episode.horizon; }
double Environment::budget() const { return state_->config.episode.budget; }
int Environment::dims() const { return state_->config.world.volumetric() ? 3 : 2; }

std::vector<std::string> Environment::feature_names() {
  std::vector<std::string> names;
  for (int i = 0; i < kFeatureCount; ++i) names.emplace_back(feature_name(i));
  return names;
}

void Environment::reset(std::size_t instance) {
  State& s = *state_;
  if (instance >= instance_count())
    throw InputError("instance: " + std::to_string(instance) + " is out of range (the configuration has " +
                     std::to_string(instance_count()) + " instances)");
  const std::size_t node_sets = static_cast<std::size_t>(s.config.node_sets);
  const std::size_t w = instance / node_sets, k = instance % node_sets;
  // The same instance object is kept while the same index is reset again (its views are the cost).
  std::shared_ptr<const ProblemInstance> inst;
  if (s.holder && s.instance == instance)
    inst = s.holder->instance;
  else
    inst = std::make_shared<const ProblemInstance>(build_eval_instance(s.config, s.world(w), w, k));
  s.holder = std::make_shared<EpisodeHolder>(std::move(inst), s.config.episode);
  s.instance = instance;
  s.total = 0.0;
  s.policies.clear();
}

double Environment::step(int action) {
  State& s = *state_;
  Episode& ep = s.episode();
  if (truncated())
    throw InputError("action: the episode has taken its T = " + std::to_string(horizon()) + " steps; reset it");
  const std::vector<int> feasible = ep.feasible_actions();
  if (!std::binary_search(feasible.begin(), feasible.end(), action))
    throw InputError("action: node " + std::to_string(action) +
                     " is not feasible (visited, unknown, or beyond the budget left)");
  const double reward = ep.apply(action);
  s.total += reward;
  return reward;
}

bool Environment::terminated() const { return state_->episode().feasible_actions().empty(); }
bool Environment::truncated() const { return state_->episode().step >= horizon(); }
double Environment::total_reward() const { return state_->total; }
std::size_t Environment::instance() const { return state_->instance; }
const std::vector<Pose>& Environment::nodes() const { return state_->episode().instance.nodes; }
const std::vector<int>& Environment::path() const { return state_->episode().path; }
const GridGeometry& Environment::grid() const { return state_->episode().instance.world->geometry; }
const EvidenceGrid& Environment::belief() const { return state_->episode().belief; }
const World& Environment::world() const { return *state_->episode().instance.world; }
const SensorConfig& Environment::sensor() const { return state_->config.sensor; }

std::shared_ptr<const void> Environment::episode_handle() const {
  state_->episode();
  return state_->holder;
}

Observation Environment::observe(bool with_features) const {
  const Episode& ep = state_->episode();
  return observe_episode(ep, ep.feasible_actions(), with_features, state_->neighbourhood_features,
                         state_->route_features);
}

StepTruth Environment::truth(bool with_oracle_q) const {
  const Episode& ep = state_->episode();
  return truth_of(ep, ep.feasible_actions(), with_oracle_q, state_->config.policy.oracle);
}

int Environment::policy_action(const std::string& name) {
  State& s = *state_;
  const Episode& ep = s.episode();
  const std::vector<int> feasible = ep.feasible_actions();
  if (feasible.empty()) throw InputError("policy " + name + ": no feasible node is left (the episode has terminated)");
  auto it = s.policies.find(name);
  if (it == s.policies.end()) {
    const PolicyRegistry& registry = *s.config.policy_registry;
    registry.check(name);
    State::RunningPolicy running{registry.make(name, s.settings_for(name)),
                                 Rng(episode_seed(s.config, s.instance, name))};
    it = s.policies.emplace(name, std::move(running)).first;
  }
  return it->second.policy->select(ep, feasible, it->second.rng);
}

}  // namespace explore
