"""explore.Env: explore eval's instances as a Gymnasium-style environment (docs/PYTHON.md).

It follows the Gymnasium API (reset(seed, options) -> (obs, info); step(action) -> (obs, reward,
terminated, truncated, info); action_space; np_random) without depending on the gymnasium package.
With gymnasium installed, explore.to_gymnasium(env) gives a gymnasium.Env with gymnasium spaces."""
import numpy as np

from . import _explore


class Discrete:
    """A discrete action space over the nodes {0, ..., n-1}, as gymnasium.spaces.Discrete (start 0)."""

    def __init__(self, n, seed=None):
        self.n = int(n)
        self.start = 0
        self.shape = ()
        self.dtype = np.int64
        self.np_random = np.random.default_rng(seed)

    def seed(self, seed=None):
        self.np_random = np.random.default_rng(seed)
        return [seed]

    def sample(self, mask=None):
        """A uniform node, or a uniform one of those where mask == 1 (info["action_mask"])."""
        if mask is None:
            return int(self.np_random.integers(self.n))
        mask = np.asarray(mask)
        if mask.shape != (self.n,):
            raise ValueError("mask: must have shape (%d,), not %s" % (self.n, mask.shape))
        allowed = np.flatnonzero(mask)
        if allowed.size == 0:
            raise ValueError("mask: no action is allowed")
        return int(allowed[self.np_random.integers(allowed.size)])

    def contains(self, x):
        return isinstance(x, (int, np.integer)) and 0 <= int(x) < self.n

    def __repr__(self):
        return "Discrete(%d)" % self.n


class Env:
    """One episode at a time on the instances of a configuration, with explore eval's worlds, node
    sets and seeds (the `dev` split unless split="test").

    Observation (a dict):
      belief       the occupancy probabilities, a read-only float32 view of the episode's grid (no copy):
                   (height, width) in 2D, (depth, height, width) in 3D; it changes as the episode advances
      pose         the robot's pose, (x, y, heading) or (x, y, z, heading, pitch, roll)
      budget_left  B minus the path length so far (inf with an unbounded budget)
      step         actions taken so far
      candidates   every node's pose, (|A|, 3) or (|A|, 6); node 0 is the start
      features     (|A|, len(explore.feature_names)) float32: ExpLOre's features of each feasible node
                   (rows of infeasible nodes are 0); left out with features=False. The three
                   neighbourhood features (nearby_gain_share, nearby_count_share, gain_rate_rel) compare
                   every pair of nodes and are 0 unless neighbourhood_features=True; the four of the
                   way and the frontier (route_detour, route_unknown_share, frontier_distance,
                   frontier_faced) cost a search of the belief each and are 0 unless route_features=True
    Info: action_mask (1 for feasible nodes), marginal_coverage (the reward each node would give now:
    ground truth), oracle_q with oracle_q=True (the clairvoyant oracle's Q per feasible node, NaN
    elsewhere: the imitation labels; one oracle roll-out per node), instance, total_reward.

    terminated: no feasible node is left (budget spent or every node visited); truncated: T steps taken.
    The reward of a step is the newly covered share of the coverable object cells, ΔF / F(V)."""

    metadata = {"render_modes": []}
    render_mode = None

    def __init__(self, config, split="dev", features=True, oracle_q=False, neighbourhood_features=False, threads=None,
                 route_features=False):
        from . import _as_config, _threads  # the package's helpers (a circular import at module level)

        cfg = _as_config(config)
        self.config = cfg
        self._impl = _explore.Environment(cfg.path, cfg.overrides, split, _threads(threads), bool(neighbourhood_features),
                                          bool(route_features))
        self._features = bool(features)
        self._oracle_q = bool(oracle_q)
        self.instance_count = self._impl.instance_count
        self.horizon = self._impl.horizon
        self.budget = self._impl.budget
        self.dims = self._impl.dims
        self.feature_names = list(_explore.Environment.feature_names)
        self.np_random = np.random.default_rng()
        nodes = int(cfg.resolved.get("nodes", 0))
        self.action_space = Discrete(nodes) if nodes > 0 else None
        self._nodes = None

    def reset(self, seed=None, options=None):
        """Starts an episode. options["instance"] picks the instance (as explore eval numbers them);
        otherwise one is drawn from np_random, which `seed` reseeds. options["oracle_q"] overrides the
        constructor's choice for this episode."""
        if seed is not None:
            self.np_random = np.random.default_rng(seed)
            if self.action_space is not None:
                self.action_space.seed(seed)
        options = dict(options or {})
        if "instance" in options:
            instance = options.pop("instance")
            if not isinstance(instance, (int, np.integer)):
                raise TypeError("options['instance']: must be an int")
            instance = int(instance)
            if not 0 <= instance < self.instance_count:
                raise ValueError("options['instance']: %d is out of range [0, %d)" % (instance, self.instance_count))
        else:
            instance = int(self.np_random.integers(self.instance_count))
        self._episode_oracle_q = bool(options.pop("oracle_q", self._oracle_q))
        if options:
            raise ValueError("options: unknown keys %s (known: instance, oracle_q)" % sorted(options))
        self._impl.reset(instance)
        self._nodes = self._impl.nodes()
        self._nodes.flags.writeable = False
        self._belief = self._impl.belief()  # a view of this episode's grid, valid as long as it is held
        if self.action_space is None or self.action_space.n != len(self._nodes):
            self.action_space = Discrete(len(self._nodes))  # recorded frames: the node count is the sequence's
        obs, info, _, _ = self._wrap(self._impl.state(self._features, self._episode_oracle_q))
        return obs, info

    def step(self, action):
        """Takes node `action` (an int, feasible: info["action_mask"][action] == 1); ValueError otherwise."""
        if self._nodes is None:
            raise RuntimeError("step: call reset() first")
        if isinstance(action, np.ndarray) and action.shape == ():
            action = action.item()
        if not isinstance(action, (int, np.integer)) or isinstance(action, bool):
            raise TypeError("action: must be an int node index, not %s" % type(action).__name__)
        reward, state = self._impl.step_state(int(action), self._features, self._episode_oracle_q)
        obs, info, terminated, truncated = self._wrap(state)
        return obs, reward, terminated, truncated, info

    def expert_action(self, policy):
        """The choice of a built-in policy (a heuristic, random, greedy, oracle, explore:MODEL ...) at this
        state, with the random stream explore eval gives it on this instance: rolling it out through
        step() reproduces its explore eval episode bit for bit."""
        return self._impl.policy_action(policy)

    @property
    def total_reward(self):
        """The rewards of this episode, added in step order: explore eval's final reward when it ends."""
        return self._impl.total_reward

    @property
    def path(self):
        return list(self._impl.path)

    def close(self):
        pass

    def _wrap(self, state):
        raw, truth, terminated, truncated = state
        obs = {"belief": self._belief, "pose": self._nodes[raw["current"]], "budget_left": raw["budget_left"],
               "step": raw["step"], "candidates": self._nodes}
        if self._features:
            obs["features"] = raw["features"]
        info = {"action_mask": raw["action_mask"], "marginal_coverage": truth["marginal_coverage"],
                "instance": self._impl.instance, "total_reward": self._impl.total_reward}
        if "oracle_q" in truth:
            info["oracle_q"] = truth["oracle_q"]
        return obs, info, terminated, truncated


def to_gymnasium(env):
    """Wraps an explore.Env as a gymnasium.Env (gymnasium must be importable): the same reset and step,
    with gymnasium.spaces for action_space and observation_space. One line for a gymnasium user:

        gym_env = explore.to_gymnasium(explore.Env("configs/quickstart.yaml"))
    """
    import gymnasium
    from gymnasium import spaces

    class ExploreGymEnv(gymnasium.Env):
        metadata = Env.metadata

        def __init__(self, inner):
            self.inner = inner
            obs, _ = inner.reset(options={"instance": 0})
            n = len(obs["candidates"])
            self.action_space = spaces.Discrete(n)
            box = {
                "belief": spaces.Box(0.0, 1.0, obs["belief"].shape, np.float32),
                "pose": spaces.Box(-np.inf, np.inf, obs["pose"].shape, np.float64),
                "budget_left": spaces.Box(0.0, np.inf, (), np.float64),
                "step": spaces.Discrete(inner.horizon + 1),
                "candidates": spaces.Box(-np.inf, np.inf, obs["candidates"].shape, np.float64),
            }
            if "features" in obs:
                box["features"] = spaces.Box(-np.inf, np.inf, obs["features"].shape, np.float32)
            self.observation_space = spaces.Dict(box)

        def reset(self, *, seed=None, options=None):
            super().reset(seed=seed)
            return self.inner.reset(seed=seed, options=options)

        def step(self, action):
            return self.inner.step(action)

    return ExploreGymEnv(env)
