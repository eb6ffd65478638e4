#include "explore/eval/evaluate.h"

#include <algorithm>
#include <stdexcept>
#include <chrono>
#include <cstdio>

#include "explore/core/bytes.h"
#include "explore/learn/cluster.h"
#include "explore/core/memory.h"
#include "explore/core/parallel.h"
#include "explore/core/rng.h"
#include "explore/episode/instance.h"
#include "explore/eval/prior_pool.h"
#include "explore/policy/policy.h"
#include "explore/io/map_import.h"
#include "explore/io/scene_import.h"

namespace explore {

namespace {

void put_routes(ByteWriter& w, const std::vector<std::vector<Pose>>& routes) {
  w.put<std::uint64_t>(routes.size());
  for (const auto& route : routes) w.put_vector(route);
}

std::vector<std::vector<Pose>> get_routes(ByteReader& r) {
  std::vector<std::vector<Pose>> routes(r.get<std::uint64_t>());
  for (auto& route : routes) route = r.get_vector<Pose>();
  return routes;
}

std::string encode_unit(const InstanceRecord& rec, const std::vector<EpisodeResult>& episodes) {
  ByteWriter w;
  w.put<std::uint64_t>(rec.world);
  w.put<std::uint64_t>(rec.node_set);
  w.put_string(rec.label);
  w.put_vector(rec.nodes);
  w.put<std::uint64_t>(rec.coverable);
  w.put<std::uint64_t>(rec.objects);
  w.put<std::uint64_t>(episodes.size());
  for (const auto& e : episodes) {
    w.put_vector(e.path);
    w.put_vector(e.step_reward);
    w.put_vector(e.cumulative_reward);
    w.put_vector(e.cumulative_cost);
    w.put<std::uint64_t>(e.snapshots.size());
    for (const auto& s : e.snapshots) {
      w.put<std::int32_t>(s.step);
      w.put_vector(s.path);
      w.put_vector(s.probability);
      put_routes(w, s.routes);
    }
    put_routes(w, e.routes);
    w.put<std::uint8_t>(e.stranded ? 1 : 0);
    w.put<std::uint64_t>(e.diagnostics.size());
    for (const auto& [name, values] : e.diagnostics) {
      w.put_string(name);
      w.put_vector(values);
    }
  }
  return w.take();
}

void decode_unit(const std::string& bytes, InstanceRecord& rec, std::vector<EpisodeResult>& episodes) {
  ByteReader r(bytes);
  rec.world = r.get<std::uint64_t>();
  rec.node_set = r.get<std::uint64_t>();
  rec.label = r.get_string();
  rec.nodes = r.get_vector<Pose>();
  rec.coverable = r.get<std::uint64_t>();
  rec.objects = r.get<std::uint64_t>();
  episodes.resize(r.get<std::uint64_t>());
  for (auto& e : episodes) {
    e.path = r.get_vector<int>();
    e.step_reward = r.get_vector<double>();
    e.cumulative_reward = r.get_vector<double>();
    e.cumulative_cost = r.get_vector<double>();
    e.snapshots.resize(r.get<std::uint64_t>());
    for (auto& s : e.snapshots) {
      s.step = r.get<std::int32_t>();
      s.path = r.get_vector<int>();
      s.probability = r.get_vector<float>();
      s.routes = get_routes(r);
    }
    e.routes = get_routes(r);
    e.stranded = r.get<std::uint8_t>() != 0;
    e.diagnostics.resize(r.get<std::uint64_t>());
    for (auto& [name, values] : e.diagnostics) {
      name = r.get_string();
      values = r.get_vector<double>();
    }
  }
  if (!r.done()) throw std::logic_error("evaluation work unit: trailing bytes");
}

}  // namespace

std::uint64_t episode_seed(const ExperimentConfig& c, std::size_t i, const std::string& policy) {
  return derive_seed(stream_episode_seed(c.seed, c.split, i), policy);
}

Evaluation evaluate(const ExperimentConfig& c, const std::function<void(std::size_t, std::size_t)>& progress,
                    const EvalCheckpoint& checkpoint) {
  const auto t0 = std::chrono::steady_clock::now();
  Evaluation out;
  out.threads = resolve_threads(c.threads);
  const auto worlds = build_worlds(c);
  const PolicySettings settings = policy_settings_for(c, worlds);  // with the prior pool, if needed
  if (!c.policy_registry) throw std::logic_error("evaluate: the configuration has no policy registry");
  const PolicyRegistry& registry = *c.policy_registry;
  const std::size_t n = static_cast<std::size_t>(c.instance_count());
  const std::size_t np = c.policies.size();
  require_memory_for_episodes(worlds, std::min<std::size_t>(n, static_cast<std::size_t>(out.threads)),
                              c.snapshot_steps.size(), "eval");
  std::vector<std::vector<EpisodeResult>> results(n, std::vector<EpisodeResult>(np));
  std::vector<double> coverable(n);
  out.instances.resize(n);
  // One work unit per instance, spread over the MPI ranks (if any) and their threads; each unit's
  // results travel as bytes and are decoded in instance order on every rank.
  std::shared_ptr<const ProblemInstance> snapshot;
  const std::size_t mine = (n + Cluster::size() - 1 - Cluster::rank()) / Cluster::size();
  const auto payloads = Cluster::map_all(
      n, out.threads,
      [&](std::size_t i) {
        if (auto kept = checkpoint.load(i)) return std::move(*kept);
        const std::size_t w = i / c.node_sets, k = i % c.node_sets;
        auto shared = std::make_shared<const ProblemInstance>(build_eval_instance(c, worlds[w], w, k));
        const ProblemInstance& inst = *shared;
        const bool snap = static_cast<int>(i) == c.snapshot_instance;
        std::vector<EpisodeResult> episodes(np);
        for (std::size_t p = 0; p < np; ++p) {
          auto policy = registry.make(c.policies[p], settings);
          episodes[p] = run_episode(inst, *policy, c.episode, episode_seed(c, i, c.policies[p]),
                                    snap ? c.snapshot_steps : std::vector<int>{});
        }
        if (snap) snapshot = shared;
        std::string bytes =
            encode_unit(InstanceRecord{w, k, inst.label, inst.nodes, inst.coverable, inst.object_count()}, episodes);
        checkpoint.store(i, bytes);
        return bytes;
      },
      [&](std::size_t done) {
        if (progress) progress(done, mine);
      });
  for (std::size_t i = 0; i < n; ++i) {
    decode_unit(payloads[i], out.instances[i], results[i]);
    coverable[i] = static_cast<double>(out.instances[i].coverable) / static_cast<double>(out.instances[i].objects);
  }
  // The pictures need the snapshot instance itself; a rank that did not run it rebuilds it.
  out.snapshot_instance = snapshot ? snapshot
                                   : std::make_shared<const ProblemInstance>(build_eval_instance(
                                         c, worlds[c.snapshot_instance / c.node_sets],
                                         c.snapshot_instance / c.node_sets, c.snapshot_instance % c.node_sets));
  for (std::size_t p = 0; p < np; ++p) {
    PolicyEvaluation pe;
    pe.name = c.policies[p];
    pe.about = registry.make(c.policies[p], settings)->about();
    for (std::size_t i = 0; i < n; ++i) {
      pe.episodes.push_back(results[i][p].cumulative_reward);
      pe.steps.push_back(results[i][p].step_reward);
      pe.costs.push_back(results[i][p].cumulative_cost);
      pe.paths.push_back(results[i][p].path);
      pe.routes.push_back(std::move(results[i][p].routes));
      pe.seeds.push_back(episode_seed(c, i, c.policies[p]));
      pe.final_cost.push_back(results[i][p].cumulative_cost.back());
      pe.stranded.push_back(results[i][p].stranded ? 1 : 0);
      pe.diagnostics.push_back(std::move(results[i][p].diagnostics));
      if (static_cast<int>(i) == c.snapshot_instance) pe.snapshots = std::move(results[i][p].snapshots);
    }
    for (int t = 0; t < c.episode.horizon; ++t) {
      std::vector<double> xs;
      for (const auto& e : pe.episodes) xs.push_back(e[t]);
      pe.per_step.push_back(mean_ci95(xs));
    }
    pe.final = pe.per_step.back();
    out.policies.push_back(std::move(pe));
  }
  out.coverable_fraction = mean_ci95(coverable);
  out.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace explore
