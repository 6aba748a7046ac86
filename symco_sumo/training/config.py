"""The configuration of a training run: one tree, saved as the run's ``config.json``.

:class:`TrainConfig` nests the :class:`~symco_sumo.config.EnvConfig` it trains on (the
scenario, traffic, reward and the typed observation) and the
:class:`~symco_sumo.agents.dqn.DQNConfig` of the learner; its own fields are the schedule,
the budget, seeds, workers and model selection.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field

from symco_sumo.agents.config import IMAGE_NETWORKS, DQNConfig
from symco_sumo.config import EnvConfig, parse_randomness
from symco_sumo.errors import ConfigError, drop_removed, field_checker
from symco_sumo.errors import is_int as _is_int
from symco_sumo.observe.config import VelocityMapConfig
from symco_sumo.presets import DEFAULT_PRESET, PRESETS, preset_changes  # noqa: F401 (PRESETS: re-exported)

# the episode seeds, re-exported (symco_sumo.seeds is their one definition)
from symco_sumo.seeds import TRAIN_SEED, VALIDATION_SEED, train_seed  # noqa: F401

SCHEDULES = ("semi-sequential", "simultaneous")
# which weights file of a run directory to deploy (symco_sumo.training.selection.policy_file)
WEIGHTS = ("auto", "best", "latest", "disseminated")
# training options that did not pay, removed (docs/journal/README.md, "Removed features"),
# with the defaults that saved configs hold them at
REMOVED_FIELDS = {
    "demo_every": 0,
    "demo_policy": "formation",
    "demo_search_tries": 100,
    "explorers": 0,
    "safe_exploration": False,
    "crash_terminal": "all",
}


def default_network(observation_kind: str) -> str:
    """The Q-network that fits an observation kind: the paper's Conv3D for VelocityMaps,
    the MLP for the occupancy grid and the kinematics table."""
    return "conv3d" if observation_kind == "velocity_map" else "mlp"


def _cpu_env() -> EnvConfig:
    # the replay stores VelocityMaps as uint8 anyway; uint8 observations cross processes 4x lighter
    return EnvConfig(observation=VelocityMapConfig.cpu(dtype="uint8"))


# The paper's 720,000 gradient iterations (Table II), which the `paper` preset spreads
# over its 15,000 episodes (symco_sumo/presets/paper.toml).
PAPER_ITERATIONS = 720_000


@dataclass(frozen=True)
class TrainConfig:
    """A training run; saved as ``config.json`` in the run directory.

    ``TrainConfig()`` is the base that the presets change: cpu-sized VelocityMaps and
    :meth:`DQNConfig.cpu`, semi-sequential. The best-known recipe is
    ``TrainConfig.preset("default")``, what ``symco train`` trains with no options.
    """

    env: EnvConfig = field(default_factory=_cpu_env)
    dqn: DQNConfig = field(default_factory=DQNConfig.cpu)
    episodes: int = 600
    schedule: str = "semi-sequential"
    phase_episodes: int = 20  # k: episodes per learning agent before w+ is disseminated
    seed: int = 0
    workers: int = 1  # rollout processes (or Ray actors with `ray`)
    ray: str | None = None  # "auto", "local" or a cluster address
    checkpoint_every: int = 50  # [episodes]
    # [episodes] also keep the network of every checkpoint whose episode is a multiple of
    # this, as policies/policy_<episode>.pt (a multiple of checkpoint_every; 0 = none): the
    # checkpoint and policy.pt are replaced, and a run that peaks on its training networks
    # between validation checks on others would otherwise lose that network
    keep_every: int = 0
    # gradient steps per stored transition; a fraction spreads them out (0.25: one step per
    # four transitions, i.e. one per policy step with 4 AVs in the simultaneous schedule)
    updates_per_step: float = 1
    # randomness levels the training episodes cycle through (episode e plays
    # levels[e % len]); empty: every episode at env.randomness
    train_randomness: tuple[float, ...] = ()
    # demand mode: the flows [veh/h per main lane] training episodes cycle through (episode
    # e plays flows[e % len]); empty: every episode at env.traffic.flow_veh_h_lane, the flow
    # of the validation checks too
    train_flows: tuple[float, ...] = ()
    # model selection: every `validate_every` episodes (0 = never) the current network runs
    # greedily in every AV on `validate_episodes` validation seeds (VALIDATION_SEED + i, apart
    # from training and test seeds); the best one so far is kept as best.pt
    validate_every: int = 100
    validate_episodes: int = 30
    # screening: a check first plays its first `validate_screen` episodes (0 = off: every
    # check plays them all) and stops there when more than `validate_screen_rate` of them
    # crashed or failed the merge (crash rate + merge-failed rate, as the selection score).
    # A network that fails that early cannot be the best one, and a screened check costs
    # validate_screen episodes instead of validate_episodes x levels, so checks can come
    # more often for the same time. A screened check is logged with its episodes played
    # and never replaces a best network that played the full check
    validate_screen: int = 0
    validate_screen_rate: float = 0.2
    # levels every validation check plays, validate_episodes at each (the seeds repeat per
    # level); empty: env.randomness only
    validate_randomness: tuple[float, ...] = ()
    # networks every validation check plays instead of the training ones (EnvConfig.networks
    # entries, none of them a training network): check episode i plays validate_networks
    # [i % len]. Empty: the training networks (a pool's checks cycle over it the same way)
    validate_networks: tuple[str, ...] = ()
    # how often training episodes draw each training network: one weight > 0 per entry of
    # train_networks, in its order (a network of weight 3 is drawn three times as often as
    # one of weight 1). Empty: every network alike
    network_weights: tuple[float, ...] = ()
    # warm start: a new run's network starts from this weights file (a checkpoint, best.pt
    # or a deployed models/*.pt of the same network, width and observation shape); the
    # optimizer, exploration schedule and replay start fresh. None: random initialisation
    init_from: str | None = None
    # imitation (DAgger, Ross et al. 2011): a scripted policy (symco_sumo.policies) whose
    # action in every learning AV's state is stored as the transition's label, learned with
    # DQNConfig.loss "imitation" (the two go together). Training episode e is driven by the
    # teacher with probability 1 - e / teacher_episodes (none after), else by the network
    # (epsilon-greedy), so that the labels come from the states the network itself reaches.
    # None: reinforcement learning from the reward
    teacher: str | None = None
    teacher_episodes: int = 200

    def __post_init__(self):
        need = field_checker(self, "TrainConfig")

        def is_int(v):
            return _is_int(v, numpy=False)

        for name in (
            "episodes",
            "phase_episodes",
            "checkpoint_every",
            "workers",
            "validate_episodes",
        ):
            need(is_int(getattr(self, name)) and getattr(self, name) >= 1, name, "an integer >= 1")
        need(
            is_int(self.validate_every) and self.validate_every >= 0,
            "validate_every",
            "an integer >= 0",
        )
        need(
            is_int(self.keep_every)
            and self.keep_every >= 0
            and self.keep_every % self.checkpoint_every == 0,
            "keep_every",
            f"0 or a multiple of checkpoint_every ({self.checkpoint_every})",
        )
        need(
            is_int(self.validate_screen) and 0 <= self.validate_screen,
            "validate_screen",
            "an integer >= 0 (0 = every check plays all its episodes)",
        )
        need(
            not isinstance(self.validate_screen_rate, bool)
            and isinstance(self.validate_screen_rate, (int, float))
            and 0 <= self.validate_screen_rate <= 2,
            "validate_screen_rate",
            "a number in [0, 2] (crash rate + merge-failed rate)",
        )
        need(
            not isinstance(self.updates_per_step, bool)
            and isinstance(self.updates_per_step, (int, float))
            and math.isfinite(self.updates_per_step)
            and self.updates_per_step >= 0,
            "updates_per_step",
            "a finite number >= 0",
        )
        for name in ("train_randomness", "validate_randomness"):
            value = getattr(self, name)
            if isinstance(value, (str, int, float)):
                value = (value,)
            try:
                levels = tuple(parse_randomness(v) for v in value)
            except (ConfigError, TypeError) as e:
                raise ConfigError(
                    f"TrainConfig.{name}: expected randomness levels (low, medium, high "
                    f"or positive numbers), got {getattr(self, name)!r}"
                ) from e
            object.__setattr__(self, name, levels)
        need(
            _positive_numbers(self.train_flows),
            "train_flows",
            "a list of flows in veh/h per lane > 0",
        )
        object.__setattr__(self, "train_flows", tuple(float(f) for f in self.train_flows))
        if self.train_flows and self.env.traffic.demand != "flow":
            raise ConfigError(
                "TrainConfig.train_flows: flows need demand mode (env.traffic.demand 'flow'); "
                f"the traffic is {self.env.traffic.demand!r}"
            )
        need(
            not isinstance(self.validate_networks, str)
            and all(isinstance(n, str) and n for n in self.validate_networks),
            "validate_networks",
            "a list of network names or paths",
        )
        object.__setattr__(self, "validate_networks", tuple(self.validate_networks))
        weights = self.network_weights
        need(
            _positive_numbers(weights),
            "network_weights",
            "a list of finite numbers > 0, one per training network",
        )
        object.__setattr__(self, "network_weights", tuple(float(w) for w in weights))
        need(self.schedule in SCHEDULES, "schedule", f"one of {SCHEDULES}")
        need(
            self.init_from is None or (isinstance(self.init_from, str) and self.init_from != ""),
            "init_from",
            "a weights file path or None",
        )
        need(is_int(self.seed) and self.seed >= 0, "seed", "an integer >= 0")
        need(
            is_int(self.teacher_episodes) and self.teacher_episodes >= 0,
            "teacher_episodes",
            "an integer >= 0 (0: the network drives every episode)",
        )
        if self.teacher is not None:
            from symco_sumo.policies import TEACHERS

            need(self.teacher in TEACHERS, "teacher", f"one of {', '.join(TEACHERS)} or None")
        if (self.teacher is None) != (self.dqn.loss != "imitation"):
            raise ConfigError(
                "TrainConfig.teacher: a teacher's labels are learned with dqn.loss "
                f"'imitation' and only with it; got teacher {self.teacher!r}, "
                f"loss {self.dqn.loss!r}"
            )
        if self.dqn.imitation_balance and self.dqn.loss != "imitation":
            raise ConfigError(
                "TrainConfig.dqn.imitation_balance: weighs a teacher's labels, only with "
                f"dqn.loss 'imitation'; got loss {self.dqn.loss!r}"
            )
        need(isinstance(self.env, EnvConfig), "env", "an EnvConfig")
        need(isinstance(self.dqn, DQNConfig), "dqn", "a DQNConfig")
        if self.dqn.ensemble != 1:
            raise ConfigError(
                f"TrainConfig.dqn.ensemble: expected 1, got {self.dqn.ensemble} (an ensemble, "
                "symco ensemble, acts but does not train)"
            )
        if self.validate_networks and not self.env.networks:
            clash = [
                f
                for f in ("main_route", "ramp_edge", "routes_path")
                if getattr(self.env, f) is not None
            ]
            if clash:
                raise ConfigError(
                    f"TrainConfig.validate_networks: the training network's {clash[0]} override "
                    "cannot travel with a pool; put it in a scenario.toml beside the .net.xml"
                )
        if self.env.network_weights:  # the env's own draw weights are the training draw's
            if self.network_weights and self.network_weights != self.env.network_weights:
                raise ConfigError(
                    "TrainConfig.network_weights: give the training networks' weights once, "
                    "here or in env.network_weights, not two different lists"
                )
            object.__setattr__(self, "network_weights", self.env.network_weights)
        if self.network_weights and len(self.network_weights) != len(self.train_networks):
            raise ConfigError(
                f"TrainConfig.network_weights: expected one weight per training network "
                f"({len(self.train_networks)}), got {len(self.network_weights)}"
            )
        kind = self.env.observation.kind
        image = self.dqn.network in IMAGE_NETWORKS
        if image != (kind == "velocity_map"):
            raise ConfigError(
                f"TrainConfig.dqn.network: {self.dqn.network!r} does not fit the {kind} observation; "
                f"expected {'one of ' + ', '.join(IMAGE_NETWORKS) if kind == 'velocity_map' else 'mlp'}"
            )

    @classmethod
    def preset(cls, name: str = DEFAULT_PRESET, **overrides) -> TrainConfig:
        """A shipped preset (``symco_sumo/presets/<name>.toml``; :data:`PRESETS`) with
        ``overrides`` applied: ``default`` is the best-known recipe, ``paper`` the paper's
        sizes and budget. ``TrainConfig()`` itself is the base every preset changes."""
        return dataclasses.replace(cls().with_changes(preset_changes(name)), **overrides)

    def replace(self, **changes) -> TrainConfig:
        return dataclasses.replace(self, **changes)

    def with_changes(self, changes: dict, where: str = "recipe") -> TrainConfig:
        """This config with a *recipe* applied: a plain dict of TrainConfig fields whose
        ``"dqn"``, ``"env"`` and ``"observation"`` entries are dicts of changes to
        :class:`DQNConfig`, :class:`EnvConfig` and the env's observation config (e.g.
        ``{"loss": "mse"}``, ``{"history": 5}``); an ``"env"`` entry that is itself a dict
        (``"reward"``, ``"traffic"``) changes that nested config. ``"size": "paper"`` in
        ``"dqn"`` or ``"observation"`` starts that part from the paper's sizes. The presets
        (``symco_sumo/presets/*.toml``) and the experiments' budgets are such dicts. An
        unknown field is a ConfigError naming it and ``where`` the changes came from."""
        changes = dict(changes)
        dqn_changes = dict(changes.pop("dqn", {}) or {})
        env_changes = dict(changes.pop("env", {}) or {})
        obs_changes = dict(changes.pop("observation", {}) or {})
        _known(changes, TrainConfig, where)
        dqn = self.dqn
        if dqn_changes.pop("size", None) == "paper":
            dqn = DQNConfig.paper().replace(device=dqn.device)
        _known(dqn_changes, DQNConfig, f"{where}: dqn")
        dqn = dqn.replace(**dqn_changes)
        env = self.env
        _known(env_changes, EnvConfig, f"{where}: env")
        for key, value in list(env_changes.items()):
            nested = getattr(env, key)
            if (
                isinstance(value, dict)
                and dataclasses.is_dataclass(nested)
                and not isinstance(nested, type)
            ):
                _known(value, type(nested), f"{where}: env.{key}")
                env_changes[key] = dataclasses.replace(nested, **_tuples(value))
        env = env.replace(**_tuples(env_changes))
        size = obs_changes.pop("size", None)
        if size is not None:
            if size != "paper" or not isinstance(env.observation, VelocityMapConfig):
                raise ConfigError(
                    f'{where}: observation.size: expected "paper" (VelocityMaps only), got {size!r}'
                )
            env = env.replace(observation=VelocityMapConfig.paper(dtype=env.observation.dtype))
        if obs_changes:
            _known(obs_changes, type(env.observation), f"{where}: observation")
            env = env.replace(
                observation=dataclasses.replace(env.observation, **_tuples(obs_changes))
            )
        return dataclasses.replace(self, **_tuples(changes), dqn=dqn, env=env)

    def episode_randomness(self, episode: int) -> float:
        """The randomness level of training episode ``episode``."""
        levels = self.train_randomness
        return levels[episode % len(levels)] if levels else self.env.randomness

    def episode_flow(self, episode: int) -> float | None:
        """The demand-mode flow of training episode ``episode`` (None: the env's own)."""
        flows = self.train_flows
        return flows[episode % len(flows)] if flows else None

    @property
    def validation_levels(self) -> tuple[float, ...]:
        """The randomness levels of every validation check."""
        return self.validate_randomness or (self.env.randomness,)

    @property
    def train_networks(self) -> tuple[str, ...]:
        """The networks training episodes draw from: the env's pool, or its one network."""
        env = self.env
        if env.networks:
            return env.networks
        name = env.scenario if env.net_path is None else str(env.net_path)
        assert name is not None  # EnvConfig names one network when it has no pool
        return (name,)

    @property
    def worker_env(self) -> EnvConfig:
        """The env every rollout worker runs: the training pool, and the validation
        networks beside it when there are any (each job names its network)."""
        if not self.validate_networks:
            return self.env
        pool = self.train_networks + tuple(
            n for n in self.validate_networks if n not in self.train_networks
        )
        # every job names its network, so the pool's own draw weights play no part
        return self.env.replace(networks=pool, network_weights=(), scenario=None, net_path=None)

    def teacher_drives(self, episode: int) -> bool:
        """Whether the teacher drives training episode ``episode`` (imitation only): with
        probability ``1 - episode / teacher_episodes``, drawn from the episode's seed."""
        if self.teacher is None or episode >= self.teacher_episodes:
            return False
        import numpy as np

        u = np.random.default_rng([self.seed, train_seed(self.seed, episode), 7]).random()
        return bool(u >= episode / self.teacher_episodes)

    def episode_network(self, seed: int) -> str | None:
        """The network of the training episode of seed ``seed`` (None: the env's one)."""
        from symco_sumo.scenarios import draw_network

        nets = self.train_networks
        if len(nets) == 1 and not self.validate_networks:
            return None
        return nets[draw_network(seed, len(nets), self.network_weights or None)]

    def validation_network(self, i: int) -> str | None:
        """The network of validation episode ``i`` of a check (None: the env's one)."""
        nets = self.validate_networks or self.train_networks
        if len(nets) == 1 and not self.validate_networks:
            return None
        return nets[i % len(nets)]

    def to_dict(self) -> dict:
        d = {f.name: getattr(self, f.name) for f in dataclasses.fields(self)}
        d["validate_networks"] = list(self.validate_networks)
        d["network_weights"] = list(self.network_weights)
        d["env"] = self.env.to_dict()
        d["train_randomness"] = list(self.train_randomness)
        d["train_flows"] = list(self.train_flows)
        d["validate_randomness"] = list(self.validate_randomness)
        d["dqn"] = self.dqn.to_dict()
        return d

    @classmethod
    def from_dict(cls, data: dict) -> TrainConfig:
        """Inverse of :meth:`to_dict`. Options removed since (:data:`REMOVED_FIELDS`) are
        read at their old defaults and refused otherwise."""
        if not isinstance(data, dict):
            raise ConfigError(f"train config: expected a JSON object, got {type(data).__name__}")
        data = drop_removed(data, REMOVED_FIELDS, "TrainConfig")
        known = {f.name for f in dataclasses.fields(cls)}
        unknown = set(data) - known
        if unknown:
            raise ConfigError(
                f"train config: unknown fields {sorted(unknown)}; expected some of {sorted(known)}"
            )
        if isinstance(data.get("env"), dict):
            data["env"] = EnvConfig.from_dict(data["env"])
        if isinstance(data.get("dqn"), dict):
            data["dqn"] = DQNConfig.from_dict(data["dqn"])
        return cls(**data)


def _positive_numbers(values) -> bool:
    """A list (not one number or a string) of finite numbers > 0, no bools."""
    return not isinstance(values, (str, int, float)) and all(
        not isinstance(v, bool) and isinstance(v, (int, float)) and 0 < v < math.inf for v in values
    )


def _known(changes: dict, cls: type, where: str) -> None:
    known = {f.name for f in dataclasses.fields(cls)}
    unknown = sorted(set(changes) - known)
    if unknown:
        raise ConfigError(
            f"{where}: unknown field {unknown[0]!r} of {cls.__name__}; expected one of {sorted(known)}"
        )


def _tuples(changes: dict) -> dict:
    """JSON and TOML keep tuples as lists; the configs hold tuples."""
    return {k: tuple(v) if isinstance(v, list) else v for k, v in changes.items()}
